// The dust-lifting diagnostic (diagnostics/lifting_height.hpp) on a snapshot
// built by hand, so every height and the shock position are known exactly;
// and the deck's refusal where it cannot apply.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "grainshock/diagnostics/lifting_height.hpp"
#include "grainshock/diagnostics/run_diagnostics.hpp"
#include "tests/support/deck_errors.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

// 2D, 2 x 2 blocks of 4 x 4 cells on [0, 1] x [0, 0.5] (dx 0.125, dy 0.0625).
gs::Snapshot channel() {
  gs::Snapshot s;
  s.time = 1e-3;
  s.grid.dim = 2;
  for (int d = 0; d < 2; ++d) s.grid.cells[d] = 4, s.grid.blocks[d] = 2;
  s.grid.lower[0] = 0, s.grid.upper[0] = 1, s.grid.lower[1] = 0, s.grid.upper[1] = 0.5;
  s.grid.dx[0] = 0.125, s.grid.dx[1] = 0.0625;
  s.grid.nblocks = 4;
  s.boxes = gs::root_boxes(s.grid);
  s.bins.n = 2;
  s.names = {"gas.p", "bin1.alpha", "bin2.alpha"};
  s.values.assign(3, std::vector<double>(64, 0.0));
  // Flat index of global cell (i, j): block (i/4, j/4), local (i%4, j%4).
  auto at = [](int i, int j) { return ((j / 4) * 2 + i / 4) * 16 + (j % 4) * 4 + i % 4; };
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      s.values[0][at(i, j)] = i <= 5 && j == 7 ? 1.2e5 : 1.0e5;  // shocked up to column 5, only at the top row
      if (j <= i) s.values[1][at(i, j)] = 1e-3;                      // bin1: edge at row i
      if (j <= 1) s.values[2][at(i, j)] = i == 3 ? 1e-6 : 0.2;       // bin2: rows 0-1, a gap at column 3
    }
  return s;
}

}  // namespace

TEST(LiftingHeight, EdgesAndShockOfAKnownField) {
  gs::LiftingSettings set;
  set.layer_top = 0.1;
  set.edge_alpha = 5e-5;
  set.ambient_pressure = 1e5;
  set.shock_fraction = 0.05;
  const auto p = gs::lifting_profile(channel(), set);
  ASSERT_TRUE(p.shock_found);
  EXPECT_DOUBLE_EQ(p.shock_x, 5.5 * 0.125);
  ASSERT_EQ(p.x.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(p.height[0][i], (i + 0.5) * 0.0625 - 0.1) << i;
    if (i == 3)
      EXPECT_EQ(p.height[1][i], -std::numeric_limits<double>::infinity());  // below the edge threshold
    else
      EXPECT_DOUBLE_EQ(p.height[1][i], 1.5 * 0.0625 - 0.1) << i;
  }
  const std::string csv = gs::lifting_csv_header({"coal", "rock"}) + gs::lifting_csv_rows(p);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,shock_x,x,distance_behind_shock,height_coal,height_rock");
  std::getline(in, line);  // column 0: 0.6875 m behind the shock
  EXPECT_EQ(line, "0.001,0.6875,0.0625,0.625,-0.06875,-0.00625");
  for (int i = 1; i <= 3; ++i) std::getline(in, line);
  EXPECT_EQ(line.substr(line.size() - 1), ",");  // column 3 has no rock edge
  // No shock: the distance stays empty.
  set.ambient_pressure = 2e5;
  const auto none = gs::lifting_profile(channel(), set);
  EXPECT_FALSE(none.shock_found);
  EXPECT_EQ(gs::lifting_csv_rows(none).substr(0, 8), "0.001,,0");
}

TEST(LiftingHeight, RefusedWithoutAChannelOfBins) {
  const std::string gas_only = std::string(gs::testing::kMinimalDeck1d) + "output: {lifting: {layer_top: 0.01}}\n";
  EXPECT_NE(gs::testing::deck_error(gas_only).find("output.lifting: needs a 2D or 3D mesh with particle bins"),
            std::string::npos)
      << gs::testing::deck_error(gas_only);
  const std::string no_top = std::string(gs::testing::kMinimalDeck1d) + "output: {lifting: {shock_fraction: 0.1}}\n";
  EXPECT_NE(gs::testing::deck_error(no_top).find("layer_top"), std::string::npos) << gs::testing::deck_error(no_top);
}

// tic_lifted from an initial state whose lifted masses are known exactly:
// above the layer top (y > 0.02) coal at alpha 0.01 over x < 0.3 and rock at
// alpha 0.005 over x >= 0.3; below it a dense layer of both (not lifted);
// an unmarked bin above the top that must not count.
TEST(LiftingHeight, IncombustibleContentOfTheLiftedDust) {
  const std::string deck =
      "problem: {t_end: 1.0}\n"
      "mesh: {dim: 2, cells: [12, 8], block_cells: [6, 4], lower: [0.0, 0.0], upper: [0.6, 0.04]}\n"
      "granular:\n  bins:\n"
      "    - {name: coal, diameter: 3.0e-5, density: 1300.0, kind: coal}\n"
      "    - {name: rock, diameter: 1.5e-5, density: 2680.0, kind: rock}\n"
      "    - {name: other, diameter: 1.0e-5, density: 1000.0}\n"
      "initial:\n  state: {T: 300.0, p: 1.0e5}\n  regions:\n"
      "    - {shape: box, lower: [0.0, 0.0], upper: [0.6, 0.02], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.2}, "
      "{alpha: 0.2}, {alpha: 0.0}]}}\n"
      "    - {shape: box, lower: [0.0, 0.02], upper: [0.3, 0.04], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.01}, "
      "{alpha: 0.0}, {alpha: 0.02}]}}\n"
      "    - {shape: box, lower: [0.3, 0.02], upper: [0.6, 0.04], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.0}, "
      "{alpha: 0.005}, {alpha: 0.02}]}}\n"
      "output: {lifting: {layer_top: 0.02}}\n";
  auto sim = gs::testing::make_simulation(deck);
  const auto row = gs::history_row(sim, 5e-5);
  auto value = [&](const std::string& n) {
    for (size_t c = 0; c < row.names.size(); ++c)
      if (row.names[c] == n) return row.values[c];
    ADD_FAILURE() << "no column " << n;
    return 0.0;
  };
  const double area = 0.3 * 0.02;  // per unit depth
  const double coal = 0.01 * 1300 * area, rock = 0.005 * 2680 * area;
  EXPECT_NEAR(value("bin1.lifted_mass"), coal, 1e-12 * coal);
  EXPECT_NEAR(value("bin2.lifted_mass"), rock, 1e-12 * rock);
  EXPECT_NEAR(value("bin3.lifted_mass"), 0.02 * 1000 * 0.6 * 0.02, 1e-12);
  EXPECT_NEAR(value("tic_lifted"), rock / (rock + coal), 1e-13);
  // Without marks there is no tic_lifted column.
  std::string unmarked = deck;
  for (const char* k : {", kind: coal", ", kind: rock"}) unmarked.erase(unmarked.find(k), std::string(k).size());
  auto plain = gs::testing::make_simulation(unmarked);
  const auto r2 = gs::history_row(plain, 5e-5);
  EXPECT_EQ(std::count(r2.names.begin(), r2.names.end(), "tic_lifted"), 0);
}
