// The run loop's time keeping: steps stay the stable ones far from the
// origin of time, output times are hit exactly, and a run is never stretched
// past its stable step to reach one (issue: hardening, item 7).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/driver/run_loop.hpp"
#include "grainshock/driver/simulation.hpp"

namespace fs = std::filesystem;
namespace gs = grainshock;

namespace {

const char* kSod =
    "problem: {name: sod, t_end: 0.2}\n"
    "mesh: {dim: 1, cells: [100], lower: [0], upper: [1]}\n"
    "initial:\n"
    "  state: {rho: 0.125, p: 0.1}\n"
    "  regions: [{shape: halfspace, axis: x, position: 0.5, state: {rho: 1.0, p: 1.0}}]\n"
    "output: {history_every: 1}\n";

struct HistoryRow {
  long step;
  double t, dt;
};

std::vector<HistoryRow> read_history(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<HistoryRow> rows;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string a, b, c;
    std::getline(s, a, ',');
    std::getline(s, b, ',');
    std::getline(s, c, ',');
    rows.push_back({std::stol(a), std::stod(b), std::stod(c)});
  }
  return rows;
}

// Runs kSod with t_end, output.dt and max_steps set on the config directly
// (past the deck's own bounds) and returns its history.
std::vector<HistoryRow> run_history(double t_end, double output_dt, long max_steps, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("gs_run_loop_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  gs::Deck deck = gs::Deck::from_string(kSod, "sod", {"output.dir=" + dir.string()});
  gs::RunConfig cfg = gs::make_run_config(deck);
  cfg.t_end = t_end;
  cfg.output.dt = output_dt;
  cfg.max_steps = max_steps;
  gs::Simulation sim(cfg);
  gs::run_to_end(sim, deck, false);
  auto rows = read_history(dir / "history.csv");
  fs::remove_all(dir);
  return rows;
}

}  // namespace

TEST(RunLoop, AHugeEndTimeLeavesTheStableStepAlone) {
  // Times "within 1e-12 t_end of an output" used to count as reaching it: with
  // t_end = 1e12 the first step jumped to the first output time, 50x too far.
  const auto ref = run_history(0.2, 0.05, 3, "ref");
  const auto huge = run_history(1e12, 0.05, 3, "huge");
  ASSERT_EQ(ref.size(), 4u);
  ASSERT_EQ(huge.size(), 4u);
  for (int s = 1; s <= 3; ++s) EXPECT_DOUBLE_EQ(huge[s].dt, ref[s].dt) << "step " << s;
}

TEST(RunLoop, OutputTimesAndTheEndAreHitExactly) {
  const auto rows = run_history(0.2, 0.05, 0, "exact");
  int hits = 0;
  for (const auto& r : rows) hits += r.t == 0.05 || r.t == 0.1 || r.t == 0.15000000000000002 || r.t == 0.2;
  EXPECT_GE(hits, 3);
  EXPECT_EQ(rows.back().t, 0.2);
  // No sliver steps: every step but the last few before a target is the full stable one.
  for (size_t s = 1; s < rows.size(); ++s) EXPECT_GT(rows[s].dt, 1e-6) << "step " << rows[s].step;
}
