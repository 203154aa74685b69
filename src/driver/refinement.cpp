#include "grainshock/driver/refinement.hpp"

#include <algorithm>

namespace grainshock {

std::vector<int> zone_refinement_flags(const Mesh& mesh, const RefinementConfig& refinement) {
  const BlockGrid& g = mesh.grid();
  std::vector<int> flags(mesh.boxes().size(), 0);
  for (size_t b = 0; b < flags.size(); ++b) {
    const BlockBox& box = mesh.boxes()[b];
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) lo[d] = box.lower[d], hi[d] = box.upper(d, g.cells[d]);
    int want = 0;
    for (const auto& zone : refinement.zones)
      if (zone.region.overlaps(lo, hi, g.dim)) want = std::max(want, std::min(zone.level, refinement.max_level));
    if (box.level < want) flags[b] = 1;
  }
  return flags;
}

BlockTree initial_tree(const RunConfig& config) {
  Mesh mesh(config.grid, config.boundary, Mesh::root_tree(config.grid, config.boundary, config.refinement.max_level));
  for (int pass = 0; pass < config.refinement.max_level; ++pass) {
    const std::vector<int> flags = zone_refinement_flags(mesh, config.refinement);
    if (std::none_of(flags.begin(), flags.end(), [](int f) { return f != 0; })) break;
    mesh.adapt(flags);
  }
  return mesh.tree();
}

}  // namespace grainshock
