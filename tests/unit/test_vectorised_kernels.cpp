// The compile-time, branch-free kernels of the one-gas path against the
// general kernels they replace there (GasFaceFlux<DIR, MULTIPHASE, false>,
// MaxSignalRate): the same faces and cells, random states with jumps large
// enough that reconstructions go non-positive (the first-order fallback),
// every dimension, direction, reconstruction and limiter. They differ only
// where the compiler contracts a*b+c differently: within 1e-12 of a face's
// largest flux component (the states jump by up to 1e6). Also the ghost
// slabs (every ghost cell once, no interior cell) and the launchers'
// coverage of a range.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "grainshock/mesh/boundary.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/numerics/cfl.hpp"
#include "grainshock/physics/gas/gas_kernels.hpp"
#include "grainshock/physics/gas/one_gas_face_flux.hpp"
#include "tests/support/kernel_comparison.hpp"

namespace gs = grainshock;

namespace {

using gs::testing::field;
using gs::testing::small_grid;
using gs::testing::worst_relative_difference;

// Random primitives (rho, u.., p) with one cell in five a jump by a factor
// up to 1e3, so that some MUSCL face values come out non-positive.
void fill_random_primitives(const gs::FieldView& W, int dim, unsigned seed) {
  auto h = Kokkos::create_mirror_view(W);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  gs::testing::for_each_stored_cell(h, [&](size_t b, size_t k, size_t j, size_t i) {
    const bool jump = unit(rng) < 0.2;
    h(b, 0, k, j, i) = (0.2 + unit(rng)) * (jump ? 1e-3 + 1e3 * unit(rng) : 1.0);
    for (int d = 0; d < dim; ++d) h(b, 1 + d, k, j, i) = 4.0 * (unit(rng) - 0.5);
    h(b, dim + 1, k, j, i) = (0.1 + unit(rng)) * (jump ? 1e-3 + 1e3 * unit(rng) : 1.0);
  });
  Kokkos::deep_copy(W, h);
}

// Face quantities a granular run gives the gas kernel: the solids' face
// fraction and the dense-packing volume flux (zero on a third of the faces).
void fill_random_face_inputs(const gs::FieldView& A, const gs::VariableLayout& vars, unsigned seed) {
  auto h = Kokkos::create_mirror_view(A);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  gs::testing::for_each_stored_cell(h, [&](size_t b, size_t k, size_t j, size_t i) {
    h(b, vars.face_alpha_solid(), k, j, i) = 0.6 * unit(rng);
    const double phi = unit(rng) < 0.33 ? 0.0 : 0.2 * (unit(rng) - 0.5);
    h(b, vars.face_dense_volume_flux(), k, j, i) = phi;
  });
  Kokkos::deep_copy(A, h);
}

template <int DIR, bool MULTIPHASE>
void compare_face_fluxes(int dim, gs::Reconstruction rec, gs::Limiter lim, unsigned seed) {
  const gs::BlockGrid g = small_grid(dim);
  gs::VariableLayout vars;
  vars.dim = dim;
  const int np = dim + 2;
  gs::FieldView W = field("W", g, np), F_fast = field("F_fast", g, np), F_ref = field("F_ref", g, np);
  gs::FieldView A_fast = field("A_fast", g, 4), A_ref = field("A_ref", g, 4);
  fill_random_primitives(W, dim, seed);
  fill_random_face_inputs(A_fast, vars, seed + 1);
  Kokkos::deep_copy(A_ref, A_fast);
  gs::gas::IdealGas eos;
  eos.gamma = 1.3;
  gs::MusclScheme muscl;
  muscl.limiter = lim;
  const gs::CellRange faces = gs::interior_face_range(g, DIR);
  gs::gas::OneGasFaceFluxLauncher<DIR, MULTIPHASE>(W, F_fast, A_fast, vars, eos)("fast", faces, rec, muscl);
  Kokkos::parallel_for("reference", gs::cell_policy(faces),
                       gs::gas::GasFaceFlux<DIR, MULTIPHASE, false>{W, F_ref, A_ref, vars, eos, muscl, rec});
  const std::string what = "dim " + std::to_string(dim) + " dir " + std::to_string(DIR) +
                           (MULTIPHASE ? " multiphase" : "") + " reconstruction " +
                           std::to_string(static_cast<int>(rec)) + " limiter " + std::to_string(static_cast<int>(lim));
  EXPECT_LT(worst_relative_difference(F_fast, F_ref, np, faces), 1e-12) << what;
  if (MULTIPHASE) {
    EXPECT_LT(worst_relative_difference(A_fast, A_ref, 4, faces), 1e-12) << what << " (face pressure)";
  }
}

template <int DIR, bool MULTIPHASE>
void compare_all_schemes(int dim) {
  unsigned seed = 7 + 13 * dim + 5 * DIR;
  for (gs::Limiter lim : {gs::Limiter::Minmod, gs::Limiter::VanAlbada, gs::Limiter::None})
    compare_face_fluxes<DIR, MULTIPHASE>(dim, gs::Reconstruction::Muscl, lim, seed++);
  compare_face_fluxes<DIR, MULTIPHASE>(dim, gs::Reconstruction::FirstOrder, gs::Limiter::Minmod, seed++);
}

}  // namespace

TEST(VectorisedKernels, OneGasFaceFluxEqualsTheGeneralKernelInEveryDimensionAndScheme) {
  compare_all_schemes<0, false>(1);
  compare_all_schemes<0, false>(2);
  compare_all_schemes<1, false>(2);
  compare_all_schemes<0, false>(3);
  compare_all_schemes<1, false>(3);
  compare_all_schemes<2, false>(3);
}

TEST(VectorisedKernels, OneGasMultiphaseFaceFluxEqualsTheGeneralKernel) {
  compare_all_schemes<0, true>(1);
  compare_all_schemes<1, true>(2);
  compare_all_schemes<2, true>(3);
}

TEST(VectorisedKernels, GhostSlabsHoldEveryGhostCellOnceAndNoInteriorCell) {
  for (int dim = 1; dim <= 3; ++dim) {
    const gs::BlockGrid g = small_grid(dim);
    gs::CellRange slabs[6];
    const int n = gs::ghost_slabs(g, slabs);
    EXPECT_EQ(n, 2 * dim);
    std::vector<int> seen(static_cast<size_t>(g.extent(0)) * g.extent(1) * g.extent(2), 0);
    for (int s = 0; s < n; ++s) {
      EXPECT_EQ(slabs[s].lo[0], 0);
      EXPECT_EQ(slabs[s].hi[0], g.num_blocks());
      for (int k = slabs[s].lo[1]; k < slabs[s].hi[1]; ++k)
        for (int j = slabs[s].lo[2]; j < slabs[s].hi[2]; ++j)
          for (int i = slabs[s].lo[3]; i < slabs[s].hi[3]; ++i) ++seen[(static_cast<size_t>(k) * g.extent(1) + j) * g.extent(0) + i];
    }
    for (int k = 0; k < g.extent(2); ++k)
      for (int j = 0; j < g.extent(1); ++j)
        for (int i = 0; i < g.extent(0); ++i) {
          const int at[3] = {i, j, k};
          bool ghost = false;
          for (int d = 0; d < dim; ++d) ghost = ghost || at[d] < g.ng || at[d] >= g.ng + g.cells[d];
          EXPECT_EQ(seen[(static_cast<size_t>(k) * g.extent(1) + j) * g.extent(0) + i], ghost ? 1 : 0)
              << "dim " << dim << " cell " << i << "," << j << "," << k;
        }
  }
}

namespace {

// Adds one to every component of every cell it is called for.
struct CountVisits {
  gs::FieldView V;
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int c, const int k, const int j, const int i) const {
    V(b, c, k, j, i) += 1.0;
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    for (int c = 0; c < static_cast<int>(V.extent(1)); ++c) V(b, c, k, j, i) += 1.0;
  }
};

// The visit count of cell (b, k, j, i) as a value to maximise: b, k, j, i
// encoded so that only the last cell of the range gives the largest.
struct CellCode {
  KOKKOS_INLINE_FUNCTION double operator()(const int b, const int k, const int j, const int i) const {
    return ((b * 100.0 + k) * 100.0 + j) * 100.0 + i;
  }
};

}  // namespace

TEST(VectorisedKernels, LaunchersVisitEveryCellOfTheRangeOnce) {
  const gs::BlockGrid g = small_grid(3);
  const gs::CellRange r = gs::interior_face_range(g, 1);  // rows of 11, 7 j-rows: a partial last task
  gs::FieldView per_cell = field("per_cell", g, 2), per_component = field("per_component", g, 2);
  gs::parallel_for_vectorised("count cells", r, CountVisits{per_cell});
  gs::parallel_for_components("count components", r, 2, CountVisits{per_component});
  auto hc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), per_cell);
  auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), per_component);
  for (size_t b = 0; b < hc.extent(0); ++b)
    for (int c = 0; c < 2; ++c)
      for (size_t k = 0; k < hc.extent(2); ++k)
        for (size_t j = 0; j < hc.extent(3); ++j)
          for (size_t i = 0; i < hc.extent(4); ++i) {
            const bool inside = int(k) >= r.lo[1] && int(k) < r.hi[1] && int(j) >= r.lo[2] && int(j) < r.hi[2] &&
                                int(i) >= r.lo[3] && int(i) < r.hi[3];
            ASSERT_EQ(hc(b, c, k, j, i), inside ? 1.0 : 0.0) << b << " " << c << " " << k << " " << j << " " << i;
            ASSERT_EQ(hp(b, c, k, j, i), inside ? 1.0 : 0.0) << b << " " << c << " " << k << " " << j << " " << i;
          }
  const double most = gs::parallel_max_vectorised("max code", r, CellCode{});
  EXPECT_EQ(most, CellCode{}(r.hi[0] - 1, r.hi[1] - 1, r.hi[2] - 1, r.hi[3] - 1));
}

namespace {

gs::BoundarySet periodic() {
  gs::BoundarySet bc;
  for (auto& d : bc.kind) d[0] = d[1] = gs::BoundaryKind::Periodic;
  return bc;
}

template <int DIM>
void compare_signal_rates(bool poison) {
  gs::BlockGrid g = small_grid(DIM);
  gs::Mesh mesh(g, periodic(), gs::Mesh::root_tree(g, periodic(), 1));
  g = mesh.grid();
  gs::VariableLayout vars;
  vars.dim = DIM;
  gs::FieldView W = field("W", g, DIM + 2), C;
  fill_random_primitives(W, DIM, 99 + DIM);
  if (poison) {  // one interior cell with a NaN velocity: non-physical
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), W);
    h(g.num_blocks() - 1, 1, g.ghosts(2), g.ghosts(1), g.ghosts(0) + 3) = NAN;
    Kokkos::deep_copy(W, h);
  }
  gs::gas::IdealGas eos;
  const gs::CellRange interior = gs::interior_range(g);
  const double fast = gs::parallel_max_vectorised("fast", interior, gs::OneGasSignalRate<DIM>{W, mesh.geometry(), eos});
  double reference = 0;
  Kokkos::parallel_reduce("reference", gs::cell_policy(interior),
                          gs::MaxSignalRate{W, C, vars, mesh.geometry(), eos, gs::granular::DensePacking{}},
                          Kokkos::Max<double>(reference));
  if (poison) {
    EXPECT_EQ(fast, gs::kNonPhysicalRate) << DIM << "D";
    EXPECT_EQ(reference, gs::kNonPhysicalRate) << DIM << "D";
  } else {
    EXPECT_GT(fast, 0.0);
    EXPECT_NEAR(fast, reference, 1e-14 * reference) << DIM << "D";
  }
}

}  // namespace

TEST(VectorisedKernels, OneGasSignalRateEqualsTheGeneralRateAndFlagsANonPhysicalCell) {
  for (bool poison : {false, true}) {
    compare_signal_rates<1>(poison);
    compare_signal_rates<2>(poison);
    compare_signal_rates<3>(poison);
  }
}
