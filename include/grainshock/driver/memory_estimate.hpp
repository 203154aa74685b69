#pragma once
// What a run will allocate, from its deck alone (before any allocation), and
// what this machine has free: a deck whose mesh does not fit is refused with
// the figures instead of failing in an allocation or pushing the machine
// into swap.
#include <string>

#include "grainshock/core/config.hpp"
#include "grainshock/core/human_bytes.hpp"

namespace grainshock {

struct MemoryEstimate {
  long long cells_with_ghosts = 0;
  double field_bytes_per_cell = 0;  // solver fields (device memory on GPU builds)
  double field_bytes = 0;
  double host_bytes = 0;            // everything that lives in host memory (fields too on CPU builds)
};

MemoryEstimate estimate_memory(const RunConfig& cfg);

// Host memory this process may still use: the smaller of MemAvailable and
// the cgroup's limit less its usage; `source` says which one it was.
double available_host_memory(std::string* source = nullptr);

// "", or why the run does not fit (with the figures and what to change).
std::string memory_shortfall(const MemoryEstimate& need, double available, const std::string& source);

// Free memory of the device Kokkos runs on (needs Kokkos initialised); -1 on
// CPU builds, where the fields are host memory, and where it cannot be asked.
double available_device_memory();
// "", or why the solver fields do not fit in the device's free memory.
std::string device_memory_shortfall(const MemoryEstimate& need, double available);

// One line for --check: "needs about 1.2 GB (...)".
std::string describe_memory(const MemoryEstimate& need, double available);

}  // namespace grainshock
