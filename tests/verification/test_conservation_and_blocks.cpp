// Conservation to round-off on a periodic domain, and results that do not
// depend on how the domain is cut into blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "tests/support/equilibrium_decks.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

std::string shear_layer_deck(int n, int block, const std::string& bc_y) {
  return "problem: {t_end: 0.05}\n"
         "mesh: {dim: 2, cells: [" + std::to_string(n) + ", " + std::to_string(n) + "], block_cells: [" +
         std::to_string(block) + ", " + std::to_string(block) +
         "], lower: [0, 0], upper: [1, 1]}\n"
         "boundary: {x_lower: periodic, x_upper: periodic, y_lower: " + bc_y + ", y_upper: " + bc_y + "}\n" +
         gs::testing::kShearLayerInitial;
}

}  // namespace

TEST(Conservation, PeriodicDomainConservesToRoundOff) {
  auto sim = gs::testing::make_simulation(shear_layer_deck(64, 16, "periodic"));
  const auto before = sim.totals();
  int steps = 0;
  gs::testing::run_to(sim, 0.05, [&](gs::Simulation&) { ++steps; });
  const auto after = sim.totals();
  ASSERT_GT(steps, 10);
  const double mass_scale = std::fabs(before[0]), energy_scale = std::fabs(before[3]);
  // Momentum totals start near zero, so they are compared on the mass*speed scale.
  const double momentum_scale = mass_scale * 1.0;
  std::printf("relative drift after %d steps: mass %.3e mom_x %.3e mom_y %.3e energy %.3e\n", steps,
              (after[0] - before[0]) / mass_scale, (after[1] - before[1]) / momentum_scale,
              (after[2] - before[2]) / momentum_scale, (after[3] - before[3]) / energy_scale);
  EXPECT_LT(std::fabs(after[0] - before[0]) / mass_scale, 1e-13);
  EXPECT_LT(std::fabs(after[1] - before[1]) / momentum_scale, 1e-13);
  EXPECT_LT(std::fabs(after[2] - before[2]) / momentum_scale, 1e-13);
  EXPECT_LT(std::fabs(after[3] - before[3]) / energy_scale, 1e-13);
}

// Same cells, same arithmetic: one block and 16 blocks must agree bit for bit,
// with walls (reflecting) and periodic faces exercising every ghost path.
TEST(BlockDecomposition, OneBlockAndManyBlocksAgreeExactly) {
  for (const char* bc : {"reflecting", "outflow"}) {
    auto one = gs::testing::make_simulation(shear_layer_deck(32, 32, bc));
    auto many = gs::testing::make_simulation(shear_layer_deck(32, 8, bc));
    auto uneven = gs::testing::make_simulation(shear_layer_deck(32, 16, bc));
    gs::testing::run_to(one, 0.05);
    gs::testing::run_to(many, 0.05);
    gs::testing::run_to(uneven, 0.05);
    ASSERT_EQ(one.step(), many.step());
    const auto a = gs::take_snapshot(one), b = gs::take_snapshot(many), c = gs::take_snapshot(uneven);
    // Compare cell by cell through coordinates: block order differs.
    for (size_t f = 0; f < a.names.size(); ++f) {
      std::map<std::pair<long, long>, double> by_cell;
      for (size_t o = 0; o < a.values[f].size(); ++o)
        by_cell[{std::lround(gs::testing::snapshot_center(a, o, 0) * 64), std::lround(gs::testing::snapshot_center(a, o, 1) * 64)}] =
            a.values[f][o];
      double max_diff = 0;
      for (const auto* s : {&b, &c})
        for (size_t o = 0; o < s->values[f].size(); ++o) {
          const auto key = std::make_pair(std::lround(gs::testing::snapshot_center(*s, o, 0) * 64),
                                          std::lround(gs::testing::snapshot_center(*s, o, 1) * 64));
          max_diff = std::max(max_diff, std::fabs(by_cell.at(key) - s->values[f][o]));
        }
      EXPECT_EQ(max_diff, 0.0) << a.names[f] << " with " << bc << " walls";
    }
  }
}
