#pragma once
// Host copies of the output fields of one time, gathered from the device
// once and shared by every writer.
#include <string>
#include <vector>

#include "grainshock/driver/simulation.hpp"

namespace grainshock {

struct Snapshot {
  double time = 0;
  long step = 0;
  BlockGrid grid;
  std::vector<BlockBox> boxes;              // per block: level, corner, cell size
  std::vector<std::string> names;           // "gas.rho", ...
  std::vector<std::vector<double>> values;  // per field: (block, k, j, i) interior cells
  BinSet bins;                              // particle materials (bins.n == 0: gas only)
  std::vector<std::string> bin_names;
};

// Names of the output fields of a layout, in file order.
std::vector<std::string> snapshot_field_names(const VariableLayout& layout);
// Primitive output fields of the current state (gas.rho, gas.u[, v, w],
// gas.p, gas.T, ...) of the whole mesh, on rank 0 (every rank calls it; the
// others get only the time and names).
Snapshot take_snapshot(Simulation& sim);

}  // namespace grainshock
