// Regression test of the 2D shock-over-dust-layer scene (thesis Sec. 5.3,
// inputs/dust_layer_2d_case1.yaml at its default mesh: 3 adaptive levels,
// finest 2.1 mm) run in-process to 2.4 ms (the shock near x = 1.25 m).
// Asserted, as what must hold on any grid: the gas shock runs at about
// the Mach 1.4 speed of clean air, a little slower; ahead of it the layer is undisturbed; the run needs no
// step retry and clips a negligible mass. Printed, not asserted: the edge
// heights of both bins behind the shock. The thesis finds the 80 um grains
// lifted centimetres high within a metre behind the shock (Fig. 5.10); on
// this grid by 2.4 ms the 80 um edge has not risen within 0.9 m of the
// shock and the 10 um edge by one cell 0.5-0.9 m behind it (a known gap, see
// the deck header), so a test of that finding would fail today. (With F at
// any alpha both edges stood one cell higher everywhere, ahead of the shock
// too: that was the layer's top creeping, not lifting.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/diagnostics/lifting_height.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/io/snapshot.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

// Mean of a bin's edge height over the columns between `near` and `far`
// metres behind the shock.
double mean_height(const gs::LiftingProfile& p, int bin, double near, double far) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < p.x.size(); ++i) {
    const double behind = p.shock_x - p.x[i];
    if (behind < near || behind > far) continue;
    sum += p.height[bin][i];
    ++n;
  }
  return n ? sum / n : std::nan("");
}

}  // namespace

TEST(DustLayerScenes, CaseOneShockRunsAtMachSpeedOverAnUndisturbedLayer) {
  const double t_end = 2.4e-3;
  gs::Deck deck = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/dust_layer_2d_case1.yaml",
                                 {"problem.t_end=2.4e-3"});
  gs::Simulation sim(gs::make_run_config(deck));
  const auto& v = sim.layout();
  const auto totals0 = sim.totals();
  const gs::Snapshot snap0 = gs::take_snapshot(sim);
  gs::testing::run_to(sim, t_end);
  const gs::Snapshot snap = gs::take_snapshot(sim);
  gs::LiftingSettings ls;
  ls.layer_top = 0.0127;
  ls.ambient_pressure = 67000.0;
  const gs::LiftingProfile p = gs::lifting_profile(snap, ls);
  ASSERT_TRUE(p.shock_found);
  // Mach 1.4 at 295 K: 482 m/s from x = 0.1 m.
  const double expected_shock = 0.1 + 1.4 * std::sqrt(1.4 * 8.314462618 / 0.0289647 * 295.0) * t_end;
  const double near_80 = mean_height(p, 0, 0.05, 0.25), far_80 = mean_height(p, 0, 0.5, 0.9);
  const double near_10 = mean_height(p, 1, 0.05, 0.25), far_10 = mean_height(p, 1, 0.5, 0.9);
  const double ahead_80 = mean_height(p, 0, -0.5, -0.05), ahead_10 = mean_height(p, 1, -0.5, -0.05);
  // Ahead of the shock, each column's edge against its own at t = 0.
  const gs::LiftingProfile p0 = gs::lifting_profile(snap0, ls);
  ASSERT_EQ(p0.x.size(), p.x.size());
  double rise_ahead = -1, fall_ahead = -1;
  for (size_t i = 0; i < p.x.size(); ++i) {
    const double behind = p.shock_x - p.x[i];
    if (behind < -0.5 || behind > -0.05) continue;
    for (int l = 0; l < 2; ++l) {
      rise_ahead = std::max(rise_ahead, p.height[l][i] - p0.height[l][i]);
      fall_ahead = std::max(fall_ahead, p0.height[l][i] - p.height[l][i]);
    }
  }
  const double clipped = sim.clipped_mass() / (totals0[v.bin_density(0)] + totals0[v.bin_density(1)]);
  std::printf("dust layer case I at t = %.1f ms, %d blocks: shock x %.3f m (expected %.3f); edge height [mm] "
              "80 um: %.2f (0.05-0.25 m behind), %.2f (0.5-0.9 m), %.2f (ahead); 10 um: %.2f, %.2f, %.2f; "
              "retries %ld, clipped %.2e of the dust; ahead, against t = 0: edge rise %.3e m, fall %.3e m\n",
              t_end * 1e3, sim.grid().num_blocks(), p.shock_x, expected_shock, 1e3 * near_80, 1e3 * far_80,
              1e3 * ahead_80, 1e3 * near_10, 1e3 * far_10, 1e3 * ahead_10, sim.retried_steps(), clipped, rise_ahead,
              fall_ahead);
  // The layer takes momentum and energy out of the shocked gas, so the shock
  // runs a little slower than in clean air (measured: 1.239 m against 1.257).
  EXPECT_NEAR(p.shock_x, expected_shock, 0.05);
  EXPECT_LT(p.shock_x, expected_shock);
  // Ahead of the shock nothing lifts the layer: no column's edge rises above
  // its own at t = 0, and none falls faster than free fall (the top can only
  // settle). With the dense-packing flux F at any alpha
  // (granular.dense_packing.dissipation_onset=none) the top crept past the
  // 5e-5 edge and this failed: the edge rose by one cell (2.08 mm).
  EXPECT_LE(rise_ahead, 0.0);
  EXPECT_LE(fall_ahead, 0.5 * 9.81 * t_end * t_end);
  EXPECT_GE(rise_ahead, 0.0) << "no column ahead of the shock";
  EXPECT_EQ(sim.retried_steps(), 0);
  EXPECT_LT(clipped, 1e-6);
}
