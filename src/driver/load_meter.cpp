#include "grainshock/driver/load_meter.hpp"

#include <algorithm>

#include "grainshock/mesh/block_exchange.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock {

double mpi_wait_seconds() { return exchange_statistics().wait_seconds + Communicator::reduction_seconds(); }

void LoadMeter::start_step() {
  start_ = std::chrono::steady_clock::now();
  waited_at_start_ = mpi_wait_seconds();
}

void LoadMeter::end_step(int blocks) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  busy_seconds_ += std::max(0.0, wall - (mpi_wait_seconds() - waited_at_start_));
  block_steps_ += blocks;
}

double LoadMeter::seconds_per_block_step() const {
  return block_steps_ > 0 ? busy_seconds_ / static_cast<double>(block_steps_) : -1.0;
}

}  // namespace grainshock
