#pragma once
// How evenly the ranks of a run share its work: each rank's compute seconds
// per block-step (the time of its steps less what it spent waiting in MPI).
// Every block does the same work (equal cells, every bin in every cell), so
// the partition gives ranks equal block counts; this is the measurement
// that says whether that holds on the machine at hand (the run's summary).
#include <chrono>

namespace grainshock {

class LoadMeter {
 public:
  void start_step();
  // Ends the step begun by start_step, done on `blocks` blocks.
  void end_step(int blocks);
  // Seconds per block-step; -1 where no step was measured.
  double seconds_per_block_step() const;

 private:
  double busy_seconds_ = 0;
  long long block_steps_ = 0;
  std::chrono::steady_clock::time_point start_{};
  double waited_at_start_ = 0;
};

// Seconds this rank has waited in MPI so far (halo messages, reductions).
double mpi_wait_seconds();

}  // namespace grainshock
