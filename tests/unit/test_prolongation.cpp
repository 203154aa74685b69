// AMR level transfer (mesh/prolongation.hpp): prolongation exact for linear
// data (in the volume-centroid coordinate along r), restriction the
// volume-weighted mean, restrict(prolong(U)) == U to round-off (conservation)
// in planar and curvilinear blocks, no new extrema at a jump, and the
// admissibility fallback: a bin state next to packing beside an empty region
// with a strong gas jump prolongs to admissible fine cells only, conserving.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "grainshock/mesh/prolongation.hpp"
#include "grainshock/physics/coupling/conserved_admissible.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"

namespace gs = grainshock;

namespace {

struct Blocks {
  gs::BlockGrid grid;
  gs::LevelTransfer t;
  gs::LevelField coarse, fine, back;  // back: restriction of fine
  std::vector<gs::ChildPair> pairs;
  Kokkos::View<gs::ChildPair*> pair_view;
  double r_lower = 0, dr = 1, dy = 1;
};

// One coarse block of n^dim cells (2 ghosts) on [r0, r0 + n dr] x [0, n dy],
// and its 2^dim children.
Blocks make_blocks(int dim, int n, int ncomp, gs::GeometryKind geometry, double r0) {
  Blocks B;
  B.grid.dim = dim;
  B.grid.geometry = geometry;
  for (int d = 0; d < 3; ++d) B.grid.cells[d] = d < dim ? n : 1;
  B.t = gs::LevelTransfer::of(B.grid, ncomp);
  B.r_lower = r0;
  B.dr = 1.0 / n;
  B.dy = 1.0 / n;
  const int nchild = 1 << dim;
  B.coarse = gs::LevelField("coarse", 1, ncomp, B.grid.extent(2), B.grid.extent(1), B.grid.extent(0));
  B.fine = gs::LevelField("fine", nchild, ncomp, B.grid.extent(2), B.grid.extent(1), B.grid.extent(0));
  B.back = gs::LevelField("back", 1, ncomp, B.grid.extent(2), B.grid.extent(1), B.grid.extent(0));
  for (int c = 0; c < nchild; ++c) {
    gs::ChildPair p;
    p.coarse = 0;
    p.fine = c;
    p.child[0] = c & 1;
    p.child[1] = (c >> 1) & 1;
    p.child[2] = (c >> 2) & 1;
    p.r_lower = r0;
    p.dr = B.dr;
    B.pairs.push_back(p);
  }
  B.pair_view = Kokkos::View<gs::ChildPair*>("pairs", B.pairs.size());
  auto h = Kokkos::create_mirror_view(B.pair_view);
  for (size_t m = 0; m < B.pairs.size(); ++m) h(m) = B.pairs[m];
  Kokkos::deep_copy(B.pair_view, h);
  return B;
}

// Fills the coarse block, ghosts included, with f(component, x-centroid, y).
void fill_coarse(Blocks& B, const std::function<double(int, double, double)>& f) {
  auto h = Kokkos::create_mirror_view(B.coarse);
  const int g0 = B.t.ghosts[0], g1 = B.t.ghosts[1];
  for (int c = 0; c < B.t.ncomp; ++c)
    for (int j = 0; j < B.grid.extent(1); ++j)
      for (int i = 0; i < B.grid.extent(0); ++i) {
        const double a = B.r_lower + (i - g0) * B.dr;
        const double x = gs::radial_centroid(B.grid.geometry, a, a + B.dr);
        const double y = (j - g1 + 0.5) * B.dy;
        h(0, c, 0, j, i) = f(c, x, y);
      }
  Kokkos::deep_copy(B.coarse, h);
}

void prolong(Blocks& B) {
  Kokkos::parallel_for("test::prolong", B.t.policy(static_cast<int>(B.pairs.size())),
                       gs::ProlongateToChild{B.coarse, B.fine, B.pair_view, B.t});
}
void restrict_back(Blocks& B) {
  Kokkos::parallel_for("test::restrict", B.t.policy(static_cast<int>(B.pairs.size())),
                       gs::RestrictToParent{B.fine, B.back, B.pair_view, B.t});
}

// Position (x centroid, y centre) of fine cell (i, j) of child c.
void fine_position(const Blocks& B, int c, int i, int j, double& x, double& y) {
  const double dr = 0.5 * B.dr;
  const double a = B.r_lower + (B.pairs[c].child[0] * B.grid.cells[0] / 2) * B.dr + (i - B.t.ghosts[0]) * dr;
  x = gs::radial_centroid(B.grid.geometry, a, a + dr);
  y = (B.pairs[c].child[1] * B.grid.cells[1] / 2) * B.dy + (j - B.t.ghosts[1] + 0.5) * 0.5 * B.dy;
}

// Largest |restricted - coarse| over the coarse interior, relative to max |coarse|.
double conservation_error(const Blocks& B) {
  auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), B.coarse);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), B.back);
  double err = 0, scale = 0;
  for (int comp = 0; comp < B.t.ncomp; ++comp)
    for (int j = B.t.ghosts[1]; j < B.t.ghosts[1] + B.grid.cells[1]; ++j)
      for (int i = B.t.ghosts[0]; i < B.t.ghosts[0] + B.grid.cells[0]; ++i) {
        err = std::max(err, std::fabs(r(0, comp, 0, j, i) - c(0, comp, 0, j, i)));
        scale = std::max(scale, std::fabs(c(0, comp, 0, j, i)));
      }
  return err / scale;
}

}  // namespace

TEST(Prolongation, ExactForLinearDataAndConservativeInEveryGeometry) {
  struct Case {
    int dim;
    gs::GeometryKind geometry;
    double r0;
  };
  for (const Case& k : {Case{1, gs::GeometryKind::Cartesian, 0.0}, Case{2, gs::GeometryKind::Cartesian, -0.3},
                        Case{1, gs::GeometryKind::Spherical, 0.5}, Case{2, gs::GeometryKind::Axisymmetric, 0.25},
                        Case{1, gs::GeometryKind::Cylindrical, 0.0}}) {
    auto B = make_blocks(k.dim, 8, 2, k.geometry, k.r0);
    auto linear = [&](int c, double x, double y) { return (c + 1.0) * (3.0 + 2.0 * x - (k.dim > 1 ? 1.5 * y : 0.0)); };
    fill_coarse(B, linear);
    prolong(B);
    auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), B.fine);
    double worst = 0;
    for (size_t c = 0; c < B.pairs.size(); ++c)
      for (int comp = 0; comp < 2; ++comp)
        for (int j = B.t.ghosts[1]; j < B.t.ghosts[1] + B.grid.cells[1]; ++j)
          for (int i = B.t.ghosts[0]; i < B.t.ghosts[0] + B.grid.cells[0]; ++i) {
            double x, y;
            fine_position(B, static_cast<int>(c), i, j, x, y);
            worst = std::max(worst, std::fabs(f(c, comp, 0, j, i) - linear(comp, x, y)));
          }
    EXPECT_LT(worst, 1e-12) << "dim " << k.dim << " geometry " << static_cast<int>(k.geometry);
    // Random data: restriction undoes prolongation (conservation).
    std::mt19937 rng(7);
    fill_coarse(B, [&](int, double, double) { return std::uniform_real_distribution<double>(0.5, 2.0)(rng); });
    prolong(B);
    restrict_back(B);
    EXPECT_LT(conservation_error(B), 1e-14) << "dim " << k.dim << " geometry " << static_cast<int>(k.geometry);
  }
}

TEST(Prolongation, LimitedAtAJumpNoNewExtrema) {
  auto B = make_blocks(2, 8, 1, gs::GeometryKind::Cartesian, 0.0);
  fill_coarse(B, [](int, double x, double y) { return x + 0.3 * y < 0.5 ? 10.0 : 1.0; });
  prolong(B);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), B.fine);
  double lo = 1e300, hi = -1e300;
  for (size_t c = 0; c < B.pairs.size(); ++c)
    for (int j = 2; j < 10; ++j)
      for (int i = 2; i < 10; ++i) lo = std::min(lo, f(c, 0, 0, j, i)), hi = std::max(hi, f(c, 0, 0, j, i));
  EXPECT_GE(lo, 1.0);
  EXPECT_LE(hi, 10.0);
}

// A strict check (component 0 <= 1) on data whose slopes overshoot it: each
// coarse cell with a failing child falls back to its own value, so every
// fine cell passes and restriction still returns the coarse data.
struct AtMostOne {
  KOKKOS_INLINE_FUNCTION bool operator()(const gs::LevelField& U, int b, int k, int j, int i) const {
    return U(b, 0, k, j, i) <= 1.0;
  }
};

TEST(Prolongation, FallsBackToTheCoarseValueWhereAFineCellIsInadmissible) {
  auto B = make_blocks(2, 8, 1, gs::GeometryKind::Cartesian, 0.0);
  fill_coarse(B, [](int, double x, double) { return 0.6 + 0.5 * x; });  // <= 1 at coarse centres for x < 0.8
  prolong(B);
  long replaced = 0;
  Kokkos::parallel_reduce("test::admissible", B.t.policy(4),
                          gs::KeepAdmissible<AtMostOne>{B.coarse, B.fine, B.pair_view, B.t, AtMostOne{}}, replaced);
  EXPECT_GT(replaced, 0);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), B.fine);
  auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), B.coarse);
  for (size_t n = 0; n < B.pairs.size(); ++n)
    for (int j = 2; j < 10; ++j)
      for (int i = 2; i < 10; ++i) {
        // Only cells under a coarse value <= 1 can be admissible at all.
        const int ic = 2 + B.pairs[n].child[0] * 4 + (i - 2) / 2, jc = 2 + B.pairs[n].child[1] * 4 + (j - 2) / 2;
        if (c(0, 0, 0, jc, ic) <= 1.0) {
          EXPECT_LE(f(n, 0, 0, j, i), 1.0);
        }
      }
  restrict_back(B);
  EXPECT_LT(conservation_error(B), 1e-14);
}

namespace {

// Fine cells (block n, row j, column i) that fail the admissibility check,
// counted where the fine field lives (a functor: the check takes the
// device's view type, so a host loop over a mirror would not compile for CUDA).
struct CountInadmissible {
  gs::FieldView fine;
  gs::ConservedStateAdmissible check;
  KOKKOS_INLINE_FUNCTION void operator()(const int n, const int j, const int i, long& bad) const {
    bad += !check(fine, n, 0, j, i);
  }
};

}  // namespace

// A bin at alpha 0.64 (packing 0.65) next to a region without it, with a
// 100:1 gas pressure and density jump and opposing velocities: after the
// fallback every fine cell passes the solver's own admissibility check, and
// every conserved total is kept.
TEST(Prolongation, GranularStateNearPackingStaysAdmissible) {
  gs::VariableLayout v;
  v.dim = 2;
  v.nbins = 1;
  gs::BinSet bins;
  bins.n = 1;
  bins.mat[0].diameter = 1e-4;
  bins.mat[0].density = 2500;
  bins.mat[0].cv = 800;
  const gs::gas::IdealGas eos;
  auto B = make_blocks(2, 8, v.num_conserved(), gs::GeometryKind::Cartesian, 0.0);
  auto h = Kokkos::create_mirror_view(B.coarse);
  for (int j = 0; j < B.grid.extent(1); ++j)
    for (int i = 0; i < B.grid.extent(0); ++i) {
      const bool left = i + 0.5 * j < 7;
      gs::MixturePrimitive w;
      w.gas.rho = left ? 1.2 : 0.012;
      w.gas.p = left ? 1e5 : 1e3;
      w.gas.u[0] = left ? 300.0 : -300.0;
      w.bin[0].alpha = left ? 0.64 - 0.01 * (j % 3) : 0.0;
      w.bin[0].u[0] = left ? 50.0 : 0.0;
      w.bin[0].theta = left ? 10.0 : 0.0;
      w.bin[0].T = 300;
      double u[gs::kMaxConserved];
      gs::mixture_to_conserved(w, v, bins, gs::gas::single_gas(eos), u);
      for (int c = 0; c < v.num_conserved(); ++c) h(0, c, 0, j, i) = u[c];
    }
  Kokkos::deep_copy(B.coarse, h);
  prolong(B);
  const gs::ConservedStateAdmissible check{v, eos, bins, 0.65};
  long replaced = 0;
  Kokkos::parallel_reduce("test::admissible", B.t.policy(4),
                          gs::KeepAdmissible<gs::ConservedStateAdmissible>{B.coarse, B.fine, B.pair_view, B.t, check},
                          replaced);
  long bad = 0;
  using Cells = Kokkos::MDRangePolicy<Kokkos::Rank<3>>;
  Kokkos::parallel_reduce("test::inadmissible_fine_cells",
                          Cells({0, 2, 2}, {static_cast<int>(B.pairs.size()), 10, 10}),
                          CountInadmissible{B.fine, check}, bad);
  std::printf("near-packing prolongation: %ld coarse cells fell back to constant, %ld inadmissible fine cells\n",
              replaced, bad);
  EXPECT_EQ(bad, 0);
  restrict_back(B);
  EXPECT_LT(conservation_error(B), 1e-14);
}
