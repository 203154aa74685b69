// output.lifting as a user runs it: a shock over a two-bin layer in 2D
// writes NAME.lifting.NNNNN.csv beside each snapshot, one row per x column,
// with a shock that moves downstream between outputs and layer edges for
// both bins.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/support/binary_runs.hpp"

namespace fs = std::filesystem;
using namespace grainshock::testing;

TEST(LiftingOutput, ShockOverALayerWritesATablePerSnapshot) {
  const auto d = fresh_temp_dir("lifting");
  write_text_file(d, "deck.yaml",
                  "problem: {t_end: 2.0e-4}\n"
                  "mesh: {dim: 2, cells: [96, 16], block_cells: [32, 16], lower: [0.0, 0.0], upper: [0.6, 0.1]}\n"
                  "boundary: {x_lower: inflow, x_lower_inflow: {post_shock: true}, x_upper: outflow, y_lower: "
                  "reflecting, y_upper: reflecting}\n"
                  "granular:\n  bins:\n    - {name: coarse, diameter: 80.0e-6, density: 1300.0}\n"
                  "    - {name: fine, diameter: 10.0e-6, density: 1300.0}\n"
                  "initial:\n  state: {T: 300.0, p: 101325.0}\n  shock: {mach: 1.5, position: 0.05}\n"
                  "  regions:\n    - {shape: box, lower: [0.1, 0.0], upper: [0.6, 0.0125], state: {T: 300.0, "
                  "p: 101325.0, bins: [{alpha: 0.235}, {alpha: 0.235}]}}\n"
                  "output: {dir: out, dt: 1.0e-4, lifting: {layer_top: 0.0125}}\n");
  const auto r = run_binary("deck.yaml", "cd " + d.string() + " && OMP_NUM_THREADS=1");
  ASSERT_EQ(r.code, 0) << r.output;
  double last_shock = -1;
  for (int n = 0; n <= 2; ++n) {
    const fs::path f = d / "out" / ("run.lifting.0000" + std::to_string(n) + ".csv");
    ASSERT_TRUE(fs::exists(f)) << f;
    std::istringstream in(read_text_file(f));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "time,shock_x,x,distance_behind_shock,height_coarse,height_fine");
    int rows = 0, with_edges = 0;
    double shock = -1;
    while (std::getline(in, line)) {
      ++rows;
      std::vector<std::string> cells;
      std::stringstream ls(line);
      std::string c;
      while (std::getline(ls, c, ',')) cells.push_back(c);
      if (line.back() == ',') cells.push_back("");
      ASSERT_EQ(cells.size(), 6u) << line;
      shock = std::stod(cells[1]);
      if (!cells[4].empty() && !cells[5].empty()) ++with_edges;
    }
    EXPECT_EQ(rows, 96);
    EXPECT_GE(with_edges, 80);  // the layer spans x = 0.1 .. 0.6
    EXPECT_GT(shock, last_shock) << "the shock moves downstream";
    last_shock = shock;
  }
}
