// Block AMR runs end to end (deck mesh.max_level, mesh.refine): totals to
// round-off on periodic multilevel meshes, gas and bins; Sod against the
// exact solution with a refined zone; pressure-velocity equilibrium across
// alpha jumps that straddle level changes; a charge deposits exactly its
// energy on a refined mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/support/equilibrium_decks.hpp"
#include "tests/support/exact_riemann.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;
using gs::testing::PrimState;

namespace {

double relative_drift(double before, double after, double scale) { return std::fabs(after - before) / scale; }

// The shear layer of the conservation test on a periodic box, with a level-1
// band and a level-2 disc that the flow crosses.
std::string periodic_amr_deck(const std::string& bins) {
  return "problem: {t_end: 0.05}\n"
         "mesh:\n"
         "  dim: 2\n  cells: [32, 32]\n  block_cells: [8, 8]\n  lower: [0, 0]\n  upper: [1, 1]\n  max_level: 2\n"
         "  refine:\n"
         "    - {shape: box, lower: [0.0, 0.3], upper: [1.0, 0.5], level: 1}\n"
         "    - {shape: sphere, center: [0.3, 0.4], radius: 0.08, level: 2}\n"
         "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n" +
         bins + gs::testing::kShearLayerInitial;
}

}  // namespace

TEST(AmrConservation, PeriodicGasRunOnThreeLevelsConservesToRoundOff) {
  auto sim = gs::testing::make_simulation(periodic_amr_deck(""));
  ASSERT_EQ(sim.mesh().tree().finest_level(), 2);
  const auto before = sim.totals();
  int steps = 0;
  gs::testing::run_to(sim, 0.05, [&](gs::Simulation&) { ++steps; });
  const auto after = sim.totals();
  ASSERT_GT(steps, 20);
  const double m = std::fabs(before[0]), e = std::fabs(before[3]);
  std::printf("3 levels, %d blocks, %d steps: drift mass %.2e mom_x %.2e mom_y %.2e energy %.2e\n",
              sim.grid().num_blocks(), steps, relative_drift(before[0], after[0], m),
              relative_drift(before[1], after[1], m), relative_drift(before[2], after[2], m),
              relative_drift(before[3], after[3], e));
  EXPECT_LT(relative_drift(before[0], after[0], m), 1e-13);
  EXPECT_LT(relative_drift(before[1], after[1], m), 1e-13);
  EXPECT_LT(relative_drift(before[2], after[2], m), 1e-13);
  EXPECT_LT(relative_drift(before[3], after[3], e), 1e-13);
}

// Two bins in the same periodic multilevel box: every bin's mass and the
// mixture momentum are conserved to round-off (mixture energy is not a
// conserved total of the model, see MultiphaseConservation).
TEST(AmrConservation, PeriodicGranularRunOnThreeLevelsConservesMassAndMomentum) {
  const std::string bins =
      "granular:\n"
      "  bins:\n"
      "    - {diameter: 50.0e-6, density: 2500.0, cv: 800.0}\n"
      "    - {diameter: 200.0e-6, density: 1000.0, cv: 1500.0}\n";
  std::string deck = periodic_amr_deck(bins);
  // Bins inside the moving layer and the disc.
  const std::string layer = "state: {rho: 2.0, p: 2.5, u: 0.5, v: 0.05}";
  deck.replace(deck.find(layer), layer.size(),
               "state: {rho: 2.0, p: 2.5, u: 0.5, v: 0.05, bins: [{alpha: 0.05, u: 0.5, v: 0.05}, {alpha: 0.02}]}");
  auto sim = gs::testing::make_simulation(deck, {"problem.t_end=0.02"});
  const auto& v = sim.layout();
  const auto before = sim.totals();
  gs::testing::run_to(sim, 0.02);
  const auto after = sim.totals();
  double mom_scale = 0;
  for (int l = 0; l < v.nbins; ++l) mom_scale += before[v.bin_density(l)];
  mom_scale += before[v.gas_density()];
  for (int l = 0; l < v.nbins; ++l) {
    const double drift = relative_drift(before[v.bin_density(l)], after[v.bin_density(l)], before[v.bin_density(l)]);
    std::printf("bin %d mass drift %.2e\n", l + 1, drift);
    EXPECT_LT(drift, 1e-13);
  }
  EXPECT_LT(relative_drift(before[v.gas_density()], after[v.gas_density()], before[v.gas_density()]), 1e-13);
  for (int d = 0; d < 2; ++d) {
    double m0 = before[v.gas_momentum(d)], m1 = after[v.gas_momentum(d)];
    for (int l = 0; l < v.nbins; ++l) m0 += before[v.bin_momentum(l, d)], m1 += after[v.bin_momentum(l, d)];
    std::printf("mixture momentum %d drift %.2e\n", d, relative_drift(m0, m1, mom_scale));
    EXPECT_LT(relative_drift(m0, m1, mom_scale), 1e-13);
  }
}

namespace {

std::string sod_deck(int cells, int block, const std::string& refine) {
  return "problem: {t_end: 0.2}\n"
         "mesh: {dim: 1, cells: [" + std::to_string(cells) + "], block_cells: [" + std::to_string(block) +
         "], lower: [0.0], upper: [1.0]" + refine + "}\n"
         "gas: {gamma: 1.4}\n"
         "initial:\n"
         "  state: {rho: 0.125, p: 0.1}\n"
         "  regions: [{shape: halfspace, axis: x, side: below, position: 0.5, state: {rho: 1.0, p: 1.0}}]\n";
}

double sod_density_error(const std::string& deck) {
  auto sim = gs::testing::make_simulation(deck);
  gs::testing::run_to(sim, 0.2);
  const PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  const auto snap = gs::take_snapshot(sim);
  return gs::testing::l1_error(snap, "gas.rho", [&](double x, double, double) {
    return gs::testing::exact_riemann_sample(L, R, 1.4, (x - 0.5) / 0.2).rho;
  });
}

}  // namespace

// Sod against the exact solution, 100 root cells with level 1 over the
// region every wave crosses by t = 0.2 (x > 0.25): the coarse-fine face sits
// in the undisturbed left state, so the refined run must be as accurate as a
// uniform 200-cell run (measured: equal to 5 digits, 2.5455e-3; asserted
// within 5 %) and clearly better than 100 cells.
TEST(AmrAccuracy, SodWithARefinedZoneMatchesTheFineUniformRun) {
  const double coarse = sod_density_error(sod_deck(100, 10, ""));
  const double fine = sod_density_error(sod_deck(200, 10, ""));
  const double amr = sod_density_error(
      sod_deck(100, 10, ", max_level: 1, refine: [{shape: box, lower: [0.25], upper: [1.0], level: 1}]"));
  std::printf("Sod L1(rho): uniform 100 %.4e, uniform 200 %.4e, 100 + level 1 on x > 0.25 %.4e\n", coarse, fine, amr);
  EXPECT_LT(amr, 1.05 * fine);
  EXPECT_LT(amr, 0.7 * coarse);
}

namespace {

struct Deviation {
  double p = 0, u = 0;
};

// Largest relative deviation of the gas pressure and velocity from (p0, u0)
// over `steps` steps, sampled every 10.
Deviation run_equilibrium(const std::string& deck, const std::vector<std::string>& overrides, int steps, double p0,
                          double u0) {
  auto sim = gs::testing::make_simulation(deck, overrides);
  EXPECT_TRUE(sim.mesh().multilevel());
  Deviation worst;
  for (int n = 0; n < steps; ++n) {
    sim.advance_with_retry(sim.stable_dt());
    if (n % 10 != 9) continue;
    const auto snap = gs::take_snapshot(sim);
    const auto& p = gs::testing::field_values(snap, "gas.p");
    const auto& u = gs::testing::field_values(snap, "gas.u");
    for (size_t o = 0; o < p.size(); ++o) {
      worst.p = std::max(worst.p, std::fabs(p[o] - p0) / p0);
      worst.u = std::max(worst.u, std::fabs(u[o] - u0) / std::fabs(u0));
    }
  }
  return worst;
}


const std::vector<std::string> kSourcesOff = {"granular.terms.drag=false", "granular.terms.bin_drag=false",
                                              "granular.terms.heat_transfer=false", "granular.terms.pte=false"};

}  // namespace

// Uniform p and u with every bin at the gas velocity is an exact translating
// state (MultiphasePressureEquilibrium); the alpha jumps here cross level
// changes: the face values the non-conservative terms read on the coarse side
// are the fine ones (mesh/flux_correction.hpp), and the ghosts are linear
// transfers of conserved variables, which keep a uniform p, u uniform. Bounds
// as in the one-level test: 1e-12 with the sources off, 1e-11 (p) and 1e-10
// (u) with the defaults (the PTE round-off amplifier described there).
TEST(AmrEquilibrium, AlphaJumpsAcrossLevelChangesKeepPressureAndVelocityUniform) {
  const std::string deck1d = gs::testing::translating_jumps_1d_deck(
      "mesh: {dim: 1, cells: [100], block_cells: [10], lower: [0.0], upper: [1.0],"
      " max_level: 2, refine: [{shape: box, lower: [0.35], upper: [0.55], level: 2}]}\n"
      "boundary: {x_lower: periodic, x_upper: periodic}\n");
  const std::string deck2d = gs::testing::translating_discs_2d_deck(
      "mesh: {dim: 2, cells: [32, 32], block_cells: [8, 8], lower: [0.0, 0.0], upper: [1.0, 1.0], max_level: 1,"
      " refine: [{shape: box, lower: [0.3, 0.3], upper: [0.55, 0.7], level: 1}]}\n"
      "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n");
  struct Case {
    const char* label;
    const std::string* deck;
    std::vector<std::string> overrides;
    int steps;
    double tol_p, tol_u;
  } cases[] = {{"1D sources off", &deck1d, kSourcesOff, 300, 1e-12, 1e-12},
               {"1D defaults", &deck1d, {}, 300, 1e-11, 1e-10},
               {"2D sources off", &deck2d, kSourcesOff, 120, 1e-12, 1e-12}};
  for (const auto& c : cases) {
    const Deviation w = run_equilibrium(*c.deck, c.overrides, c.steps, 1e5, 10.0);
    std::printf("AMR equilibrium %s, %d steps: max rel dev p %.2e u %.2e\n", c.label, c.steps, w.p, w.u);
    EXPECT_LT(w.p, c.tol_p) << c.label;
    EXPECT_LT(w.u, c.tol_u) << c.label;
  }
}

// A charge inside a refined zone of a 1D spherical mesh: its energy is
// spread over the cells it paints on their own levels, so the total energy
// is the background's plus the charge's, to round-off.
TEST(AmrCharges, ChargeOnARefinedMeshDepositsItsEnergy) {
  const double E = 2.5e3, p0 = 1e3, gamma = 1.4, R = 1.0;
  const std::string deck =
      "problem: {t_end: 1.0}\n"
      "mesh: {dim: 1, geometry: spherical, cells: [64], block_cells: [16], lower: [0.0], upper: [1.0],"
      " max_level: 2, refine: [{shape: sphere, center: [0.0], radius: 0.1, level: 2}]}\n"
      "boundary: {x_lower: axis, x_upper: reflecting}\n"
      "gas: {gamma: 1.4}\n"
      "initial:\n"
      "  state: {rho: 1.0, p: 1000.0}\n"
      "  regions: [{shape: sphere, center: [0.0], radius: 0.01, energy: 2500.0}]\n";
  auto sim = gs::testing::make_simulation(deck);
  ASSERT_EQ(sim.mesh().tree().finest_level(), 2);
  const double background = p0 / (gamma - 1) * 4.0 / 3.0 * 3.14159265358979323846 * R * R * R;
  const double deposited = sim.totals()[sim.layout().gas_energy()] - background;
  std::printf("charge on 3 levels: deposited %.15g J of %.15g\n", deposited, E);
  EXPECT_NEAR(deposited, E, 1e-11 * background);
}

// A pocket of gas smaller than a root cell but resolved by a refined zone is
// painted on the zone's cells (it was refused against the root cells); the
// same pocket where no zone refines is refused once the mesh is built.
TEST(AmrCharges, PocketResolvedOnlyByARefinedZoneIsPainted) {
  const std::string base =
      "problem: {t_end: 1.0}\n"
      "mesh: {dim: 1, geometry: spherical, cells: [16], block_cells: [8], lower: [0.0], upper: [1.0],"
      " max_level: 2, refine: [{shape: sphere, center: [0.0], radius: 0.1, level: 2}]}\n"
      "boundary: {x_lower: axis, x_upper: reflecting}\n"
      "gas: {gamma: 1.4}\n"
      "initial:\n"
      "  state: {rho: 1.0, p: 1000.0}\n";
  // Root cells are 1/16 wide (first centre 1/32), the zone's 1/64 (centres
  // 1/128, 3/128, ...): a pocket of radius 0.03 holds two of the zone's.
  auto sim = gs::testing::make_simulation(
      base + "  regions: [{shape: sphere, center: [0.0], radius: 0.03, state: {rho: 1.0, p: 1.0e5}}]\n");
  const auto snap = gs::take_snapshot(sim);
  const auto& p = gs::testing::field_values(snap, "gas.p");
  int painted = 0;
  for (size_t c = 0; c < p.size(); ++c) {
    const double x = gs::testing::snapshot_center(snap, c, 0);
    if (x < 0.03) {
      EXPECT_DOUBLE_EQ(p[c], 1.0e5) << "x " << x;
      ++painted;
    } else {
      EXPECT_DOUBLE_EQ(p[c], 1000.0) << "x " << x;
    }
  }
  EXPECT_EQ(painted, 2);
  // The root block [0.5, 1] stays on level 0 (centres 0.71875, 0.78125).
  const std::string away =
      base + "  regions: [{shape: sphere, center: [0.75], radius: 0.02, state: {rho: 1.0, p: 1.0e5}}]\n";
  try {
    auto unresolved = gs::testing::make_simulation(away);
    ADD_FAILURE() << "a pocket between root cell centres outside every zone was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("initial.regions[0]: the region covers no cell centre of the refined mesh"),
              std::string::npos)
        << e.what();
  }
}

namespace {

// Level of the block holding x (1D).
int level_at(const gs::Simulation& sim, double x) {
  for (const auto& box : sim.mesh().boxes())
    if (x >= box.lower[0] && x < box.upper(0, sim.grid().cells[0])) return box.level;
  return -1;
}

}  // namespace

// Sod on 100 root cells with two adaptive levels following the density's
// second difference (Loehner, refine 0.3, derefine 0.1) against the exact
// solution. Measured: L1(rho) 1.363e-3 against 1.356e-3 for a uniform run at
// the finest spacing (400 cells), for 0.45 of its cell updates. Asserted:
// within 10 % of the uniform error, under half its cell updates, the finest
// blocks on the shock and the contact at t = 0.2, the gas ahead of the
// rarefaction on the root level.
TEST(AmrAdaptive, SodFollowsTheWavesForFewerCellUpdates) {
  const std::string adapt =
      ", max_level: 2, adapt: {every: 2, buffer: 2, criteria: [{field: gas.rho, method: loehner, refine: 0.3, "
      "derefine: 0.1}]}";
  const PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  auto error_of = [&](gs::Simulation& sim) {
    const auto snap = gs::take_snapshot(sim);
    return gs::testing::l1_error(snap, "gas.rho", [&](double x, double, double) {
      return gs::testing::exact_riemann_sample(L, R, 1.4, (x - 0.5) / 0.2).rho;
    });
  };
  auto uniform = gs::testing::make_simulation(sod_deck(400, 10, ""));
  const double uniform_updates = gs::testing::run_to(uniform, 0.2);
  auto amr = gs::testing::make_simulation(sod_deck(100, 10, adapt));
  const double amr_updates = gs::testing::run_to(amr, 0.2);
  const double e_uniform = error_of(uniform), e_amr = error_of(amr);
  std::printf("adaptive Sod: L1(rho) %.4e (uniform 400: %.4e), cell updates %.0f (uniform %.0f, ratio %.2f), "
              "%ld regrids, %d blocks at the end\n",
              e_amr, e_uniform, amr_updates, uniform_updates, amr_updates / uniform_updates, amr.regrids(),
              amr.grid().num_blocks());
  EXPECT_LT(e_amr, 1.1 * e_uniform);
  EXPECT_LT(amr_updates, 0.5 * uniform_updates);
  EXPECT_GT(amr.regrids(), 10);
  EXPECT_EQ(level_at(amr, 0.850), 2);  // the shock (x = 0.8504 at t = 0.2)
  EXPECT_EQ(level_at(amr, 0.685), 2);  // the contact (x = 0.6855)
  EXPECT_EQ(level_at(amr, 0.05), 0);  // ahead of the rarefaction's head (x = 0.263)
  EXPECT_EQ(level_at(amr, 0.25), 0);
}

// The indicators read the solution, not what a boundary condition put in
// the ghosts: a fixed inflow state of twice the gas pressure next to a gas
// at rest is a jump to Loehner's estimator only through the ghost, so the
// block at that face stays on the root level, while the same jump inside
// the domain refines its block. Before the edge cells left the direction
// across the domain's edge out, the inflow block refined too (and in the
// shocked layer's channel, its inflow column stayed on the finest level).
TEST(AmrAdaptive, BoundaryGhostsRefineNothingWhileTheSameJumpInsideDoes) {
  auto deck = [](const std::string& regions) {
    return "problem: {t_end: 1.0}\n"
           "mesh: {dim: 1, cells: [40], block_cells: [10], lower: [0.0], upper: [1.0], max_level: 1,\n"
           "       adapt: {every: 2, buffer: 1, criteria: [{field: gas.p, method: loehner, refine: 0.3, "
           "derefine: 0.1}]}}\n"
           "boundary: {x_lower: inflow, x_lower_inflow: {rho: 1.0, p: 2.0e5}, x_upper: reflecting}\n"
           "gas: {gamma: 1.4}\n"
           "initial:\n"
           "  state: {rho: 1.0, p: 1.0e5}\n" + regions;
  };
  auto at_rest = gs::testing::make_simulation(deck(""));
  EXPECT_EQ(level_at(at_rest, 0.01), 0);
  EXPECT_EQ(at_rest.mesh().num_global_blocks(), 4);
  auto inner_jump = gs::testing::make_simulation(
      deck("  regions: [{shape: halfspace, axis: x, side: below, position: 0.6, state: {rho: 1.0, p: 2.0e5}}]\n"));
  EXPECT_EQ(level_at(inner_jump, 0.6), 1);
}

// A criterion's max_level caps what it refines: Sod's adaptive run with
// the density criterion capped at level 1 has no level-2 block at any
// output and follows the shock on level 1, while the same deck uncapped
// puts the shock on level 2 (the test above).
TEST(AmrAdaptive, ACriterionRefinesNoFinerThanItsMaxLevel) {
  const std::string adapt =
      ", max_level: 2, adapt: {every: 2, buffer: 2, criteria: [{field: gas.rho, method: loehner, refine: 0.3, "
      "derefine: 0.1, max_level: 1}]}";
  auto amr = gs::testing::make_simulation(sod_deck(100, 10, adapt));
  int finest = 0;
  for (double t : {0.05, 0.1, 0.2}) {
    gs::testing::run_to(amr, t);
    for (const auto& box : amr.mesh().boxes()) finest = std::max(finest, box.level);
  }
  EXPECT_EQ(finest, 1);
  EXPECT_EQ(level_at(amr, 0.850), 1);  // the shock
  EXPECT_EQ(level_at(amr, 0.05), 0);
}

// A dense disc carrying particles across a periodic box at (2, 1) m/s, the
// levels following its edge (the density's Loehner indicator and the bins'
// alpha gradient): blocks refine ahead of the disc and coarsen behind it.
// Every regrid copies, prolongs or restricts conservatively, so the totals
// stay at round-off while the tree changes (the bin's mass less what the
// positivity clip added at the disc's trailing edge).
TEST(AmrAdaptive, RegridsOfAPeriodicRunConserveToRoundOff) {
  const std::string deck = gs::testing::advected_dusty_disc_deck(
      "mesh: {dim: 2, cells: [32, 32], block_cells: [8, 8], lower: [0, 0], upper: [1, 1], max_level: 2,\n"
      "       adapt: {every: 2, criteria: [{field: gas.rho, method: loehner, refine: 0.5, derefine: 0.15},\n"
      "                                    {field: solid.alpha_total, method: gradient, refine: 2e-3}]}}",
      0.15);
  auto sim = gs::testing::make_simulation(deck);
  const int blocks0 = sim.grid().num_blocks();
  ASSERT_EQ(sim.mesh().tree().finest_level(), 2);
  const auto& v = sim.layout();
  const auto before = sim.totals();
  gs::testing::run_to(sim, 0.15);
  const auto after = sim.totals();
  const double m = before[v.gas_density()] + before[v.bin_density(0)];
  auto mixture_momentum = [&](const std::vector<double>& t, int d) { return t[v.gas_momentum(d)] + t[v.bin_momentum(0, d)]; };
  const double drift[4] = {
      relative_drift(before[v.gas_density()], after[v.gas_density()], before[v.gas_density()]),
      relative_drift(before[v.bin_density(0)] + sim.clipped_mass(), after[v.bin_density(0)], before[v.bin_density(0)]),
      relative_drift(mixture_momentum(before, 0), mixture_momentum(after, 0), 2.0 * m),
      relative_drift(mixture_momentum(before, 1), mixture_momentum(after, 1), 2.0 * m)};
  std::printf("adaptive periodic run: %ld regrids, blocks %d -> %d, %ld fallback cells; drift gas mass %.2e bin mass "
              "(less the clipped mass) %.2e mom_x %.2e mom_y %.2e\n",
              sim.regrids(), blocks0, sim.grid().num_blocks(), sim.regrid_fallback_cells(), drift[0], drift[1],
              drift[2], drift[3]);
  EXPECT_GT(sim.regrids(), 5);
  // Round-off: the gas mass drifted by 9.6e-14 at d46ad9a, by 1.1e-13 once
  // the one-bin closures took libmvec's cbrt and by 2.0e-13 once the whole
  // source step went on the vector lanes: changes of last bits only, of
  // terms that move no mass, which move the run's round-off. The bound is
  // 5e-13, ~2000 ulp of the total: round-off, no room for a flux left
  // uncorrected at a level change, which moves a face's flux times dt.
  for (double d : drift) EXPECT_LT(d, 5e-13);
}
