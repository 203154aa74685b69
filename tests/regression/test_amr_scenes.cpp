// Adaptive meshes against the uniform mesh of their finest cells on two
// scenes of inputs/: the 1D dusty shock of the thesis (case I cloud) and the
// 2D shock over a cylinder. The bound is not pinned to a measured error: the
// adaptive run must be closer to the fine uniform run than a uniform run at
// twice the fine spacing is (mean |difference| over the fine cells), i.e.
// it must keep the finest mesh's accuracy where it matters; and it must take
// fewer cell updates. Each test prints the figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

std::string read_deck(const std::string& name) {
  std::ifstream in(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Mean |a - reference| over the cells of `reference`, relative to the mean |reference|.
double mean_difference(const gs::Snapshot& a, const gs::Snapshot& reference, const std::string& field) {
  const auto& fa = gs::testing::field_values(a, field);
  const auto& fr = gs::testing::field_values(reference, field);
  double diff = 0, scale = 0;
  for (size_t o = 0; o < fr.size(); ++o) {
    const double x = gs::testing::snapshot_center(reference, o, 0), y = gs::testing::snapshot_center(reference, o, 1);
    diff += std::fabs(gs::testing::sample(a, fa, x, y) - fr[o]);
    scale += std::fabs(fr[o]);
  }
  return diff / scale;
}

struct SceneRun {
  gs::Snapshot snap;
  double updates;
};

SceneRun run_scene(const std::string& deck, const std::vector<std::string>& overrides, double t_end) {
  auto sim = gs::testing::make_simulation(deck, overrides);
  const double updates = gs::testing::run_to(sim, t_end);
  return {gs::take_snapshot(sim), updates};
}

void expect_adaptive_keeps_fine_accuracy(const SceneRun& fine, const SceneRun& coarse, const SceneRun& amr,
                                         const std::vector<std::string>& fields, const char* scene) {
  for (const auto& f : fields) {
    const double d_amr = mean_difference(amr.snap, fine.snap, f), d_coarse = mean_difference(coarse.snap, fine.snap, f);
    std::printf("%s %s: adaptive vs fine %.3e, half-resolution uniform vs fine %.3e\n", scene, f.c_str(), d_amr,
                d_coarse);
    EXPECT_LT(d_amr, 0.5 * d_coarse) << scene << " " << f;
  }
  std::printf("%s: cell updates adaptive %.3e, fine uniform %.3e (ratio %.2f)\n", scene, amr.updates, fine.updates,
              amr.updates / fine.updates);
  EXPECT_LT(amr.updates, 0.7 * fine.updates) << scene;
}

}  // namespace

// Case I cloud (80 + 10 um, thesis Table 5.2) at 2e-4 s: fine 1200 cells,
// half-resolution 600, adaptive 300 root cells + 2 levels on the gas density
// (Loehner) and wherever any grains are.
TEST(AmrScenes, DustyShockCloudKeepsTheFineUniformAccuracy) {
  const std::string deck = read_deck("shock_cloud_1d_case1.yaml");
  const double t = 2.0e-4;
  const SceneRun fine = run_scene(deck, {"mesh.cells=[1200]", "mesh.block_cells=[20]"}, t);
  const SceneRun coarse = run_scene(deck, {"mesh.cells=[600]", "mesh.block_cells=[20]"}, t);
  const SceneRun amr = run_scene(deck,
                      {"mesh.cells=[300]", "mesh.block_cells=[20]", "mesh.max_level=2",
                       "mesh.adapt={every: 2, criteria: [{field: gas.rho, method: loehner, refine: 0.3, derefine: "
                       "0.1}, {field: solid.alpha_total, method: value, refine: 1.0e-7, derefine: 1.0e-8}]}"},
                      t);
  expect_adaptive_keeps_fine_accuracy(fine, coarse, amr, {"gas.rho", "gas.p", "bin1.alpha", "bin2.alpha", "bin2.u"},
                                      "dusty shock 1D");
}

// The default 2D scene at 6e-4 s: fine 384 x 128, half-resolution 192 x 64,
// adaptive inputs/shock_cylinder_2d_amr.yaml (96 x 32 + 2 levels).
TEST(AmrScenes, ShockOverCylinderKeepsTheFineUniformAccuracy) {
  const double t = 6.0e-4;
  const SceneRun fine = run_scene(read_deck("shock_cylinder_2d.yaml"), {}, t);
  const SceneRun coarse = run_scene(read_deck("shock_cylinder_2d.yaml"), {"mesh.cells=[192, 64]", "mesh.block_cells=[16, 16]"}, t);
  const SceneRun amr = run_scene(read_deck("shock_cylinder_2d_amr.yaml"), {}, t);
  expect_adaptive_keeps_fine_accuracy(fine, coarse, amr, {"gas.rho", "gas.p", "gas.u"}, "shock over cylinder 2D");
}
