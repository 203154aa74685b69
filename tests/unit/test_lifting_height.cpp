// The dust-lifting diagnostic (diagnostics/lifting_height.hpp) on a snapshot
// built by hand, so every height and the shock position are known exactly;
// and the deck's refusal where it cannot apply.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "grainshock/diagnostics/lifting_height.hpp"
#include "tests/support/deck_errors.hpp"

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
