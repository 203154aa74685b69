// The bin face fluxes compiled for a fixed bin count (BinFaceFlux<..., NB>,
// what bin_face_fluxes launches for 1..8 bins) against the run-time count
// (NB = 0): random polydisperse states from absent bins to near packing,
// with jumps large enough that reconstructions go negative (the
// first-order fallback) and bin edges in the stencils, in every dimension,
// direction, reconstruction and limiter. They differ only where the
// compiler contracts a*b+c differently: within 1e-12 of each quantity's
// largest value, except the upwinded face values on the few faces where
// rounding picks the side (see compare_bin_count). (Without the kernel reading rounding-sized face values of
// alpha, Theta, p_s, p_fric and c_mix as zero, faces next to empty cells
// took the first-order fallback in one build and not in the other, and
// differed by up to 1e3 of their values here.) Also: the branch-free AUSM+-up flux gives exact zeros for
// a bin absent on both sides (the early-return form it replaced).
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/physics/coupling/bin_face_flux.hpp"
#include "tests/support/kernel_comparison.hpp"

namespace gs = grainshock;

namespace {

using gs::testing::field;
using gs::testing::small_grid;

gs::GranularModel model_of(int n) {
  gs::GranularModel model;
  model.bins.n = n;
  const double diameters[8] = {5e-6, 40e-6, 120e-6, 400e-6, 80e-6, 10e-6, 250e-6, 60e-6};
  for (int l = 0; l < n; ++l) model.bins.mat[l] = {diameters[l], 1500.0 + 400.0 * l, 0.9 - 0.05 * l, 800.0 + 50 * l};
  model.friction.Fr = 0.1;
  model.friction.alpha_c = 0.5;
  model.free_surface_alpha = 1e-4;  // large enough that random states reach it
  return model;
}

// Bin primitives and closures: one bin in five absent, one cell in five a
// jump of its volume fractions by up to 1e3 (edges, negative MUSCL values),
// totals up to near packing; closures as the cells' kernel would leave them
// in kind (zero compaction speed and friction in some cells).
void fill_random_bins(const gs::FieldView& W, const gs::FieldView& C, const gs::VariableLayout& vars, unsigned seed) {
  auto w = Kokkos::create_mirror_view(W);
  auto c = Kokkos::create_mirror_view(C);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  gs::testing::for_each_stored_cell(w, [&](size_t b, size_t k, size_t j, size_t i) {
    const double total = 0.64 * unit(rng);
    const double jump = unit(rng) < 0.2 ? 1e-3 + unit(rng) : 1.0;
    for (int l = 0; l < vars.nbins; ++l) {
      const bool absent = unit(rng) < 0.2;
      w(b, vars.prim_alpha(l), k, j, i) = absent ? 0.0 : jump * total / vars.nbins * (0.5 + unit(rng));
      for (int d = 0; d < vars.dim; ++d)
        w(b, vars.prim_bin_velocity(l, d), k, j, i) = absent ? 0.0 : 100.0 * (unit(rng) - 0.5);
      w(b, vars.prim_theta(l), k, j, i) = absent || unit(rng) < 0.1 ? 0.0 : 50.0 * unit(rng) * jump;
      w(b, vars.prim_temperature(l), k, j, i) = 300.0 + 300.0 * unit(rng) * jump;
      c(b, vars.closure_solids_pressure(l), k, j, i) = absent ? 0.0 : 1e5 * unit(rng) * jump;
      c(b, vars.closure_friction_pressure(l), k, j, i) = total > 0.5 ? 1e4 * unit(rng) : 0.0;
    }
    c(b, vars.closure_compaction_speed(), k, j, i) = unit(rng) < 0.1 ? 0.0 : 300.0 * unit(rng);
    c(b, vars.closure_alpha_max(), k, j, i) = 0.6 + 0.06 * unit(rng);
  });
  Kokkos::deep_copy(W, w);
  Kokkos::deep_copy(C, c);
}

// Per component c of `cs`: the largest |a - b| over the faces of r relative
// to the component's largest |b|, and the share of faces where that
// exceeds 1e-12. Returns the worst of either over the components.
struct Difference {
  double worst = 0, share_of_faces = 0;
  std::string where;
};

Difference compare_components(const gs::FieldView& a, const gs::FieldView& b, const std::vector<int>& cs,
                              const gs::CellRange& r) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  Difference most;
  for (int c : cs) {
    double scale = 1e-300;
    for (int blk = r.lo[0]; blk < r.hi[0]; ++blk)
      for (int k = r.lo[1]; k < r.hi[1]; ++k)
        for (int j = r.lo[2]; j < r.hi[2]; ++j)
          for (int i = r.lo[3]; i < r.hi[3]; ++i) scale = std::fmax(scale, std::fabs(hb(blk, c, k, j, i)));
    double worst = 0;
    long faces = 0, differing = 0;
    for (int blk = r.lo[0]; blk < r.hi[0]; ++blk)
      for (int k = r.lo[1]; k < r.hi[1]; ++k)
        for (int j = r.lo[2]; j < r.hi[2]; ++j)
          for (int i = r.lo[3]; i < r.hi[3]; ++i) {
            const double x = ha(blk, c, k, j, i), y = hb(blk, c, k, j, i);
            const double d = std::isfinite(x) && std::isfinite(y) ? std::fabs(x - y) / scale : INFINITY;
            worst = std::fmax(worst, d);
            ++faces;
            differing += d > 1e-12;
          }
    if (worst > most.worst) {
      most.worst = worst;
      most.where = "component " + std::to_string(c);
    }
    most.share_of_faces = std::fmax(most.share_of_faces, static_cast<double>(differing) / faces);
  }
  return most;
}

std::vector<int> component_range(int c0, int c1) {
  std::vector<int> cs;
  for (int c = c0; c < c1; ++c) cs.push_back(c);
  return cs;
}

template <int DIM, int DIR, gs::Reconstruction REC, gs::Limiter LIM, int NB>
void compare_bin_count(unsigned seed, bool force_budget) {
  const gs::BlockGrid g = small_grid(DIM);
  gs::VariableLayout vars;
  vars.dim = DIM;
  vars.nbins = NB;
  vars.force_budget = force_budget;
  const gs::GranularModel model = model_of(NB);
  const int nc = vars.num_conserved(), nf = vars.num_face();
  gs::FieldView W = field("W", g, vars.num_primitive()), C = field("C", g, vars.num_closures());
  gs::FieldView F_fixed = field("F_fixed", g, nc), F_run = field("F_run", g, nc);
  gs::FieldView A_fixed = field("A_fixed", g, nf), A_run = field("A_run", g, nf);
  fill_random_bins(W, C, vars, seed);
  gs::MusclScheme muscl;
  muscl.limiter = LIM;
  const gs::CellRange faces = gs::interior_face_range(g, DIR);
  gs::bin_face_fluxes("fixed", DIR, faces, W, C, F_fixed, A_fixed, vars, model, REC, muscl);
  gs::parallel_for_vectorised("run_time", faces,
                              gs::BinFaceFlux<DIM, DIR, REC, LIM, 0>{W, C, F_run, A_run, vars, model,
                                                                     muscl.with<LIM>()});
  const std::string what = "dim " + std::to_string(DIM) + " dir " + std::to_string(DIR) + " bins " +
                           std::to_string(NB) + " reconstruction " + std::to_string(static_cast<int>(REC)) +
                           " limiter " + std::to_string(static_cast<int>(LIM));
  // Every flux, and the face sums that are continuous in the states.
  const Difference fluxes = compare_components(F_fixed, F_run, component_range(vars.bin_density(0), nc), faces);
  EXPECT_LT(fluxes.worst, 1e-12) << what << " fluxes, " << fluxes.where;
  std::vector<int> sums = {vars.face_alpha_velocity(), vars.face_dense_volume_flux()};
  for (int l = 0; force_budget && l < NB; ++l) sums.push_back(vars.face_bin_pressure(l));
  const Difference continuous = compare_components(A_fixed, A_run, sums, faces);
  EXPECT_LT(continuous.worst, 1e-12) << what << " face sums, " << continuous.where;
  // The upwinded face fraction and velocity: where U12 is zero in exact
  // arithmetic (a diverging face, supersonic on both sides: U12 = (uL + uR
  // - |uL| - |uR|)/2) rounding picks the side, and a vectorised row rounds
  // otherwise than a scalar one. Those faces are few (up to 0.7 % here, one
  // face of the 24 in 1D); a wrong bin or component differs on most.
  std::vector<int> upwinded = {vars.face_alpha_solid()};
  for (int l = 0; l < NB; ++l) upwinded.push_back(vars.face_bin_velocity(l));
  const Difference picked = compare_components(A_fixed, A_run, upwinded, faces);
  EXPECT_LT(picked.share_of_faces, 0.1) << what << " upwinded face values, " << picked.where;
}

template <int DIM, int DIR, int NB>
void compare_all_schemes(unsigned seed) {
  compare_bin_count<DIM, DIR, gs::Reconstruction::Muscl, gs::Limiter::Minmod, NB>(seed, NB == 2);
  compare_bin_count<DIM, DIR, gs::Reconstruction::Muscl, gs::Limiter::VanAlbada, NB>(seed + 1, false);
  compare_bin_count<DIM, DIR, gs::Reconstruction::Muscl, gs::Limiter::None, NB>(seed + 2, false);
  compare_bin_count<DIM, DIR, gs::Reconstruction::FirstOrder, gs::Limiter::None, NB>(seed + 3, false);
}

template <int NB>
void compare_every_direction() {
  compare_all_schemes<1, 0, NB>(11 * NB);
  compare_all_schemes<2, 0, NB>(11 * NB + 4);
  compare_all_schemes<2, 1, NB>(11 * NB + 5);
  compare_all_schemes<3, 0, NB>(11 * NB + 6);
  compare_all_schemes<3, 1, NB>(11 * NB + 7);
  compare_all_schemes<3, 2, NB>(11 * NB + 8);
}

}  // namespace

TEST(BinFaceFlux, FixedBinCountsEqualTheRunTimeCountInEveryDimensionAndScheme) {
  compare_every_direction<1>();
  compare_every_direction<2>();
  compare_every_direction<3>();
  compare_every_direction<4>();
  compare_every_direction<5>();
  compare_every_direction<8>();
}

TEST(BinFaceFlux, BinAbsentOnBothSidesHasExactlyZeroFlux) {
  namespace gg = gs::granular;
  gg::AusmSide L, R;
  L.u[0] = R.u[0] = 30.0;  // left over in an absent bin's slot
  L.p_total = 1e5;
  R.p_total = 2e5;
  L.c_mix = 100.0;
  L.alpha_solid_total = R.alpha_solid_total = 0.55;
  gg::DensePacking dp;
  gg::AusmFaceFlux f;
  f.mass = f.p_face = 1.0;
  gg::ausm_up_flux(L, R, 0, dp, f);
  const double values[] = {f.mass,     f.momentum[0], f.momentum[1], f.momentum[2], f.pte,         f.internal,
                           f.alpha_face, f.u_face,    f.u_advect,    f.p_face,      f.dissipation};
  for (double v : values) {
    EXPECT_EQ(v, 0.0);
    EXPECT_FALSE(std::signbit(v));
  }
}

// At a bin's edge the face takes the cells' own compaction speed and
// pressures, as it takes their Theta and T. The row is the top of a layer
// (alpha 0.234 over a cell at 0.072 under an empty one, all at rest) in
// which the lower cells' compaction speed is six times the top cell's, so
// that minmod puts the reconstructed speed on the top cell's upper face at
// its TVD bound, zero, while its solids pressure (2.5 times the top cell's
// below it) stays positive there. With those face values AUSM+-up's
// pressure diffusion (p_R - p_L)/((ar_L + ar_R) c12) over c12 = eps gave the
// grains 1.3e8 m/s (the 0.32 mm layer's front end, docs/model.md "Leading
// edges"); with the cells' 0.49 m/s it is a fraction of a metre per second.
TEST(BinFaceFlux, EdgeFaceTakesTheCellsCompactionSpeed) {
  const gs::BlockGrid g = small_grid(1);
  gs::VariableLayout vars;
  vars.dim = 1;
  vars.nbins = 1;
  const gs::GranularModel model = model_of(1);
  gs::FieldView W = field("W", g, vars.num_primitive()), C = field("C", g, vars.num_closures());
  gs::FieldView F = field("F", g, vars.num_conserved()), A = field("A", g, vars.num_face());
  auto w = Kokkos::create_mirror_view(W);
  auto c = Kokkos::create_mirror_view(C);
  const int top = 6;  // the layer's top cell (stored index); the face above it is face `top + 1`
  gs::testing::for_each_stored_cell(w, [&](size_t b, size_t k, size_t j, size_t i) {
    const bool below = static_cast<int>(i) < top, at_top = static_cast<int>(i) == top;
    w(b, vars.prim_density(), k, j, i) = 1.2;
    w(b, vars.prim_pressure(), k, j, i) = 1e5;
    w(b, vars.prim_alpha(0), k, j, i) = below ? 0.234 : at_top ? 0.072 : 0.0;
    w(b, vars.prim_theta(0), k, j, i) = below || at_top ? 0.05 : 0.0;
    w(b, vars.prim_temperature(0), k, j, i) = 295.0;
    c(b, vars.closure_solids_pressure(0), k, j, i) = below ? 20.0 : at_top ? 8.0 : 0.0;
    c(b, vars.closure_compaction_speed(), k, j, i) = below ? 3.0 : at_top ? 0.49 : 0.0;
    c(b, vars.closure_alpha_max(), k, j, i) = 0.65;
  });
  Kokkos::deep_copy(W, w);
  Kokkos::deep_copy(C, c);
  // The premise: the speed's face value is at the bound, the pressure's not.
  gs::MusclScheme muscl;
  const auto lim = muscl.with<gs::Limiter::Minmod>();
  ASSERT_EQ(lim.upper_face(3.0, 0.49, 0.0), 0.0);
  ASSERT_GT(lim.upper_face(20.0, 8.0, 0.0), 1.0);
  gs::bin_face_fluxes("edge", 0, gs::interior_face_range(g, 0), W, C, F, A, vars, model, gs::Reconstruction::Muscl,
                      muscl);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), F);
  const double rho_s = model.bins.mat[0].density;
  for (int b = 0; b < g.num_blocks(); ++b) {
    const double mdot = f(b, vars.bin_density(0), 0, 0, top + 1);
    // Upward (p_L > p_R = 0), and the grains' speed through the face
    // mdot / (alpha rho) of the top cell: 0.26 m/s by hand.
    const double speed = mdot / (0.072 * rho_s);
    EXPECT_GT(speed, 0.0) << "block " << b;
    EXPECT_LT(speed, 1.0) << "block " << b;
  }
}
