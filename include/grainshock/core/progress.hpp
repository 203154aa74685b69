#pragma once
// The progress line: rewritten in place on a terminal, plain log lines
// every `log_every` steps otherwise.
#include <chrono>
#include <cstdio>

namespace grainshock {

class ProgressReporter {
 public:
  ProgressReporter(double t_end, long long cells, long log_every, std::FILE* out = stdout);
  void update(long step, double t, double dt);
  void finish(long step, double t, double last_dt);
  double cell_updates_per_second(long steps_done) const;

 private:
  void print(long step, double t, double dt, bool final);
  double t_end_;
  long long cells_;
  long log_every_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
  long first_step_ = -1;
  double first_t_ = 0;
};

}  // namespace grainshock
