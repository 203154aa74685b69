#pragma once
// Notices a run that cannot reach its end time: a step too small to move
// the clock at all, or steps so small for so long that the remaining time
// would take more steps than any run of this solver can afford.
#include <string>

namespace grainshock {

class StallDetector {
 public:
  // More projected steps than this, for `patience` steps in a row, is a stall.
  static constexpr double kMaxProjectedSteps = 1e9;
  static constexpr long kPatience = 1000;

  // Returns "" while the run makes progress, else why it has stalled.
  std::string observe(double time_before, double time_after, double dt, double t_end);

 private:
  long slow_steps_ = 0;
};

}  // namespace grainshock
