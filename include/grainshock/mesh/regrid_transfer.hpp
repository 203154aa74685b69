#pragma once
// Moving a field from the mesh before a regrid to the mesh after it: blocks
// that stay are copied whole, new children are prolonged from their old
// parent (with the admissibility fallback of mesh/prolongation.hpp), new
// parents are restricted from their old children. The old field's ghosts
// must be filled (prolongation slopes read them); the new field's are not.
#include <Kokkos_Core.hpp>
#include <string>
#include <vector>

#include "grainshock/mesh/block_tree.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/mesh/prolongation.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

// Copies every cell of block pairs (old slot, new slot).
struct CopyBlocks {
  FieldView from, to;
  Kokkos::View<const int* [2]> pairs;
  KOKKOS_INLINE_FUNCTION void operator()(const int n, const int k, const int j, const int i) const {
    const int a = pairs(n, 0), b = pairs(n, 1);
    for (int c = 0; c < static_cast<int>(from.extent(1)); ++c) to(b, c, k, j, i) = from(a, c, k, j, i);
  }
};

struct RegridPlan {
  std::vector<std::array<int, 2>> same;  // (old slot, new slot)
  std::vector<ChildPair> refined;        // coarse: old parent slot, fine: new slot
  std::vector<ChildPair> coarsened;      // coarse: new slot, fine: old child slot
  bool changed() const { return !refined.empty() || !coarsened.empty(); }
};

// Where each block of `now` comes from in `before` (Mesh::adapt's origins),
// in global slots, for every block of the tree.
RegridPlan make_regrid_plan(const Mesh& before, const Mesh& now, const std::vector<BlockTree::Origin>& origins);

// This rank's share of a plan: the old blocks its new blocks come from,
// moved here from the ranks that held them (whole, ghosts included), and
// the plan's entries for its new blocks in the indices of `sources` (old
// own blocks first, then the ones received) and of its new blocks. On one
// rank: `from` and the plan as they are.
struct LocalRegrid {
  FieldView sources;
  RegridPlan plan;
};
LocalRegrid gather_regrid_sources(const FieldView& from, const Mesh& before, const Mesh& now, const RegridPlan& plan);

// The field on the new mesh; `fallback_cells` counts the coarse cells whose
// children took the coarse value because a prolonged child was not admissible.
// ADMISSIBLE: bool operator()(const FieldView&, int b, int k, int j, int i).
template <class Admissible>
FieldView transfer_field(const FieldView& from, const Mesh& now, const RegridPlan& plan, const Admissible& admissible,
                         long& fallback_cells) {
  const BlockGrid& g = now.grid();
  const int ncomp = static_cast<int>(from.extent(1));
  FieldView to = make_field(from.label().c_str(), g, ncomp);
  if (!plan.same.empty()) {
    Kokkos::View<int* [2]> pairs("regrid::same", plan.same.size());
    auto h = Kokkos::create_mirror_view(pairs);
    for (size_t n = 0; n < plan.same.size(); ++n) h(n, 0) = plan.same[n][0], h(n, 1) = plan.same[n][1];
    Kokkos::deep_copy(pairs, h);
    Kokkos::parallel_for("mesh::regrid_copy",
                         Kokkos::MDRangePolicy<Kokkos::Rank<4>>({0, 0, 0, 0}, {static_cast<int>(plan.same.size()),
                                                                             g.extent(2), g.extent(1), g.extent(0)}),
                         CopyBlocks{from, to, pairs});
  }
  const LevelTransfer t = LevelTransfer::of(g, ncomp);
  auto upload = [](const std::vector<ChildPair>& v, const char* label) {
    Kokkos::View<ChildPair*> d(std::string(label), v.size());
    auto h = Kokkos::create_mirror_view(d);
    for (size_t n = 0; n < v.size(); ++n) h(n) = v[n];
    Kokkos::deep_copy(d, h);
    return d;
  };
  fallback_cells = 0;
  if (!plan.refined.empty()) {
    const auto pairs = upload(plan.refined, "regrid::refined");
    const int np = static_cast<int>(plan.refined.size());
    Kokkos::parallel_for("mesh::regrid_prolong", t.policy(np), ProlongateToChild{from, to, pairs, t});
    Kokkos::parallel_reduce("mesh::regrid_keep_admissible", t.policy(np),
                            KeepAdmissible<Admissible>{from, to, pairs, t, admissible}, fallback_cells);
  }
  if (!plan.coarsened.empty()) {
    const auto pairs = upload(plan.coarsened, "regrid::coarsened");
    Kokkos::parallel_for("mesh::regrid_restrict", t.policy(static_cast<int>(plan.coarsened.size())),
                         RestrictToParent{from, to, pairs, t});
  }
  return to;
}

}  // namespace grainshock
