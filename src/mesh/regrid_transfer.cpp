#include "grainshock/mesh/regrid_transfer.hpp"

namespace grainshock {

RegridPlan make_regrid_plan(const Mesh& before, const Mesh& now, const std::vector<BlockTree::Origin>& origins) {
  RegridPlan plan;
  const auto& leaves = now.tree().leaves();
  const int dim = now.grid().dim;
  for (size_t n = 0; n < origins.size(); ++n) {
    const auto& o = origins[n];
    switch (o.kind) {
      case BlockTree::Origin::Kind::Same: plan.same.push_back({o.old_leaf, static_cast<int>(n)}); break;
      case BlockTree::Origin::Kind::Refined: {
        ChildPair p;
        p.coarse = o.old_leaf;
        p.fine = static_cast<int>(n);
        for (int d = 0; d < dim; ++d) p.child[d] = static_cast<int>(leaves[n].lx[d] & 1);
        p.r_lower = before.boxes()[o.old_leaf].lower[0];
        p.dr = before.boxes()[o.old_leaf].dx[0];
        plan.refined.push_back(p);
        break;
      }
      case BlockTree::Origin::Kind::Coarsened: {
        const LogicalLocation parent = leaves[n];
        for (int c = 0; c < (1 << dim); ++c) {
          ChildPair p;
          p.coarse = static_cast<int>(n);
          for (int d = 0; d < dim; ++d) p.child[d] = (c >> d) & 1;
          p.fine = before.tree().leaf_index(parent.child(p.child[0], p.child[1], p.child[2]));
          p.r_lower = now.boxes()[n].lower[0];
          p.dr = now.boxes()[n].dx[0];
          plan.coarsened.push_back(p);
        }
        break;
      }
    }
  }
  return plan;
}

}  // namespace grainshock
