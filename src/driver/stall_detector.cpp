#include "grainshock/driver/stall_detector.hpp"

#include <cstdio>

namespace grainshock {

std::string StallDetector::observe(double time_before, double time_after, double dt, double t_end) {
  char msg[320];
  if (!(time_after > time_before)) {
    std::snprintf(msg, sizeof msg,
                  "the run has stalled: a step of dt = %.3e s does not advance t = %.17g s (below its rounding); "
                  "problem.t_end is too large for the time step",
                  dt, time_before);
    return msg;
  }
  const double projected = (t_end - time_after) / dt;
  slow_steps_ = projected > kMaxProjectedSteps ? slow_steps_ + 1 : 0;
  if (slow_steps_ < kPatience) return "";
  std::snprintf(msg, sizeof msg,
                "the run has stalled: for %ld steps dt has stayed near %.3e s, so the remaining %.3e s would take "
                "%.2e more steps (more than %.0e); check numerics.dt_max, numerics.cfl and problem.t_end",
                kPatience, dt, t_end - time_after, projected, kMaxProjectedSteps);
  return msg;
}

}  // namespace grainshock
