#include "grainshock/core/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace grainshock {

ProgressReporter::ProgressReporter(double t_end, long log_every, std::FILE* out)
    : t_end_(t_end), log_every_(log_every), out_(out), tty_(isatty(fileno(out)) != 0) {
  start_ = last_print_ = std::chrono::steady_clock::now();
}

double ProgressReporter::cell_updates_per_second() const {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return wall > 0 ? updates_ / wall : 0.0;
}

void ProgressReporter::print(long step, double t, double dt, bool final) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = t_end_ > 0 ? t / t_end_ : 1.0;
  const double done_since = t - first_t_;
  const double eta = done_since > 0 ? wall * (t_end_ - t) / done_since : 0.0;
  const double rate = cell_updates_per_second();
  std::fprintf(out_, "%sstep %7ld  t %.6e  dt %.3e  %5.1f%%  ETA %6.0fs  %.3e cell-updates/s%s",
               tty_ ? "\r" : "", step, t, dt, 100.0 * frac, std::fmax(eta, 0.0), rate,
               tty_ && !final ? "" : "\n");
  std::fflush(out_);
}

void ProgressReporter::update(long step, double t, double dt, double cell_updates) {
  updates_ = cell_updates;
  if (first_step_ < 0) {
    first_step_ = step - 1;
    first_t_ = t - dt;
  }
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (std::chrono::duration<double>(now - last_print_).count() < 0.25) return;
    last_print_ = now;
    print(step, t, dt, false);
  } else if (step % log_every_ == 0) {
    print(step, t, dt, false);
  }
}

void ProgressReporter::finish(long step, double t, double last_dt, double cell_updates) {
  updates_ = cell_updates;
  if (first_step_ < 0) first_step_ = step;
  print(step, t, last_dt, true);
}

}  // namespace grainshock
