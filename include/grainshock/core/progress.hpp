#pragma once
// The progress line: rewritten in place on a terminal, plain log lines
// every `log_every` steps otherwise.
#include <chrono>
#include <cstdio>

namespace grainshock {

class ProgressReporter {
 public:
  ProgressReporter(double t_end, long log_every, std::FILE* out = stdout);
  // `cell_updates`: interior cells advanced since the reporter started,
  // summed over steps (an adaptive mesh changes its cells as it goes).
  void update(long step, double t, double dt, double cell_updates);
  void finish(long step, double t, double last_dt, double cell_updates);
  double cell_updates_per_second() const;

 private:
  void print(long step, double t, double dt, bool final);
  double t_end_;
  double updates_ = 0;
  long log_every_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
  long first_step_ = -1;
  double first_t_ = 0;
};

}  // namespace grainshock
