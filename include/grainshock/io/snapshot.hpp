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
  BlockGrid grid;                           // grid.num_blocks(): blocks of the whole mesh
  std::vector<BlockBox> boxes;              // per block of the mesh: level, corner, cell size
  std::vector<std::string> names;           // "gas.rho", ...
  // Per field: (block, k, j, i) interior cells of blocks [first_block,
  // first_block + own_blocks): this rank's, or all of them (one rank, or
  // after gather_snapshot).
  std::vector<std::vector<double>> values;
  int first_block = 0, own_blocks = 0;
  BinSet bins;                              // particle materials (bins.n == 0: gas only)
  std::vector<std::string> bin_names;
};

// Names of the output fields of a layout, in file order (`species`: the gas
// species' names, used with several).
std::vector<std::string> snapshot_field_names(const VariableLayout& layout,
                                              const std::vector<std::string>& species = {});
// Primitive output fields of the current state (gas.rho, gas.u[, v, w],
// gas.p, gas.T, ...) of this rank's blocks.
Snapshot take_snapshot(Simulation& sim);
// The snapshot of the whole mesh on rank 0 (every rank calls it; the others
// get it without values). The same snapshot on one rank.
Snapshot gather_snapshot(const Snapshot& local);

}  // namespace grainshock
