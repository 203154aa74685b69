// The force budget of every bin (output.force_budget,
// diagnostics/force_budget.hpp): the accelerations of its terms add up to
// the bins' velocity change over a short step, gravity and drag match their
// formulas, the hydrostatic gas gives the grains their buoyancy, and runs
// without the key carry none of it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "grainshock/diagnostics/force_budget.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/io/snapshot.hpp"
#include "grainshock/physics/granular/drag.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

// A 2D box under gravity: a two-layer bed of 10 and 80 um grains (alpha
// 0.3 per bin below y = 0.2, 0.1 up to 0.4), the 80 um bin moving at 1 m/s
// along x, gas at rest below y = 0.3 and at 10 m/s above it (drag,
// hindrance, lift at the shear, Archimedes and stress at the layer step).
const char* kBed =
    "problem: {t_end: 1.0}\n"
    "mesh: {dim: 2, cells: [8, 32], block_cells: [8, 16], lower: [0.0, 0.0], upper: [0.1, 0.8]}\n"
    "boundary: {x_lower: periodic, x_upper: periodic, y_lower: reflecting, y_upper: reflecting}\n"
    "numerics: {cfl: 0.4}\n"
    "gas: {gamma: 1.4, molecular_weight: 0.0289647}\n"
    "granular:\n"
    "  gravity: [0.0, -9.81]\n"
    "  terms: {gravity: true, lift: true}\n"
    "  bins:\n"
    "    - {name: fine, diameter: 1.0e-5, density: 1300.0}\n"
    "    - {name: coarse, diameter: 8.0e-5, density: 1300.0}\n"
    "initial:\n"
    "  state: {T: 300.0, p: 1.0e5, u: 10.0}\n"
    "  regions:\n"
    "    - {shape: box, lower: [0.0, 0.0], upper: [0.1, 0.4], state: {T: 300.0, p: 1.0e5, u: 10.0, bins: [{alpha: 0.1, theta: 1.0}, {alpha: 0.1, u: 1.0, theta: 1.0}]}}\n"
    "    - {shape: box, lower: [0.0, 0.0], upper: [0.1, 0.3], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.1, theta: 1.0}, {alpha: 0.1, u: 1.0, theta: 1.0}]}}\n"
    "    - {shape: box, lower: [0.0, 0.0], upper: [0.1, 0.2], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.3, theta: 1.0}, {alpha: 0.3, u: 1.0, theta: 1.0}]}}\n"
    "output: {force_budget: true}\n";

double value(const gs::Snapshot& s, const std::string& field, size_t o) {
  return gs::testing::field_values(s, field)[o];
}

double budget_sum(const gs::Snapshot& s, int bin, const char* axis, size_t o) {
  double a = 0;
  for (int t = 0; t < gs::kForceTerms; ++t)
    a += value(s, "bin" + std::to_string(bin) + ".accel_" + gs::force_term_name(t) + "_" + axis, o);
  return a;
}

}  // namespace

// Over a step of 1e-10 s the change of every bin velocity divided by the
// step is the sum of the budget's terms, in cells away from the bed's top
// (where the velocity of the vanishing bins is not advected uniformly). The
// rates are those at the step's start, so they differ from the mean over
// the step by about lambda dt / 2, lambda the fastest relaxation: the gas,
// 140 times lighter than the grains it carries, relaxes at ~1e6 1/s. Measured
// 7e-5 of the largest acceleration (5e-3 at 1e-8 s, first order);
// asserted 1e-3.
TEST(ForceBudget, TermsAddUpToTheVelocityChangeOverAStep) {
  auto sim = gs::testing::make_simulation(kBed);
  const auto before = gs::take_snapshot(sim);
  const double dt = 1e-10;
  sim.advance(dt);
  const auto after = gs::take_snapshot(sim);
  const char* axes[2] = {"x", "y"};
  const char* vel[2] = {".u", ".v"};
  double largest = 0, worst = 0, stress = 0, lift = 0;
  int compared = 0;
  for (size_t o = 0; o < before.values[0].size(); ++o) {
    if (gs::testing::snapshot_center(before, o, 1) > 0.35) continue;
    for (int bin = 1; bin <= 2; ++bin)
      for (int d = 0; d < 2; ++d) {
        const std::string b = "bin" + std::to_string(bin);
        const double dv = (value(after, b + vel[d], o) - value(before, b + vel[d], o)) / dt;
        const double sum = budget_sum(before, bin, axes[d], o);
        largest = std::max(largest, std::fabs(sum));
        worst = std::max(worst, std::fabs(dv - sum));
        stress = std::max(stress, std::fabs(value(before, b + ".accel_stress_" + axes[d], o)));
        lift = std::max(lift, std::fabs(value(before, b + ".accel_lift_" + axes[d], o)));
        ++compared;
      }
  }
  std::printf("force budget: %d comparisons, largest acceleration %.4e m/s^2, worst mismatch %.3e; largest stress "
              "%.4e, lift %.4e\n",
              compared, largest, worst, stress, lift);
  EXPECT_GT(stress, 100 * worst);  // the step in the bed is inside the comparison
  EXPECT_GT(lift, 0.0);
  EXPECT_GT(compared, 0);
  EXPECT_GT(largest, 1e3);  // drag of the coarse bin's 1 m/s slip and the 10 m/s above the shear
  EXPECT_LT(worst, 1e-3 * largest);
}

// Term by term where the answer is known: gravity is g; drag is
// K (u_g - u)/(alpha rho_s) with Gidaspow's K; with one bin moving and the
// other at rest the hindrance pushes them apart by equal and opposite
// momentum; in the lower layer, away from its edges, the hydrostatic gas
// gives the grains -grad p / rho_s = rho_g g / rho_s upwards, and the
// uniform solids pressure no stress.
TEST(ForceBudget, TermsMatchTheirFormulas) {
  auto sim = gs::testing::make_simulation(kBed);
  const auto s = gs::take_snapshot(sim);
  const double mu = sim.config().granular.viscosity;
  int checked = 0;
  for (size_t o = 0; o < s.values[0].size(); ++o) {
    const double y = gs::testing::snapshot_center(s, o, 1);
    if (y > 0.4) {
      EXPECT_EQ(value(s, "bin1.accel_gravity_y", o), 0.0) << "no grains, no budget";
      continue;
    }
    EXPECT_DOUBLE_EQ(value(s, "bin1.accel_gravity_y", o), -9.81);
    EXPECT_DOUBLE_EQ(value(s, "bin2.accel_gravity_y", o), -9.81);
    EXPECT_EQ(value(s, "bin2.accel_gravity_x", o), 0.0);
    const double a1 = value(s, "bin1.alpha", o), a2 = value(s, "bin2.alpha", o);
    const double rho_g = value(s, "gas.rho", o), ug = value(s, "gas.u", o);
    const double u2 = value(s, "bin2.u", o);
    const double K2 = gs::granular::gidaspow_exchange_coefficient(1.0 - a1 - a2, a2, rho_g, mu, 8.0e-5,
                                                                   std::fabs(ug - u2));
    EXPECT_NEAR(value(s, "bin2.accel_drag_x", o), K2 * (ug - u2) / (a2 * 1300.0),
                1e-12 * std::fabs(K2 * (ug - u2) / (a2 * 1300.0)));
    const double h1 = value(s, "bin1.accel_hindrance_x", o) * a1, h2 = value(s, "bin2.accel_hindrance_x", o) * a2;
    EXPECT_GT(h1, 0.0);
    EXPECT_NEAR(h1, -h2, 1e-12 * h1);
    if (y > 0.05 && y < 0.15) {
      EXPECT_NEAR(value(s, "bin1.accel_archimedes_y", o), 9.81 * rho_g / 1300.0, 1e-3 * 9.81 * rho_g / 1300.0);
      EXPECT_NEAR(value(s, "bin1.accel_stress_y", o), 0.0, 1e-9);
      EXPECT_NEAR(value(s, "bin1.accel_lift_y", o), 0.0, 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// Lift acts at the gas shear (y = 0.3), upwards or downwards by the slip.
TEST(ForceBudget, LiftAppearsAtTheGasShear) {
  auto sim = gs::testing::make_simulation(kBed);
  const auto s = gs::take_snapshot(sim);
  double at_shear = 0, elsewhere = 0;
  for (size_t o = 0; o < s.values[0].size(); ++o) {
    const double y = gs::testing::snapshot_center(s, o, 1), a = std::fabs(value(s, "bin1.accel_lift_y", o));
    (std::fabs(y - 0.3) < 0.03 ? at_shear : elsewhere) = std::max(std::fabs(y - 0.3) < 0.03 ? at_shear : elsewhere, a);
  }
  std::printf("lift: %.4e m/s^2 at the shear, %.4e elsewhere\n", at_shear, elsewhere);
  EXPECT_GT(at_shear, 0.1);
  EXPECT_LT(elsewhere, 1e-12 * at_shear);
}

// Without output.force_budget the face arrays hold no stress slots and the
// snapshots no accelerations.
TEST(ForceBudget, RunsWithoutItCarryNone) {
  std::string deck = kBed;
  deck.replace(deck.find("force_budget: true"), 18, "force_budget: false");
  auto with = gs::testing::make_simulation(kBed);
  auto without = gs::testing::make_simulation(deck);
  EXPECT_EQ(with.layout().num_face(), without.layout().num_face() + 2);
  EXPECT_FALSE(without.layout().force_budget);
  const auto s = gs::take_snapshot(without);
  for (const auto& n : s.names) EXPECT_EQ(n.find("accel_"), std::string::npos) << n;
  EXPECT_EQ(gs::take_snapshot(with).names.size(), s.names.size() + 2 * 6 * 2);
}
