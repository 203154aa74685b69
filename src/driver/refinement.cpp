#include "grainshock/driver/refinement.hpp"

#include <algorithm>

namespace grainshock {

namespace {

// The lowest level the zones hold a block with box `box` at.
int zone_level(const BlockGrid& g, const RefinementConfig& refinement, const BlockBox& box) {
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
  const int nb = mesh.num_global_blocks(), dim = mesh.grid().dim;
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
    const int level = mesh.boxes()[b].level, held = zone_level(mesh.grid(), refinement, mesh.boxes()[b]);
    // A criterion refines below its max_level, and holds a block at most
    // at that level: finer blocks may coarsen whatever it sees.
    bool refine = false, coarsen = !per_criterion.empty();
    for (size_t c = 0; c < per_criterion.size(); ++c) {
      const auto& k = refinement.criteria[c];
      refine = refine || (seen[c] > k.refine && level < k.max_level);
      coarsen = coarsen && (seen[c] < k.derefine || level > k.max_level);
    }
    if (refine || level < held)
      flags[b] = 1;
    else if (coarsen && level > held)
      flags[b] = -1;
  }
  return flags;
}

BlockTree initial_tree(const RunConfig& config) {
  BlockTree tree = Mesh::root_tree(config.grid, config.boundary, config.refinement.max_level);
  for (int pass = 0; pass < config.refinement.max_level; ++pass) {
    std::vector<int> flags(tree.num_leaves(), 0);
    bool any = false;
    for (int n = 0; n < tree.num_leaves(); ++n) {
      const LogicalLocation& loc = tree.leaves()[n];
      if (loc.level < zone_level(config.grid, config.refinement, block_box(config.grid, loc))) flags[n] = 1, any = true;
    }
    if (!any) break;
    tree.adapt(flags);
  }
  return tree;
}

}  // namespace grainshock
