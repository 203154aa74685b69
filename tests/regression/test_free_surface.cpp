// A shock over a dense two-bin layer on a wall (thesis 5.3 in miniature):
// at the layer's free surface the bins' solids pressure must not fling the
// vanishing mass above it faster than the gas. Before the free-surface
// treatment of the bin pressure flux (GranularFaceFlux) cells just above the
// layer reached bin speeds of km/s and Theta ~ 1e5 m^2/s^2, and their speed
// set a time step 20x too small.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

TEST(FreeSurface, LayerEdgeBinsStaySlowerThanTheGas) {
  const std::string deck =
      "problem: {t_end: 5.0e-4}\n"
      "mesh: {dim: 2, cells: [192, 32], block_cells: [32, 16], lower: [0.0, 0.0], upper: [0.6, 0.1]}\n"
      "boundary: {x_lower: inflow, x_lower_inflow: {post_shock: true}, x_upper: outflow,"
      " y_lower: reflecting, y_upper: reflecting}\n"
      "granular:\n  bins:\n    - {diameter: 80.0e-6, density: 1300.0}\n    - {diameter: 10.0e-6, density: 1300.0}\n"
      "initial:\n  state: {T: 300.0, p: 101325.0}\n  shock: {mach: 1.5, position: 0.05}\n"
      "  regions:\n    - {shape: box, lower: [0.1, 0.0], upper: [0.6, 0.0127],"
      " state: {T: 300.0, p: 101325.0, bins: [{alpha: 0.235}, {alpha: 0.235}]}}\n";
  auto sim = gs::testing::make_simulation(deck);
  // Bounded: flung trace particles shrink the step ~20x and never get there.
  while (sim.time() < 5.0e-4 * (1 - 1e-12) && sim.step() < 1500)
    sim.advance_with_retry(std::min(sim.stable_dt(), 5.0e-4 - sim.time()));
  ASSERT_GE(sim.time(), 5.0e-4 * (1 - 1e-12)) << "stopped after " << sim.step() << " steps";
  const auto s = gs::take_snapshot(sim);
  auto field = [&](const char* n) { return s.values[gs::testing::field_index(s, n)]; };
  const auto ug = field("gas.u"), vg = field("gas.v");
  double gas_max = 0;
  for (size_t o = 0; o < ug.size(); ++o) gas_max = std::max(gas_max, std::hypot(ug[o], vg[o]));
  for (int b = 1; b <= 2; ++b) {
    const std::string p = "bin" + std::to_string(b);
    const auto a = field((p + ".alpha").c_str()), u = field((p + ".u").c_str()), v = field((p + ".v").c_str()),
               th = field((p + ".theta").c_str());
    double speed = 0, theta = 0;
    for (size_t o = 0; o < a.size(); ++o)
      if (a[o] > 1e-9) {
        speed = std::max(speed, std::hypot(u[o], v[o]));
        theta = std::max(theta, th[o]);
      }
    // Measured at t = 0.5 ms: see the closing note; without the treatment
    // bin speeds of 2.6 km/s and Theta 5e5 m^2/s^2 by this time.
    std::printf("%s: max speed %.1f m/s (gas %.1f), max Theta %.3g m^2/s^2\n", p.c_str(), speed, gas_max, theta);
    EXPECT_LT(speed, gas_max) << p;
    EXPECT_LT(theta, 100.0) << p;
  }
}

// The dense curtain (inputs/dense_curtain_1d.yaml) at its own resolution
// (the runaway needs the resolved, very thin leading edge: 400 cells do not
// show it):
// the leading edge of the rock dust running ahead of the curtain must keep
// a bounded Theta and move with the gas. With Theta MUSCL-reconstructed at
// the bins' edges (GranularFaceFlux::bin_edge_in_stencil) it reached 1e7
// m^2/s^2 at alpha ~ 1e-11 there and the trace dust ran at 280 m/s against
// the gas's 155 m/s; with cell values at edges Theta <= 7 m^2/s^2.
TEST(FreeSurface, CurtainLeadingEdgeKeepsBoundedTheta) {
  gs::Deck deck = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/dense_curtain_1d.yaml");
  gs::Simulation sim(gs::make_run_config(deck));
  // ~4200 steps with the treatment; without it the runaway Theta shrinks
  // the step so far that the run does not get there in 6000.
  while (sim.time() < 4.0e-4 * (1 - 1e-12) && sim.step() < 6000)
    sim.advance_with_retry(std::min(sim.stable_dt(), 4.0e-4 - sim.time()));
  ASSERT_GE(sim.time(), 4.0e-4 * (1 - 1e-12)) << "stopped after " << sim.step() << " steps";
  const auto s = gs::take_snapshot(sim);
  auto field = [&](const std::string& n) { return s.values[gs::testing::field_index(s, n)]; };
  const auto ug = field("gas.u");
  const double gas_max = *std::max_element(ug.begin(), ug.end());
  for (int b = 1; b <= 3; ++b) {
    const std::string p = "bin" + std::to_string(b);
    const auto a = field(p + ".alpha"), u = field(p + ".u"), th = field(p + ".theta");
    double speed = 0, theta = 0;
    // Every cell the bin is present in (alpha > 1e-12, kAbsentAlpha): the
    // runaway lived at alpha ~ 1e-11.
    for (size_t o = 0; o < a.size(); ++o)
      if (a[o] > 1e-12) {
        speed = std::max(speed, std::fabs(u[o]));
        theta = std::max(theta, th[o]);
      }
    std::printf("curtain %s: max speed %.1f m/s (gas %.1f), max Theta %.3g m^2/s^2\n", p.c_str(), speed, gas_max, theta);
    EXPECT_LT(speed, 1.1 * gas_max) << p;
    EXPECT_LT(theta, 100.0) << p;
  }
}
