// Regression tests of the 2D shock-over-dust-layer scenes at their default
// meshes (3 adaptive levels): case I (thesis Sec. 5.3,
// inputs/dust_layer_2d_case1.yaml, finest 2.1 mm) run in-process to 2.4 ms
// (the shock near x = 1.25 m) and the stratified layers (Sec. 5.4.2,
// inputs/stratified_layers_2d.yaml, finest 1.06 mm) to 1 ms; the thesis'
// force analysis behind the shock on case I's short deck (1.27 mm), and the
// layer's front end on it under 0.32 mm cells.
// Asserted, as what must hold on any grid: the gas shock runs at about
// the Mach 1.4 speed of clean air, a little slower; ahead of it the layer is
// undisturbed; the run needs no step retry and clips a negligible mass.
// Printed, not asserted: the edge heights of both bins behind the shock.
// The thesis finds the 80 um grains lifted centimetres high within a metre
// behind the shock (Fig. 5.10, and over the 10 um layer in Fig. 5.25); on
// case I's grid by 2.4 ms the 80 um edge has not risen within 0.9 m of the
// shock and the 10 um edge by one cell 0.5-0.9 m behind it, so a test of
// that finding would fail on it. The rise near the shock is set by the
// resolved shear at the layer's top (docs/model.md, "Lifting and
// resolution": at 0.32 mm the 80 um edge stands 0.56 mm up 0.2-0.3 m
// behind the shock at 1 ms, at 0.635 mm 0.05 mm, at 1.27 mm not at all). (With F at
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

namespace {

// Mass-weighted mean of one of a bin's accelerations (binN.accel_<term>_y)
// over the dispersed cells at the layer's top (1e-5 < alpha_l < 2e-2) in
// the columns between `near` and `far` metres behind x_shock.
struct DispersedMean {
  double value = 0;
  int cells = 0;
};
DispersedMean dispersed_mean(const gs::Snapshot& s, int bin, const std::string& term, double x_shock, double near,
                             double far) {
  const std::string b = "bin" + std::to_string(bin);
  const auto& alpha = gs::testing::field_values(s, b + ".alpha");
  const auto& accel = gs::testing::field_values(s, b + ".accel_" + term + "_y");
  double sum = 0, weight = 0;
  DispersedMean m;
  for (size_t o = 0; o < alpha.size(); ++o) {
    const double behind = x_shock - gs::testing::snapshot_center(s, o, 0);
    if (behind < near || behind > far || alpha[o] <= 1e-5 || alpha[o] >= 2e-2) continue;
    sum += alpha[o] * accel[o];
    weight += alpha[o];
    ++m.cells;
  }
  m.value = weight > 0 ? sum / weight : std::nan("");
  return m;
}

// The thesis' force analysis near the shock (Sec. 5.3.4.1, its line A, Fig.
// 5.13-5.14): in the dust dispersed at the layer's top, lift pulls the
// larger grains up harder than the smaller ones, drag pushes the smaller
// ones down harder, and the hindrance (bin-bin drag) acts on the two in
// opposite directions, the 10 um grains pulling the 80 um ones down. On
// the short case I deck (1.27 mm cells) cut to its first 0.81 m and 1 ms,
// 0.1-0.3 m behind the shock. (At 0.635 and 0.32 mm the 80 um grains 0.1-0.2
// m behind feel 4266 and 7443 m/s^2 of lift: it grows with the resolved
// shear, docs/model.md "Lifting and resolution".)
void expect_larger_grains_feel_more_lift_and_less_drag(const std::string& label,
                                                       const std::vector<std::string>& variant) {
  const double t_end = 1.0e-3;
  std::vector<std::string> overrides = {"problem.t_end=" + std::to_string(t_end), "mesh.upper=[0.8128, 0.0508]",
                                        "mesh.cells=[640, 40]", "initial.regions[0].upper=[0.8128, 0.0127]",
                                        "output.force_budget=true"};
  overrides.insert(overrides.end(), variant.begin(), variant.end());
  gs::Deck deck =
      gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/dust_layer_2d_case1_short.yaml", overrides);
  gs::Simulation sim(gs::make_run_config(deck));
  gs::testing::run_to(sim, t_end);
  const gs::Snapshot snap = gs::take_snapshot(sim);
  gs::LiftingSettings ls;
  ls.layer_top = 0.0127;
  ls.ambient_pressure = 67000.0;
  const gs::LiftingProfile p = gs::lifting_profile(snap, ls);
  ASSERT_TRUE(p.shock_found) << label;
  const double near = 0.1, far = 0.3;
  DispersedMean lift[2], drag[2], hindrance[2];
  for (int l = 0; l < 2; ++l) {
    lift[l] = dispersed_mean(snap, l + 1, "lift", p.shock_x, near, far);
    drag[l] = dispersed_mean(snap, l + 1, "drag", p.shock_x, near, far);
    hindrance[l] = dispersed_mean(snap, l + 1, "hindrance", p.shock_x, near, far);
  }
  std::printf("%s at %.1f ms, shock x %.3f m; dispersed cells %.1f-%.1f m behind it: coarse bin (%d cells) "
              "lift %.0f, drag %.0f, hindrance %.0f m/s^2; 10 um (%d cells) lift %.0f, drag %.0f, hindrance %.0f\n",
              label.c_str(), t_end * 1e3, p.shock_x, near, far, lift[0].cells, lift[0].value, drag[0].value,
              hindrance[0].value, lift[1].cells, lift[1].value, drag[1].value, hindrance[1].value);
  ASSERT_GE(lift[0].cells, 10) << label;
  ASSERT_GE(lift[1].cells, 10) << label;
  EXPECT_GT(lift[1].value, 0.0) << label;
  EXPECT_GT(lift[0].value, lift[1].value) << label;
  EXPECT_LT(drag[0].value, 0.0) << label;
  EXPECT_LT(drag[1].value, drag[0].value) << label;
  EXPECT_LT(hindrance[0].value, 0.0) << label;
  EXPECT_GT(hindrance[1].value, 0.0) << label;
  EXPECT_EQ(sim.retried_steps(), 0) << label;
}

}  // namespace

// Case I (80 + 10 um; measured: lift 1071 against 469 m/s^2, drag -574
// against -6207, hindrance -3032 against +4100) and case II (120 + 10 um:
// 1298 / 510, -406 / -7132, -1784 / +3239).
TEST(DustLayerScenes, LargerGrainsFeelMoreLiftAndLessDragBehindTheShock) {
  expect_larger_grains_feel_more_lift_and_less_drag("short case I", {});
  expect_larger_grains_feel_more_lift_and_less_drag("short case II", {"granular.bins[0].diameter=120e-6"});
}

// The layer's front end under 0.32 mm cells (case I's short deck cut to its
// first 10 cm, 0.15 ms): the inflow's post-shock gas piles the front of the
// layer into a packed ridge whose top edge once had a face where the
// compaction speed was reconstructed to 0 while the solids pressure stayed
// positive; AUSM's pressure diffusion over c = eps then moved the 10 um grains
// at 2.5e8 m/s at step 546, and the run stopped at step 551 however small
// its step (docs/model.md, "Leading edges"). Coarser cells never met it.
TEST(DustLayerScenes, LayerFrontUnderFineCellsRunsWithoutRetries) {
  const double t_end = 1.5e-4;
  gs::Deck deck = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/dust_layer_2d_case1_short.yaml",
                                 {"problem.t_end=" + std::to_string(t_end), "mesh.upper=[0.1016, 0.0508]",
                                  "mesh.cells=[320, 160]", "mesh.block_cells=[40, 40]",
                                  "initial.regions[0].upper=[0.1016, 0.0127]"});
  gs::Simulation sim(gs::make_run_config(deck));
  const auto& v = sim.layout();
  const auto totals0 = sim.totals();
  gs::testing::run_to(sim, t_end);
  const double clipped = sim.clipped_mass() / (totals0[v.bin_density(0)] + totals0[v.bin_density(1)]);
  std::printf("layer front at 0.32 mm to %.2f ms: %ld steps, %ld retried, clipped %.2e of the dust\n", t_end * 1e3,
              sim.step(), sim.retried_steps(), clipped);
  EXPECT_EQ(sim.retried_steps(), 0);
  EXPECT_LT(clipped, 1e-9);
}
