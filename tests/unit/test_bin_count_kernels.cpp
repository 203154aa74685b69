// Kernels compiled for a fixed bin count (granular/bin_count.hpp) against
// the run-time count they specialise: with_bin_count hands each count its
// constant, and GranularClosures<NB> gives the closures of
// GranularClosures<0> on random polydisperse states (dilute to near
// packing, some bins absent, friction on) to rounding.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/numerics/cfl.hpp"
#include "grainshock/physics/coupling/lift_force.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/granular/bin_count.hpp"

namespace gs = grainshock;

TEST(BinCount, EachCommonCountGetsItsConstantAndOthersTheRunTimeKernel) {
  for (int n = 1; n <= 8; ++n) {
    int got = -1;
    gs::with_bin_count(n, [&](auto nb) { got = decltype(nb)::value; });
    EXPECT_EQ(got, n <= 4 ? n : 0) << n;
    gs::with_bin_count<8>(n, [&](auto nb) { got = decltype(nb)::value; });
    EXPECT_EQ(got, n) << n;
  }
  int got = -1;
  gs::with_bin_count<8>(9, [&](auto nb) { got = decltype(nb)::value; });
  EXPECT_EQ(got, 0);
}

namespace {

gs::VariableLayout layout_of(int dim, int nbins) {
  gs::VariableLayout vars;
  vars.dim = dim;
  vars.nbins = nbins;
  return vars;
}

template <int NB>
void compare_closures(int n, unsigned seed) {
  const gs::VariableLayout vars = layout_of(2, n);
  gs::GranularModel model;
  model.bins.n = n;
  const double diameters[8] = {5e-6, 40e-6, 120e-6, 400e-6, 10e-6, 80e-6, 15e-6, 200e-6};
  for (int l = 0; l < n; ++l) model.bins.mat[l] = {diameters[l], 1500.0 + 400.0 * l, 0.9 - 0.05 * l, 800.0};
  model.friction.Fr = 0.1;
  model.friction.alpha_c = 0.5;
  const int cells = 64;
  gs::FieldView W("W", 1, vars.num_primitive(), 1, 1, cells), C0("C0", 1, vars.num_closures(), 1, 1, cells),
      C1("C1", 1, vars.num_closures(), 1, 1, cells);
  auto h = Kokkos::create_mirror_view(W);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < cells; ++i) {
    const double total = 0.64 * unit(rng);  // up to near packing
    for (int l = 0; l < n; ++l) {
      const bool absent = unit(rng) < 0.2;
      h(0, vars.prim_alpha(l), 0, 0, i) = absent ? 0.0 : total / n * (0.5 + unit(rng));
      h(0, vars.prim_theta(l), 0, 0, i) = unit(rng) < 0.1 ? 0.0 : 50.0 * unit(rng);
      h(0, vars.prim_temperature(l), 0, 0, i) = 300.0;
    }
  }
  Kokkos::deep_copy(W, h);
  const gs::CellRange r{{0, 0, 0, 0}, {1, 1, 1, cells}};
  Kokkos::parallel_for("runtime count", gs::cell_policy(r), gs::GranularClosures<0>{W, C0, vars, model});
  Kokkos::parallel_for("fixed count", gs::cell_policy(r), gs::GranularClosures<NB>{W, C1, vars, model});
  // As the solver launches it, every cell on the vector lanes.
  gs::FieldView C2("C2", 1, vars.num_closures(), 1, 1, cells);
  gs::parallel_for_vectorised_whole_rows("fixed count, vectorised", r, gs::GranularClosures<NB>{W, C2, vars, model});
  auto h0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C0);
  auto h1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C1);
  auto h2 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C2);
  for (int c = 0; c < vars.num_closures(); ++c)
    for (int i = 0; i < cells; ++i) {
      const double a = h0(0, c, 0, 0, i), b = h1(0, c, 0, 0, i), v = h2(0, c, 0, 0, i);
      ASSERT_TRUE(std::isfinite(a)) << n << " bins, closure " << c << ", cell " << i;
      EXPECT_NEAR(b, a, 1e-13 * std::fabs(a) + 1e-300) << n << " bins, closure " << c << ", cell " << i;
      EXPECT_NEAR(v, a, 1e-12 * std::fabs(a) + 1e-300) << n << " bins, vectorised, closure " << c << ", cell " << i;
    }
}

}  // namespace

TEST(BinCount, FixedCountClosuresEqualTheRunTimeCountClosures) {
  compare_closures<1>(1, 3);
  compare_closures<2>(2, 5);
  compare_closures<3>(3, 7);
  compare_closures<4>(4, 11);
  compare_closures<6>(6, 13);
  compare_closures<8>(8, 17);
}

// The closures call cbrt, which on the vector lanes is libmvec's
// (core/vector_math.hpp) and rounds differently from libm's: a cell's
// closures must still not depend on where it sits in the row that is
// launched (in the vector body, the last partial chunk, or a row of a few
// cells), or they would change with the block and rank decomposition. Each
// row j holds one random state in every cell; the closures over the whole
// row and over shorter ranges of it must all be bit for bit those of its
// first cell.
namespace {

template <int NB>
void expect_closures_independent_of_row_position(unsigned seed) {
  const gs::VariableLayout vars = layout_of(2, NB);
  gs::GranularModel model;
  model.bins.n = NB;
  const double diameters[8] = {5e-6, 40e-6, 12e-6, 100e-6, 20e-6, 7e-6, 60e-6, 250e-6};
  for (int l = 0; l < NB; ++l) model.bins.mat[l] = {diameters[l], 1500.0 + 400.0 * l, 0.9 - 0.05 * l, 800.0};
  model.friction.Fr = 0.1;
  model.friction.alpha_c = 0.5;
  const int rows = 64, cells = 21;
  gs::FieldView W("W", 1, vars.num_primitive(), 1, rows, cells);
  auto h = Kokkos::create_mirror_view(W);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < rows; ++j) {
    const double total = 0.64 * unit(rng);
    double alpha[NB], theta[NB];
    for (int l = 0; l < NB; ++l) {
      alpha[l] = total / NB * (0.5 + unit(rng));
      theta[l] = 50.0 * unit(rng);
    }
    for (int i = 0; i < cells; ++i)
      for (int l = 0; l < NB; ++l) {
        h(0, vars.prim_alpha(l), 0, j, i) = alpha[l];
        h(0, vars.prim_theta(l), 0, j, i) = theta[l];
        h(0, vars.prim_temperature(l), 0, j, i) = 300.0;
      }
  }
  Kokkos::deep_copy(W, h);
  const auto closures_over = [&](int ilo, int ihi) {
    gs::FieldView C("C", 1, vars.num_closures(), 1, rows, cells);
    const gs::CellRange r{{0, 0, 0, ilo}, {1, 1, rows, ihi}};
    gs::parallel_for_vectorised_whole_rows("closures", r, gs::GranularClosures<NB>{W, C, vars, model});
    return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C);
  };
  const auto whole = closures_over(0, cells);
  // Row ranges [ilo, ihi): the whole row (two full chunks and a partial
  // one), an offset one, and rows shorter than a chunk.
  const int ranges[4][2] = {{0, cells}, {3, 16}, {5, 8}, {20, 21}};
  for (const auto& range : ranges) {
    const auto part = closures_over(range[0], range[1]);
    for (int c = 0; c < vars.num_closures(); ++c)
      for (int j = 0; j < rows; ++j)
        for (int i = range[0]; i < range[1]; ++i)
          ASSERT_EQ(part(0, c, 0, j, i), whole(0, c, 0, j, 0))
              << NB << " bins, closure " << c << ", row " << j << ", cell " << i << " of [" << range[0] << ", "
              << range[1] << ")";
  }
}

}  // namespace

TEST(BinCount, ClosuresOfACellDoNotDependOnWhereItSitsInItsRow) {
  expect_closures_independent_of_row_position<1>(13);
  expect_closures_independent_of_row_position<2>(17);
  expect_closures_independent_of_row_position<3>(19);
  expect_closures_independent_of_row_position<4>(23);
  expect_closures_independent_of_row_position<8>(29);
}

// The rows of OneGasMixtureToPrimitive and NonConservativeTerms with the
// dimension and bin count fixed run on the vector lanes; they must give the
// run-time kernels' values to rounding, ghosts and absent bins included.
namespace {

gs::BlockGrid test_grid(int dim, gs::GeometryKind kind) {
  gs::BlockGrid g;
  g.dim = dim;
  g.geometry = kind;
  for (int d = 0; d < dim; ++d) {
    g.cells[d] = d == 0 ? 37 : 11;  // odd lengths: the lanes' remainder loop runs too
    g.lower[d] = d == 0 ? 0.1 : 0.0;
    g.upper[d] = 0.1 + 0.2 * (d + 1);
    g.dx[d] = (g.upper[d] - g.lower[d]) / g.cells[d];
  }
  return g;
}

// Every entry of v (ghosts and unused components too) random in [lo, hi].
void fill_random(const gs::FieldView& v, std::mt19937& rng, double lo, double hi) {
  auto h = Kokkos::create_mirror_view(v);
  std::uniform_real_distribution<double> u(lo, hi);
  const std::size_t n = h.span();
  for (std::size_t s = 0; s < n; ++s) h.data()[s] = u(rng);
  Kokkos::deep_copy(v, h);
}

// a and b agree everywhere to rounding: within 1e-14 of the field's largest
// magnitude (the vector lanes may contract a*b+c to FMA where the scalar
// loop does not, or the other way round).
void expect_equal_to_rounding(const gs::FieldView& a, const gs::FieldView& b, const std::string& what) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  const std::size_t n = ha.span();
  double largest = 0;
  for (std::size_t s = 0; s < n; ++s) largest = std::max(largest, std::fabs(ha.data()[s]));
  int differ = 0;
  double worst = 0;
  for (std::size_t s = 0; s < n; ++s) {
    const double x = ha.data()[s], y = hb.data()[s];
    ASSERT_TRUE(std::isfinite(x)) << what << ", entry " << s;
    worst = std::max(worst, std::fabs(x - y));
    if (!(std::fabs(x - y) <= 1e-14 * largest)) ++differ;
  }
  EXPECT_EQ(differ, 0) << what << ": largest difference " << worst << " against largest value " << largest;
}

gs::BinSet test_bins(int n) {
  gs::BinSet bins;
  bins.n = n;
  for (int l = 0; l < n; ++l) bins.mat[l] = {5e-6 * (1 + 3 * l), 1300.0 + 700.0 * l, 0.9, 800.0 + 100.0 * l};
  return bins;
}

void compare_primitives(int dim, int n, unsigned seed) {
  const gs::BlockGrid g = test_grid(dim, gs::GeometryKind::Cartesian);
  const gs::VariableLayout vars = layout_of(dim, n);
  const gs::BinSet bins = test_bins(n);
  const gs::gas::IdealGas eos{};
  std::mt19937 rng(seed);
  gs::FieldView U = gs::make_field("U", g, vars.num_conserved());
  fill_random(U, rng, -1.0, 1.0);  // momenta of both signs, some negative PTE
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), U);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const gs::CellRange all = gs::all_cell_range(g);
  for (int j = all.lo[2]; j < all.hi[2]; ++j)
    for (int i = all.lo[3]; i < all.hi[3]; ++i) {
      h(0, vars.gas_density(), 0, j, i) = 0.5 + unit(rng);
      h(0, vars.gas_energy(), 0, j, i) = 2e5 + 1e5 * unit(rng);
      for (int l = 0; l < n; ++l) {
        const double r = unit(rng);  // absent, at the presence edge, or present
        h(0, vars.bin_density(l), 0, j, i) =
            r < 0.2 ? 0.0 : r < 0.3 ? 1e-13 * bins.mat[l].density : 0.1 * r * bins.mat[l].density / n;
        h(0, vars.bin_internal(l), 0, j, i) = 3e5 * unit(rng);
      }
    }
  Kokkos::deep_copy(U, h);
  gs::FieldView W0 = gs::make_field("W0", g, vars.num_primitive()), W1 = gs::make_field("W1", g, vars.num_primitive());
  Kokkos::parallel_for("run-time counts", gs::cell_policy(all), gs::MixtureToPrimitive{U, W0, vars, eos, bins, {}});
  gs::mixture_to_primitive("fixed counts", all, U, W1, vars, eos, bins, {});
  expect_equal_to_rounding(W0, W1, std::to_string(dim) + "D, " + std::to_string(n) + " bins");
}

void compare_nonconservative_terms(int dim, int n, gs::GeometryKind kind, unsigned seed) {
  const gs::BlockGrid g = test_grid(dim, kind);
  const gs::BlockGeometry geom = gs::make_block_geometry(g);
  const gs::VariableLayout vars = layout_of(dim, n);
  std::mt19937 rng(seed);
  gs::FieldView W = gs::make_field("W", g, vars.num_primitive()), C = gs::make_field("C", g, vars.num_closures());
  fill_random(W, rng, 0.0, 0.1);
  fill_random(C, rng, 0.0, 1e3);
  gs::FieldView A[3];
  for (int d = 0; d < 3; ++d) {
    A[d] = gs::make_field("A", g, vars.num_face());
    fill_random(A[d], rng, -1e2, 1e2);
  }
  gs::FieldView dU0 = gs::make_field("dU0", g, vars.num_conserved()), dU1 = gs::make_field("dU1", g, vars.num_conserved());
  fill_random(dU0, rng, -1.0, 1.0);
  Kokkos::deep_copy(dU1, dU0);
  const gs::CellRange interior = gs::interior_range(g);
  const bool curved = gs::is_curvilinear(kind);
  if (curved)
    Kokkos::parallel_for("run-time counts", gs::cell_policy(interior),
                         gs::NonConservativeTerms<true>{W, C, A[0], A[1], A[2], dU0, vars, geom});
  else
    Kokkos::parallel_for("run-time counts", gs::cell_policy(interior),
                         gs::NonConservativeTerms<false>{W, C, A[0], A[1], A[2], dU0, vars, geom});
  gs::nonconservative_terms("fixed counts", interior, curved, W, C, A[0], A[1], A[2], dU1, vars, geom);
  expect_equal_to_rounding(dU0, dU1, std::to_string(dim) + "D, " + std::to_string(n) + " bins" + (curved ? ", curvilinear" : ""));
}

void compare_lift(int dim, int n, unsigned seed) {
  const gs::BlockGrid g = test_grid(dim, gs::GeometryKind::Cartesian);
  const gs::BlockGeometry geom = gs::make_block_geometry(g);
  const gs::VariableLayout vars = layout_of(dim, n);
  std::mt19937 rng(seed);
  gs::FieldView W = gs::make_field("W", g, vars.num_primitive());
  fill_random(W, rng, -50.0, 50.0);  // velocities of both signs and a real curl
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), W);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const gs::CellRange all = gs::all_cell_range(g);
  for (int k = all.lo[1]; k < all.hi[1]; ++k)
    for (int j = all.lo[2]; j < all.hi[2]; ++j)
      for (int i = all.lo[3]; i < all.hi[3]; ++i) {
        h(0, vars.prim_density(), k, j, i) = 0.5 + unit(rng);
        for (int l = 0; l < n; ++l) {
          const double r = unit(rng);  // absent, at the presence edge, or present
          h(0, vars.prim_alpha(l), k, j, i) = r < 0.2 ? 0.0 : r < 0.3 ? 1e-12 : 0.1 * r;
        }
      }
  Kokkos::deep_copy(W, h);
  gs::FieldView dU0 = gs::make_field("dU0", g, vars.num_conserved()), dU1 = gs::make_field("dU1", g, vars.num_conserved());
  fill_random(dU0, rng, -1.0, 1.0);
  Kokkos::deep_copy(dU1, dU0);
  const gs::CellRange interior = gs::interior_range(g);
  Kokkos::parallel_for("run-time counts", gs::cell_policy(interior), gs::LiftForce<>{W, dU0, vars, geom, 0.5});
  gs::lift_force("fixed counts", interior, W, dU1, vars, geom, 0.5);
  expect_equal_to_rounding(dU0, dU1, std::to_string(dim) + "D, " + std::to_string(n) + " bins");
}

// The time step's rate over a block of random admissible cells (absent
// bins, packed and dilute cells), then with one defect at a time: a defect
// of a present bin makes both kernels report the non-physical rate, the same
// defect in an absent bin (which has no velocity or Theta of its own) does not.
void compare_signal_rate(int dim, int n, unsigned seed) {
  const gs::BlockGrid g = test_grid(dim, gs::GeometryKind::Cartesian);
  const gs::BlockGeometry geom = gs::make_block_geometry(g);
  const gs::VariableLayout vars = layout_of(dim, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  gs::FieldView W = gs::make_field("W", g, vars.num_primitive()), C = gs::make_field("C", g, vars.num_closures());
  fill_random(W, rng, 0.1, 400.0);  // rho, p, |u|, Theta and T all positive
  fill_random(C, rng, 0.0, 2e3);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), W);
  auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C);
  const gs::CellRange interior = gs::interior_range(g);
  int first_absent_l = -1, first_absent_j = 0, first_absent_i = 0;
  for (int k = interior.lo[1]; k < interior.hi[1]; ++k)
    for (int j = interior.lo[2]; j < interior.hi[2]; ++j)
      for (int i = interior.lo[3]; i < interior.hi[3]; ++i) {
        const double total = 0.64 * unit(rng);
        w(0, vars.prim_velocity(0), k, j, i) -= 200.0;  // both signs
        for (int l = 0; l < n; ++l) {
          const bool absent = unit(rng) < 0.2;
          w(0, vars.prim_alpha(l), k, j, i) = absent ? 0.0 : total / n;
          if (absent && first_absent_l < 0 && k == interior.lo[1]) {
            first_absent_l = l;
            first_absent_j = j;
            first_absent_i = i;
          }
        }
        c(0, vars.closure_alpha_max(), k, j, i) = 0.64 + 0.02 * unit(rng);
      }
  Kokkos::deep_copy(C, c);
  const gs::gas::IdealGas eos{};
  const gs::granular::DensePacking dense{};
  const auto rates = [&](double& run_time, double& fixed) {
    Kokkos::deep_copy(W, w);
    run_time = 0;
    Kokkos::parallel_reduce("run-time counts", gs::cell_policy(interior), gs::MaxSignalRate{W, C, vars, geom, eos, dense},
                            Kokkos::Max<double>(run_time));
    fixed = gs::granular_signal_rate("fixed counts", interior, W, C, vars, geom, eos, dense);
  };
  const std::string what = std::to_string(dim) + "D, " + std::to_string(n) + " bins";
  double a, b;
  rates(a, b);
  EXPECT_LT(a, gs::kNonPhysicalRate) << what;
  EXPECT_NEAR(b, a, 1e-14 * a) << what;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ASSERT_GE(first_absent_l, 0) << what;
  const int k0 = interior.lo[1];
  double& absent_theta = w(0, vars.prim_theta(first_absent_l), k0, first_absent_j, first_absent_i);
  const double kept_theta = absent_theta;
  absent_theta = nan;
  rates(a, b);
  EXPECT_LT(a, gs::kNonPhysicalRate) << what << ", an absent bin's Theta";
  EXPECT_NEAR(b, a, 1e-14 * a) << what << ", an absent bin's Theta";
  absent_theta = kept_theta;
  const int j0 = interior.lo[2] + (dim > 1 ? 1 : 0), i0 = interior.lo[3] + 3;
  w(0, vars.prim_alpha(0), k0, j0, i0) = 0.1;  // present
  const int defects[] = {vars.prim_bin_velocity(0, dim - 1), vars.prim_theta(0), vars.prim_temperature(0)};
  for (const int q : defects) {
    const double keep = w(0, q, k0, j0, i0);
    w(0, q, k0, j0, i0) = q == vars.prim_bin_velocity(0, dim - 1) ? nan : -1.0;
    rates(a, b);
    EXPECT_EQ(a, gs::kNonPhysicalRate) << what << ", defect in component " << q;
    EXPECT_EQ(b, gs::kNonPhysicalRate) << what << ", defect in component " << q;
    w(0, q, k0, j0, i0) = keep;
  }
}

}  // namespace

TEST(BinCount, VectorisedSignalRateGivesTheRunTimeRate) {
  for (int dim = 1; dim <= 3; ++dim)
    for (int n : {1, 2, 5, 8}) compare_signal_rate(dim, n, 23 * dim + n);
}

TEST(BinCount, VectorisedLiftGivesTheRunTimeValues) {
  for (int dim = 2; dim <= 3; ++dim)
    for (int n : {1, 2, 5, 8}) compare_lift(dim, n, 19 * dim + n);
}

TEST(BinCount, VectorisedPrimitiveRecoveryGivesTheRunTimeValues) {
  for (int dim = 1; dim <= 3; ++dim)
    for (int n : {1, 2, 3, 8}) compare_primitives(dim, n, 13 * dim + n);
}

TEST(BinCount, VectorisedNonConservativeTermsGiveTheRunTimeValues) {
  for (int dim = 1; dim <= 3; ++dim)
    for (int n : {1, 2, 5, 8}) compare_nonconservative_terms(dim, n, gs::GeometryKind::Cartesian, 17 * dim + n);
  compare_nonconservative_terms(1, 2, gs::GeometryKind::Spherical, 3);
  compare_nonconservative_terms(2, 3, gs::GeometryKind::Axisymmetric, 5);
}
