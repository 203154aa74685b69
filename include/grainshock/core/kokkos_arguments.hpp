#pragma once
// Checks the --kokkos-* arguments and OMP_NUM_THREADS before Kokkos sees
// them: Kokkos 3.4 keeps a fixed table of 512 threads and crashes past it,
// and reports a non-number as an exception from deep inside its start-up.
#include <string>
#include <vector>

namespace grainshock {

constexpr int kMaxThreads = 512;

// "" if Kokkos may be started with these, else the message for the user.
// `omp_num_threads` is the environment's OMP_NUM_THREADS (nullptr if unset).
std::string check_kokkos_arguments(const std::vector<std::string>& args, const char* omp_num_threads);

}  // namespace grainshock
