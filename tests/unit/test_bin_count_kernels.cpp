// Kernels compiled for a fixed bin count (granular/bin_count.hpp) against
// the run-time count they specialise: with_bin_count hands each count its
// constant, and GranularClosures<NB> gives the closures of
// GranularClosures<0> on random polydisperse states (dilute to near
// packing, some bins absent, friction on) to rounding.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <random>
#include <string>

#include "grainshock/mesh/cell_policy.hpp"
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

template <int NB>
void compare_closures(int n, unsigned seed) {
  gs::VariableLayout vars;
  vars.dim = 2;
  vars.nbins = n;
  gs::GranularModel model;
  model.bins.n = n;
  const double diameters[4] = {5e-6, 40e-6, 120e-6, 400e-6};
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
  auto h0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C0);
  auto h1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), C1);
  for (int c = 0; c < vars.num_closures(); ++c)
    for (int i = 0; i < cells; ++i) {
      const double a = h0(0, c, 0, 0, i), b = h1(0, c, 0, 0, i);
      ASSERT_TRUE(std::isfinite(a)) << n << " bins, closure " << c << ", cell " << i;
      EXPECT_NEAR(b, a, 1e-13 * std::fabs(a) + 1e-300) << n << " bins, closure " << c << ", cell " << i;
    }
}

}  // namespace

TEST(BinCount, FixedCountClosuresEqualTheRunTimeCountClosures) {
  compare_closures<1>(1, 3);
  compare_closures<2>(2, 5);
  compare_closures<3>(3, 7);
  compare_closures<4>(4, 11);
}
