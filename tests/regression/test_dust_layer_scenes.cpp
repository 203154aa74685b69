// Regression tests of the 2D shock-over-dust-layer scenes at their default
// meshes (3 adaptive levels): case I (thesis Sec. 5.3,
// inputs/dust_layer_2d_case1.yaml, finest 2.1 mm) run in-process to 2.4 ms
// (the shock near x = 1.25 m) and the stratified layers (Sec. 5.4.2,
// inputs/stratified_layers_2d.yaml, finest 1.06 mm) to 1.5 ms.
// Asserted, as what must hold on any grid: the gas shock runs at about
// the Mach 1.4 speed of clean air, a little slower; ahead of it the layer is
// undisturbed; the run needs no step retry and clips a negligible mass.
// Printed, not asserted: the edge heights of both bins behind the shock.
// The thesis finds the 80 um grains lifted centimetres high within a metre
// behind the shock (Fig. 5.10, and over the 10 um layer in Fig. 5.25); on
// case I's grid by 2.4 ms the 80 um edge has not risen within 0.9 m of the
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

// What must hold on any grid for a shock over a layer scene: the deck run
// to t_end, its gas shock at about the Mach 1.4 position from shock_x0, a
// little behind it; ahead of the shock no column's edge above its own at
// t = 0 and none fallen faster than free fall; no step retried; a
// negligible clipped mass. Prints and returns the two bins' mean edge
// heights 0.05-0.25 m behind the shock and 0.05-0.5 m ahead of it.
struct EdgeHeights {
  double near[2], ahead[2];
};

EdgeHeights expect_layer_scene_holds(const std::string& deck_name, const std::string& label, double t_end,
                              double shock_x0, double layer_top, double shock_tolerance) {
  gs::Deck deck = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/" + deck_name,
                                 {"problem.t_end=" + std::to_string(t_end)});
  gs::Simulation sim(gs::make_run_config(deck));
  const auto& v = sim.layout();
  const auto totals0 = sim.totals();
  const gs::Snapshot snap0 = gs::take_snapshot(sim);
  gs::testing::run_to(sim, t_end);
  const gs::Snapshot snap = gs::take_snapshot(sim);
  gs::LiftingSettings ls;
  ls.layer_top = layer_top;
  ls.ambient_pressure = 67000.0;
  const gs::LiftingProfile p = gs::lifting_profile(snap, ls);
  EdgeHeights heights{};
  EXPECT_TRUE(p.shock_found) << label;
  if (!p.shock_found) return heights;
  // Mach 1.4 at 295 K: 482 m/s.
  const double expected_shock = shock_x0 + 1.4 * std::sqrt(1.4 * 8.314462618 / 0.0289647 * 295.0) * t_end;
  const double near_0 = mean_height(p, 0, 0.05, 0.25), far_0 = mean_height(p, 0, 0.5, 0.9);
  const double near_1 = mean_height(p, 1, 0.05, 0.25), far_1 = mean_height(p, 1, 0.5, 0.9);
  const double ahead_0 = mean_height(p, 0, -0.5, -0.05), ahead_1 = mean_height(p, 1, -0.5, -0.05);
  // Ahead of the shock, each column's edge against its own at t = 0.
  const gs::LiftingProfile p0 = gs::lifting_profile(snap0, ls);
  EXPECT_EQ(p0.x.size(), p.x.size());
  if (p0.x.size() != p.x.size()) return heights;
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
  std::printf("%s at t = %.1f ms, %d blocks: shock x %.3f m (expected %.3f); edge height [mm] "
              "bin 1: %.2f (0.05-0.25 m behind), %.2f (0.5-0.9 m), %.2f (ahead); bin 2: %.2f, %.2f, %.2f; "
              "retries %ld, clipped %.2e of the dust; ahead, against t = 0: edge rise %.3e m, fall %.3e m\n",
              label.c_str(), t_end * 1e3, sim.grid().num_blocks(), p.shock_x, expected_shock, 1e3 * near_0,
              1e3 * far_0, 1e3 * ahead_0, 1e3 * near_1, 1e3 * far_1, 1e3 * ahead_1, sim.retried_steps(), clipped,
              rise_ahead, fall_ahead);
  // The layer takes momentum and energy out of the shocked gas, so the shock
  // runs a little slower than in clean air.
  EXPECT_NEAR(p.shock_x, expected_shock, shock_tolerance) << label;
  EXPECT_LT(p.shock_x, expected_shock) << label;
  // Ahead of the shock nothing lifts the layer: no column's edge rises above
  // its own at t = 0, and none falls faster than free fall (the top can only
  // settle). With the dense-packing flux F at any alpha
  // (granular.dense_packing.dissipation_onset=none) case I's top crept past
  // the 5e-5 edge and this failed: the edge rose by one cell (2.08 mm).
  EXPECT_LE(rise_ahead, 0.0) << label;
  EXPECT_LE(fall_ahead, 0.5 * 9.81 * t_end * t_end) << label;
  EXPECT_GE(rise_ahead, 0.0) << label << ": no column ahead of the shock";
  EXPECT_EQ(sim.retried_steps(), 0) << label;
  EXPECT_LT(clipped, 1e-6) << label;
  heights = {{near_0, near_1}, {ahead_0, ahead_1}};
  return heights;
}

}  // namespace

// Case I (measured: the shock at 1.239 m against 1.257 in clean air).
TEST(DustLayerScenes, CaseOneShockRunsAtMachSpeedOverAnUndisturbedLayer) {
  expect_layer_scene_holds("dust_layer_2d_case1.yaml", "dust layer case I", 2.4e-3, 0.1, 0.0127, 0.05);
}

// The stratified layers, 10 um over 80 um (inputs/stratified_layers_2d.yaml),
// to 1 ms (the shock near 0.53 m). Besides what holds for case I, the
// thesis' first stage behind the shock (Sec. 5.4.2.1): the top layer is
// pressed into the bottom one and the two mix, so the bottom bin's edge
// stands higher behind the shock than ahead of it, by at least one finest
// cell (1.06 mm; measured 1.43 mm, from 3.67 to 2.24 mm below the top).
TEST(DustLayerScenes, StratifiedLayersMixBehindTheShockOverAnUndisturbedLayer) {
  const EdgeHeights h =
      expect_layer_scene_holds("stratified_layers_2d.yaml", "stratified layers", 1.0e-3, 0.05, 0.0127, 0.05);
  EXPECT_GE(h.near[0] - h.ahead[0], 1.06e-3);
}
