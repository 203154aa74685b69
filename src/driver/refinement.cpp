#include "grainshock/driver/refinement.hpp"

#include <algorithm>

namespace grainshock {

namespace {

// The lowest level the zones hold a block at.
int zone_level(const Mesh& mesh, const RefinementConfig& refinement, size_t b) {
  const BlockGrid& g = mesh.grid();
  const BlockBox& box = mesh.boxes()[b];
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) lo[d] = box.lower[d], hi[d] = box.upper(d, g.cells[d]);
  int want = 0;
  for (const auto& zone : refinement.zones)
    if (zone.region.overlaps(lo, hi, g.dim)) want = std::max(want, std::min(zone.level, refinement.max_level));
  return want;
}

}  // namespace

std::vector<int> adaptation_flags(const Mesh& mesh, const RefinementConfig& refinement,
                                  const std::vector<BlockIndicators>& per_criterion) {
  const int nb = mesh.grid().num_blocks(), dim = mesh.grid().dim;
  std::vector<int> flags(nb, 0);
  for (int b = 0; b < nb; ++b) {
    // The largest indicator of each criterion over the block and what its
    // neighbours' buffers facing it hold.
    std::vector<double> seen(per_criterion.size());
    for (size_t c = 0; c < per_criterion.size(); ++c) seen[c] = per_criterion[c][b][13];
    for (int oz = dim > 2 ? -1 : 0; oz <= (dim > 2 ? 1 : 0); ++oz)
      for (int oy = dim > 1 ? -1 : 0; oy <= (dim > 1 ? 1 : 0); ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          if (!ox && !oy && !oz) continue;
          const NeighborSet n = mesh.tree().neighbors(b, {ox, oy, oz});
          const int facing = offset_index(-ox, -oy, -oz);
          for (int leaf : n.leaves)
            for (size_t c = 0; c < per_criterion.size(); ++c)
              seen[c] = std::max(seen[c], per_criterion[c][leaf][facing]);
        }
    bool refine = false, coarsen = !per_criterion.empty();
    for (size_t c = 0; c < per_criterion.size(); ++c) {
      refine = refine || seen[c] > refinement.criteria[c].refine;
      coarsen = coarsen && seen[c] < refinement.criteria[c].derefine;
    }
    const int level = mesh.boxes()[b].level, held = zone_level(mesh, refinement, b);
    if (refine || level < held)
      flags[b] = 1;
    else if (coarsen && level > held)
      flags[b] = -1;
  }
  return flags;
}

std::vector<int> zone_refinement_flags(const Mesh& mesh, const RefinementConfig& refinement) {
  std::vector<int> flags(mesh.boxes().size(), 0);
  for (size_t b = 0; b < flags.size(); ++b)
    if (mesh.boxes()[b].level < zone_level(mesh, refinement, b)) flags[b] = 1;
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
