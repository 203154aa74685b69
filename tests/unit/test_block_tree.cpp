// The AMR block tree (mesh/block_tree.hpp): Morton order, refinement and
// coarsening, 2:1 balance checked against an independent brute-force test of
// every touching pair of leaves, neighbour queries, the data origin of every
// new leaf, and the partition of leaves over ranks by cost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>

#include "grainshock/mesh/block_tree.hpp"

namespace gs = grainshock;
using Kind = gs::NeighborSet::Kind;

namespace {

// Extent of a leaf on the finest lattice (level `finest`) along d: [lo, hi).
std::pair<std::int64_t, std::int64_t> extent(const gs::LogicalLocation& l, int d, int finest) {
  const int s = finest - l.level;
  return {l.lx[d] << s, (l.lx[d] + 1) << s};
}

// Whether two leaves share a face, edge or corner (closed boxes intersect),
// trying every periodic image of b.
bool touching(const gs::BlockTree& t, const gs::LogicalLocation& a, const gs::LogicalLocation& b) {
  const int F = t.max_level();
  const int dim = t.dim();
  for (int sz = -1; sz <= 1; ++sz)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sx = -1; sx <= 1; ++sx) {
        const int shift[3] = {sx, sy, sz};
        bool ok = true;
        for (int d = 0; d < 3 && ok; ++d) {
          if (d >= dim || !t.periodic()[d]) {
            ok = shift[d] == 0;
            if (d >= dim) continue;
          }
          if (!ok) break;
          const std::int64_t period = static_cast<std::int64_t>(t.root_blocks()[d]) << F;
          const auto [alo, ahi] = extent(a, d, F);
          auto [blo, bhi] = extent(b, d, F);
          blo += shift[d] * period;
          bhi += shift[d] * period;
          ok = alo <= bhi && blo <= ahi;
        }
        if (ok) return true;
      }
  return false;
}

// Brute force over all pairs, independent of the tree's own neighbour search.
bool balanced_by_brute_force(const gs::BlockTree& t) {
  const auto& L = t.leaves();
  for (size_t i = 0; i < L.size(); ++i)
    for (size_t j = i + 1; j < L.size(); ++j)
      if (std::abs(L[i].level - L[j].level) > 1 && touching(t, L[i], L[j])) return false;
  return true;
}

// The leaves tile the domain: volumes add up, keys strictly increase.
void expect_tiling(const gs::BlockTree& t) {
  const int F = t.max_level(), dim = t.dim();
  long double volume = 0, domain = 1;
  for (int d = 0; d < dim; ++d) domain *= static_cast<long double>(t.root_blocks()[d]) * (1 << F);
  std::uint64_t prev = 0;
  for (size_t n = 0; n < t.leaves().size(); ++n) {
    const auto& l = t.leaves()[n];
    volume += std::pow(2.0L, dim * (F - l.level));
    const auto key = gs::morton_key(l, dim, F);
    if (n) {
      EXPECT_GT(key, prev) << "leaf " << n;
    }
    prev = key;
    EXPECT_EQ(t.leaf_index(l), static_cast<int>(n));
  }
  EXPECT_EQ(volume, domain);
}

gs::BlockTree tree2d(bool periodic, int max_level) { return gs::BlockTree(2, {4, 4, 1}, {periodic, periodic, false}, max_level); }

// Flags +1 on the leaf covering finest-lattice point p.
std::vector<int> refine_at(const gs::BlockTree& t, std::array<std::int64_t, 3> p) {
  std::vector<int> f(t.num_leaves(), 0);
  gs::LogicalLocation loc;
  loc.level = t.max_level();
  loc.lx = p;
  f.at(t.leaf_covering(loc)) = 1;
  return f;
}

}  // namespace

TEST(BlockTree, RootLeavesFollowTheMortonCurve) {
  const auto t = tree2d(false, 2);
  ASSERT_EQ(t.num_leaves(), 16);
  const std::int64_t expect[8][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}, {3, 0}, {2, 1}, {3, 1}};
  for (int n = 0; n < 8; ++n) {
    EXPECT_EQ(t.leaves()[n].lx[0], expect[n][0]) << n;
    EXPECT_EQ(t.leaves()[n].lx[1], expect[n][1]) << n;
  }
  expect_tiling(t);
  // A non-power-of-two root grid still tiles and orders.
  gs::BlockTree odd(3, {3, 5, 2}, {false, true, false}, 3);
  EXPECT_EQ(odd.num_leaves(), 30);
  expect_tiling(odd);
}

TEST(BlockTree, RefiningALeafReplacesItByItsChildrenInPlace) {
  for (int dim = 1; dim <= 3; ++dim) {
    gs::BlockTree t(dim, {2, 2, 2}, {false, false, false}, 3);
    const int n0 = t.num_leaves();
    std::vector<int> f(n0, 0);
    f[1] = 1;
    const auto target = t.leaves()[1];
    const auto origin = t.adapt(f);
    ASSERT_EQ(t.num_leaves(), n0 - 1 + (1 << dim)) << "dim " << dim;
    ASSERT_EQ(origin.size(), static_cast<size_t>(t.num_leaves()));
    for (int c = 0; c < (1 << dim); ++c) {
      EXPECT_EQ(t.leaves()[1 + c].parent(), target);
      EXPECT_EQ(origin[1 + c].kind, gs::BlockTree::Origin::Kind::Refined);
      EXPECT_EQ(origin[1 + c].old_leaf, 1);
    }
    EXPECT_EQ(origin[0].kind, gs::BlockTree::Origin::Kind::Same);
    EXPECT_EQ(origin.back().old_leaf, n0 - 1);
    expect_tiling(t);
  }
}

// Refining at one corner again and again pulls its neighbourhood along: at
// every step the brute-force pair check and the tree's own check agree that
// no two touching leaves differ by more than one level, across the periodic
// boundary too (the refined corner touches the far corners).
TEST(BlockTree, RepeatedRefinementKeepsTwoToOneBalance) {
  for (const bool periodic : {false, true}) {
    auto t = tree2d(periodic, 5);
    for (int round = 0; round < 5; ++round) {
      t.adapt(refine_at(t, {0, 0, 0}));
      EXPECT_TRUE(balanced_by_brute_force(t)) << "round " << round << " periodic " << periodic;
      EXPECT_TRUE(t.is_balanced());
      expect_tiling(t);
    }
    EXPECT_EQ(t.finest_level(), 5);
    // Periodic: the far corner leaf (3,3) at level 0 touches the refined
    // corner, so it must have been refined too.
    gs::LogicalLocation far;
    far.lx = {3, 3, 0};
    if (periodic)
      EXPECT_EQ(t.leaf_index(far), -1);
    else
      EXPECT_GE(t.leaf_index(far), 0);
  }
}

TEST(BlockTree, NeighboursAcrossFacesCornersAndLevels) {
  auto t = tree2d(false, 3);
  gs::LogicalLocation a;
  a.lx = {1, 1, 0};
  std::vector<int> f(t.num_leaves(), 0);
  f[t.leaf_index(a)] = 1;
  t.adapt(f);
  gs::LogicalLocation left;
  left.lx = {0, 1, 0};
  const int l = t.leaf_index(left);
  ASSERT_GE(l, 0);
  // Across +x: the two children of (1,1) on their low-x side.
  const auto fine = t.neighbors(l, {1, 0, 0});
  EXPECT_EQ(fine.kind, Kind::Finer);
  ASSERT_EQ(fine.leaves.size(), 2u);
  for (int n : fine.leaves) {
    EXPECT_EQ(t.leaves()[n].level, 1);
    EXPECT_EQ(t.leaves()[n].lx[0], 2);
  }
  // From (0,0) across the +x+y corner: one child of (1,1), (2,2) on level 1.
  gs::LogicalLocation origin;
  const auto corner = t.neighbors(t.leaf_index(origin), {1, 1, 0});
  ASSERT_EQ(corner.kind, Kind::Finer);
  ASSERT_EQ(corner.leaves.size(), 1u);
  EXPECT_EQ(t.leaves()[corner.leaves[0]].lx[0], 2);
  EXPECT_EQ(t.leaves()[corner.leaves[0]].lx[1], 2);
  // From that child back across -x: the coarser leaf.
  const auto coarse = t.neighbors(fine.leaves[0], {-1, 0, 0});
  EXPECT_EQ(coarse.kind, Kind::Coarser);
  EXPECT_EQ(coarse.leaves, std::vector<int>{l});
  // Same level, and the domain edge.
  EXPECT_EQ(t.neighbors(l, {0, 1, 0}).kind, Kind::SameLevel);
  EXPECT_EQ(t.neighbors(l, {-1, 0, 0}).kind, Kind::Boundary);
  // Periodic: the same query wraps to the far side.
  auto p = tree2d(true, 3);
  const auto wrapped = p.neighbors(p.leaf_index(left), {-1, 0, 0});
  EXPECT_EQ(wrapped.kind, Kind::SameLevel);
  EXPECT_EQ(p.leaves()[wrapped.leaves[0]].lx[0], 3);
}

TEST(BlockTree, CoarseningNeedsEverySiblingAndBalance) {
  auto t = tree2d(false, 3);
  const auto root = t.leaves();
  std::vector<int> all(t.num_leaves(), 1);
  t.adapt(all);
  ASSERT_EQ(t.num_leaves(), 64);
  // Three of four siblings asking is not enough.
  std::vector<int> f(t.num_leaves(), -1);
  f[0] = 0;
  auto origin = t.adapt(f);
  EXPECT_EQ(t.num_leaves(), 4 + 15);
  EXPECT_EQ(origin[0].kind, gs::BlockTree::Origin::Kind::Same);
  EXPECT_EQ(origin[4].kind, gs::BlockTree::Origin::Kind::Coarsened);
  EXPECT_EQ(origin[4].old_leaf, 4);
  // Now everything may coarsen: back to the root grid.
  t.adapt(std::vector<int>(t.num_leaves(), -1));
  EXPECT_EQ(t.leaves(), root);
  // Balance blocks a merge. Root (0,0) and root (3,3) split; then the
  // level-1 child at (1,1) splits again, which pulls roots (1,0), (0,1) and
  // (1,1) to level 1. Every level-1 leaf now asks to coarsen: root (3,3)'s
  // children merge; root (1,1)'s would touch level 2 at its corner, so they
  // stay.
  auto b = tree2d(false, 3);
  std::vector<int> two(b.num_leaves(), 0);
  gs::LogicalLocation r00, r33, r11;
  r33.lx = {3, 3, 0};
  r11.lx = {1, 1, 0};
  two[b.leaf_index(r00)] = two[b.leaf_index(r33)] = 1;
  b.adapt(two);
  b.adapt(refine_at(b, {4, 4, 0}));
  ASSERT_TRUE(balanced_by_brute_force(b));
  ASSERT_EQ(b.leaf_index(r11), -1);
  std::vector<int> coarsen(b.num_leaves(), 0);
  for (int n = 0; n < b.num_leaves(); ++n)
    if (b.leaves()[n].level == 1) coarsen[n] = -1;
  b.adapt(coarsen);
  EXPECT_TRUE(balanced_by_brute_force(b));
  EXPECT_GE(b.leaf_index(r33), 0);
  EXPECT_EQ(b.leaf_index(r11), -1);
  EXPECT_EQ(b.finest_level(), 2);
}

// Random flags, many rounds, 1D/2D/3D, periodic or not: the tree stays a
// balanced tiling in Morton order, and every new leaf's origin names old
// data that covers it.
TEST(BlockTree, RandomAdaptationStaysABalancedTiling) {
  std::mt19937 rng(20261216);
  for (int dim = 1; dim <= 3; ++dim)
    for (const bool periodic : {false, true}) {
      gs::BlockTree t(dim, {3, 2, 2}, {periodic, periodic, periodic}, dim == 3 ? 3 : 5);
      int merged = 0, split = 0;
      for (int round = 0; round < (dim == 3 ? 12 : 30); ++round) {
        const auto old = t.leaves();
        std::vector<int> f(t.num_leaves());
        // Alternate growth (30% refine, 10% coarsen) and pruning (90% coarsen).
        for (auto& x : f) {
          const int r = static_cast<int>(rng() % 10);
          x = round % 2 ? (r < 9 ? -1 : 0) : (r < 3 ? 1 : r < 4 ? -1 : 0);
        }
        const auto origin = t.adapt(f);
        ASSERT_TRUE(balanced_by_brute_force(t)) << "dim " << dim << " round " << round;
        ASSERT_TRUE(t.is_balanced());
        expect_tiling(t);
        for (int n = 0; n < t.num_leaves(); ++n) {
          const auto& now = t.leaves()[n];
          const auto& was = old.at(origin[n].old_leaf);
          switch (origin[n].kind) {
            case gs::BlockTree::Origin::Kind::Same: EXPECT_EQ(now, was); break;
            case gs::BlockTree::Origin::Kind::Refined:
              EXPECT_EQ(now.parent(), was);  // asked for, or pulled in by balance
              ++split;
              break;
            case gs::BlockTree::Origin::Kind::Coarsened:
              EXPECT_EQ(now.child(0, 0, 0), was);
              EXPECT_EQ(f[origin[n].old_leaf], -1);
              ++merged;
              break;
          }
        }
      }
      // Both directions really happened.
      EXPECT_GT(split, 0) << "dim " << dim;
      EXPECT_GT(merged, 0) << "dim " << dim;
    }
}

TEST(BlockTree, PartitionSplitsCostEvenlyAlongTheCurve) {
  EXPECT_EQ(gs::partition_by_cost(std::vector<double>(8, 1.0), 4), (std::vector<int>{0, 2, 4, 6, 8}));
  // One expensive leaf gets a rank to itself.
  EXPECT_EQ(gs::partition_by_cost({10, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}, 2), (std::vector<int>{0, 1, 11}));
  // More ranks than leaves: the spare ranks hold none, none holds a leaf twice.
  EXPECT_EQ(gs::partition_by_cost({1, 1}, 3), (std::vector<int>{0, 1, 2, 2}));
  EXPECT_EQ(gs::partition_by_cost({5, 5, 5}, 1), (std::vector<int>{0, 3}));
}

TEST(BlockTree, RefusesTreesItCannotIndex) {
  EXPECT_THROW(gs::BlockTree(4, {1, 1, 1}, {false, false, false}, 0), std::invalid_argument);
  EXPECT_THROW(gs::BlockTree(2, {0, 1, 1}, {false, false, false}, 0), std::invalid_argument);
  EXPECT_THROW(gs::BlockTree(1, {1 << 18, 1, 1}, {false, false, false}, 4), std::invalid_argument);
  EXPECT_THROW(gs::BlockTree(2, {2, 2, 1}, {false, false, false}, 21), std::invalid_argument);
}
