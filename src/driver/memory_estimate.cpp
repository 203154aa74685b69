#include "grainshock/driver/memory_estimate.hpp"

#include <Kokkos_Core.hpp>
#if defined(KOKKOS_ENABLE_CUDA)
#include <cuda_runtime_api.h>
#endif

#include <cstdio>
#include <fstream>
#include <sstream>

#include "grainshock/driver/refinement.hpp"
#include "grainshock/io/snapshot.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

namespace {

// Kokkos' own device is the host on CPU builds: the fields count as host memory.
constexpr bool kFieldsOnHost =
    std::is_same<Kokkos::DefaultExecutionSpace::memory_space, Kokkos::HostSpace>::value;

double read_number(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return -1;
  try {
    return std::stod(word);
  } catch (const std::exception&) {
    return -1;
  }
}

double meminfo_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  return -1;
}

}  // namespace

MemoryEstimate estimate_memory(const RunConfig& cfg) {
  const BlockGrid& g = cfg.grid;
  VariableLayout v;
  v.dim = g.dim;
  v.nbins = cfg.granular.bins.n;
  v.nspecies = cfg.species.n;
  MemoryEstimate e;
  long long per_block = 1;
  for (int d = 0; d < 3; ++d) per_block *= g.extent(d);
  // The initial tree the zones give (mesh.adapt may grow it as the run goes).
  const long long blocks = cfg.refinement.max_level > 0 ? initial_tree(cfg).num_leaves() : g.num_blocks();
  e.cells_with_ghosts = per_block * blocks;
  long long doubles = SolutionFields::components_per_cell(g.dim, v, cfg.integrator == Integrator::Rk4);
  if (v.nbins > 0) doubles += v.num_conserved();  // the start-of-step copy for step retries
  e.field_bytes_per_cell = 8.0 * doubles;
  e.field_bytes = e.field_bytes_per_cell * static_cast<double>(e.cells_with_ghosts);
  // A snapshot holds each output field once in host arrays and once in the
  // HDF5 file image; GPU builds also mirror W and C to the host.
  const double interior = static_cast<double>(blocks) * g.cells[0] * g.cells[1] * g.cells[2];
  const double outputs = 2.0 * 8.0 * snapshot_field_names(v, cfg.species_names).size() * interior;
  const double mirrors = kFieldsOnHost ? 0.0
                                       : 8.0 * (v.num_primitive() + (v.nbins > 0 ? v.num_closures() : 0)) *
                                             static_cast<double>(e.cells_with_ghosts);
  e.host_bytes = outputs + mirrors + (kFieldsOnHost ? e.field_bytes : 0.0);
  return e;
}

double available_host_memory(std::string* source) {
  double avail = meminfo_available();
  std::string from = "MemAvailable in /proc/meminfo";
  const double limit = read_number("/sys/fs/cgroup/memory.max"), used = read_number("/sys/fs/cgroup/memory.current");
  if (limit > 0 && used >= 0 && (avail < 0 || limit - used < avail)) {
    avail = limit - used;
    from = "the cgroup limit /sys/fs/cgroup/memory.max less its usage";
  }
  if (source) *source = from;
  return avail;
}

double available_device_memory() {
  if (kFieldsOnHost) return -1;
#if defined(KOKKOS_ENABLE_CUDA)
  size_t free_bytes = 0, total_bytes = 0;
  if (cudaMemGetInfo(&free_bytes, &total_bytes) == cudaSuccess) return static_cast<double>(free_bytes);
#endif
  return -1;
}

std::string device_memory_shortfall(const MemoryEstimate& need, double available) {
  if (kFieldsOnHost || available < 0 || need.field_bytes <= available) return "";
  std::ostringstream m;
  m << "the run needs about " << human_bytes(need.field_bytes) << " of device memory ("
    << static_cast<long long>(need.field_bytes_per_cell) << " bytes per cell for " << need.cells_with_ghosts
    << " cells with ghosts) but " << human_bytes(available)
    << " is free on the device; use fewer mesh.cells, or pass --ignore-memory-limit to try anyway";
  return m.str();
}

std::string memory_shortfall(const MemoryEstimate& need, double available, const std::string& source) {
  if (available < 0 || need.host_bytes <= available) return "";
  std::ostringstream m;
  m << "the run needs about " << human_bytes(need.host_bytes) << " of memory ("
    << static_cast<long long>(need.field_bytes_per_cell) << " bytes per cell for " << need.cells_with_ghosts
    << " cells with ghosts, plus output buffers) but " << human_bytes(available) << " is available (" << source
    << "); use fewer mesh.cells, or pass --ignore-memory-limit to run anyway";
  return m.str();
}

std::string describe_memory(const MemoryEstimate& need, double available) {
  std::ostringstream m;
  m << "needs about " << human_bytes(need.host_bytes) << " of host memory";
  if (!kFieldsOnHost) m << " and " << human_bytes(need.field_bytes) << " of device memory";
  m << " (" << static_cast<long long>(need.field_bytes_per_cell) << " bytes per cell, " << need.cells_with_ghosts
    << " cells with ghosts); " << (available >= 0 ? human_bytes(available) : std::string("unknown")) << " available";
  return m.str();
}

}  // namespace grainshock
