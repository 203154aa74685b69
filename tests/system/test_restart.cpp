// Checkpoint and restart, as a user runs them: the binary stopped in each
// way a run can stop (its own t_end, problem.wall_time, SIGTERM, kill -9 in
// the middle of a checkpoint write) and continued with --restart must write
// the same files, byte for byte, as a run that never stopped. Two runs
// share a deck text by running in different working directories with the
// same relative output.dir; the keys the tests override are in the deck, so
// that overriding them keeps the resolved deck (stored in every file) in the
// same key order.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/binary_runs.hpp"

namespace fs = std::filesystem;
using grainshock::testing::BinaryResult;
using grainshock::testing::fresh_temp_dir;
using grainshock::testing::read_text_file;
using grainshock::testing::write_text_file;

namespace {

// A Mach 1.5 shock into air laden with two bins (drag, heat, PTE all on).
const std::string kDeck =
    "problem: {name: run, t_end: 2.0e-4, wall_time: 0}\n"
    "mesh: {dim: 1, cells: [800], block_cells: [100], lower: [0.0], upper: [0.5]}\n"
    "boundary: {x_lower: inflow, x_lower_inflow: {post_shock: true}, x_upper: outflow}\n"
    "granular:\n"
    "  bins: [{diameter: 10.0e-6, density: 2500.0}, {diameter: 40.0e-6, density: 1300.0}]\n"
    "initial:\n"
    "  state: {T: 300.0, p: 1.0e5}\n"
    "  shock: {mach: 1.5, position: 0.05}\n"
    "  regions:\n"
    "    - {shape: box, lower: [0.1], upper: [0.3], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 1.0e-3}, {alpha: "
    "2.0e-3}]}}\n"
    "output: {dir: out, dt: 5.0e-5, history_every: 7, checkpoint_dt: 0, checkpoint_every: 0}\n";

// Runs the binary in `dir` (its working directory).
BinaryResult run_in(const fs::path& dir, const std::string& args, const std::string& prefix = "") {
  return grainshock::testing::run_binary(args, "cd " + dir.string() + " && " + prefix);
}

// The reference: the same deck run without a stop, once per test binary.
const fs::path& reference_run() {
  static const fs::path dir = [] {
    const auto d = fresh_temp_dir("restart_reference");
    write_text_file(d, "deck.yaml", kDeck);
    const auto r = run_in(d, "deck.yaml");
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

// Starts the binary in `dir` in the background, waits until `file` (under
// dir) exists, waits `delay` seconds more, sends `signal`, and returns the
// run's exit code (128 + signal when it was killed by it).
BinaryResult signal_when(const fs::path& dir, const std::string& args, const std::string& file, double delay,
                         const char* signal) {
  const std::string script = "cd " + dir.string() + " && { " + std::string(GRAINSHOCK_BINARY) + " " + args +
                             " > run.log 2>&1 & pid=$!; n=0; while [ ! -e " + file +
                             " ] && [ $n -lt 3000 ] && kill -0 $pid 2>/dev/null; do sleep 0.01; n=$((n+1)); done; "
                             "sleep " + std::to_string(delay) + "; kill -" + signal +
                             " $pid 2>/dev/null; wait $pid; echo \"exit $?\"; cat run.log; }";
  FILE* pipe = popen(("bash -c '" + script + "' 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  pclose(pipe);
  const size_t at = out.find("exit ");
  return {at == std::string::npos ? -1 : std::stoi(out.substr(at + 5)), out};
}

// The files of the reference's output that a continued run must repeat byte
// for byte: history, index, and the snapshots written after the restart
// (earlier ones hold the first run's deck, e.g. its problem.wall_time).
void expect_same_outputs(const fs::path& run_dir, const std::vector<std::string>& snapshots = {"run.00004.h5"}) {
  const fs::path ref = reference_run() / "out", got = run_dir / "out";
  std::vector<std::string> files = {"history.csv", "run.xdmf"};
  files.insert(files.end(), snapshots.begin(), snapshots.end());
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(got / f)) << f;
    EXPECT_TRUE(read_text_file(ref / f) == read_text_file(got / f)) << f << " differs from the uninterrupted run";
  }
}

}  // namespace

// Run to T/2 (an output time) with checkpoints, restart with t_end = T.
TEST(Restart, StoppedAtHalfTimeAndContinuedGivesTheSameFiles) {
  const auto d = fresh_temp_dir("restart_half");
  write_text_file(d, "deck.yaml", kDeck);
  const auto first = run_in(d, "deck.yaml problem.t_end=1.0e-4 output.checkpoint_dt=5.0e-5");
  ASSERT_EQ(first.code, 0) << first.output;
  ASSERT_TRUE(fs::exists(d / "out" / "run.checkpoint"));
  const auto second = run_in(d, "--restart out/run.checkpoint problem.t_end=2.0e-4 output.checkpoint_dt=0");
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("continuing from out/run.checkpoint"), std::string::npos) << second.output;
  expect_same_outputs(d, {"run.00003.h5", "run.00004.h5"});
}

// problem.wall_time stops the run cleanly with a checkpoint and says how to
// go on; going on finishes the run as if it had never stopped. The limit is
// a quarter of the whole run's 0.12 s on one thread of this VM (0.05 s, a
// sixth of the run when it took 0.3 s, left too little margin once Kokkos
// ran one thread without a parallel region per launch).
TEST(Restart, WallTimeStopsWithACheckpointAndTheRunGoesOn) {
  const auto d = fresh_temp_dir("restart_wall");
  write_text_file(d, "deck.yaml", kDeck);
  const auto first = run_in(d, "deck.yaml problem.wall_time=0.03");
  ASSERT_EQ(first.code, 0) << first.output;
  ASSERT_NE(first.output.find("stopped at problem.wall_time"), std::string::npos) << first.output;
  ASSERT_NE(first.output.find("--restart out/run.checkpoint"), std::string::npos) << first.output;
  const auto second = run_in(d, "--restart out/run.checkpoint problem.wall_time=0");
  ASSERT_EQ(second.code, 0) << second.output;
  expect_same_outputs(d);
}

// SIGTERM (sent as soon as the second snapshot exists, three quarters of
// the run before its end: the whole run takes 0.12 s on one thread of this
// VM, and a 0.05 s delay had let it finish first): a checkpoint and a last
// snapshot, exit 143, where both are named.
TEST(Restart, SigtermWritesACheckpointAndTheRunGoesOn) {
  const auto d = fresh_temp_dir("restart_term");
  write_text_file(d, "deck.yaml", kDeck);
  const auto first = signal_when(d, "deck.yaml", "out/run.00001.h5", 0.0, "TERM");
  ASSERT_EQ(first.code, 143) << first.output;
  ASSERT_NE(first.output.find("the checkpoint is out/run.checkpoint"), std::string::npos) << first.output;
  const auto second = run_in(d, "--restart out/run.checkpoint");
  ASSERT_EQ(second.code, 0) << second.output;
  expect_same_outputs(d);
}

// kill -9 at a random moment after the first checkpoint of a run that
// checkpoints every step, so the kill most likely lands inside a checkpoint
// write: the checkpoint on disk is the last complete one, and the run
// continues from it unchanged.
TEST(Restart, KillDuringACheckpointWriteLeavesTheLastCompleteOne) {
  std::random_device seed;
  std::mt19937 rng(seed());
  for (int attempt = 0; attempt < 2; ++attempt) {
    const double after = 0.2 * std::uniform_real_distribution<double>()(rng);
    const auto d = fresh_temp_dir("restart_kill" + std::to_string(attempt));
    write_text_file(d, "deck.yaml", kDeck);
    const auto first = signal_when(d, "deck.yaml output.checkpoint_every=1", "out/run.checkpoint", after, "KILL");
    ASSERT_EQ(first.code, 137) << "killed " << after << " s after the first checkpoint: " << first.output;
    const auto second = run_in(d, "--restart out/run.checkpoint output.checkpoint_every=0");
    ASSERT_EQ(second.code, 0) << "killed " << after << " s after the first checkpoint: " << second.output;
    expect_same_outputs(d);
  }
}

// What --restart refuses, each with the file and the reason, exit code 2.
TEST(Restart, RefusesMissingDamagedForeignAndMeshChangingRestarts) {
  const auto d = fresh_temp_dir("restart_refuse");
  write_text_file(d, "deck.yaml", kDeck);
  ASSERT_EQ(run_in(d, "deck.yaml problem.t_end=2.0e-5 output.checkpoint_every=5").code, 0);
  const auto missing = run_in(d, "--restart out/none.h5");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("out/none.h5: no such checkpoint file"), std::string::npos) << missing.output;
  // Truncated: the first half of a real checkpoint.
  const std::string whole = read_text_file(d / "out" / "run.checkpoint");
  write_text_file(d, "half.h5", whole.substr(0, whole.size() / 2));
  const auto truncated = run_in(d, "--restart half.h5");
  EXPECT_EQ(truncated.code, 2);
  EXPECT_NE(truncated.output.find("half.h5: not a readable HDF5 file"), std::string::npos) << truncated.output;
  // A snapshot is not a checkpoint.
  const auto snapshot = run_in(d, "--restart out/run.00000.h5");
  EXPECT_EQ(snapshot.code, 2);
  EXPECT_NE(snapshot.output.find("no attribute 'format'"), std::string::npos) << snapshot.output;
  // The mesh and the bins are the checkpoint's.
  const auto mesh = run_in(d, "--restart out/run.checkpoint mesh.cells=[400]");
  EXPECT_EQ(mesh.code, 2);
  EXPECT_NE(mesh.output.find("mesh: a restart cannot change the mesh or the bins"), std::string::npos) << mesh.output;
  const auto bins = run_in(d, "--restart out/run.checkpoint granular.bins[0].diameter=2e-5");
  EXPECT_EQ(bins.code, 2);
  EXPECT_NE(bins.output.find("granular.bins: a restart cannot change"), std::string::npos) << bins.output;
  // A deck and --restart together.
  const auto both = run_in(d, "deck.yaml --restart out/run.checkpoint");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.output.find("give a deck or --restart CHECKPOINT, not both"), std::string::npos) << both.output;
}

// An adaptive mesh (mesh.adapt) changes its tree as the shock and the cloud
// move; a restart must go on from the checkpoint's tree, not rebuild one
// from the deck, and give the same files as the uninterrupted run.
TEST(Restart, AdaptiveMeshContinuesOnItsTree) {
  std::string deck = kDeck;
  const std::string mesh = "mesh: {dim: 1, cells: [800], block_cells: [100], lower: [0.0], upper: [0.5]}\n";
  deck.replace(deck.find(mesh), mesh.size(),
               "mesh: {dim: 1, cells: [100], block_cells: [10], lower: [0.0], upper: [0.5], max_level: 2,\n"
               "       adapt: {every: 3, criteria: [{field: gas.rho, method: loehner, refine: 0.3, derefine: 0.1},\n"
               "                                    {field: solid.alpha_total, method: gradient, refine: 1e-4}]}}\n");
  const auto ref = fresh_temp_dir("restart_amr_reference");
  write_text_file(ref, "deck.yaml", deck);
  const auto whole = run_in(ref, "deck.yaml");
  ASSERT_EQ(whole.code, 0) << whole.output;
  // The tree really changed during the run: mesh.blocks takes several values.
  std::istringstream history(read_text_file(ref / "out" / "history.csv"));
  std::string line, cell;
  std::getline(history, line);
  int column = 0, found = -1;
  for (std::istringstream header(line); std::getline(header, cell, ','); ++column)
    if (cell == "mesh.blocks") found = column;
  ASSERT_GE(found, 0);
  std::set<std::string> block_counts;
  while (std::getline(history, line)) {
    std::istringstream row(line);
    for (int c = 0; c <= found; ++c) std::getline(row, cell, ',');
    block_counts.insert(cell);
  }
  EXPECT_GT(block_counts.size(), 2u);
  const auto d = fresh_temp_dir("restart_amr");
  write_text_file(d, "deck.yaml", deck);
  const auto first = run_in(d, "deck.yaml problem.t_end=1.0e-4 output.checkpoint_dt=5.0e-5");
  ASSERT_EQ(first.code, 0) << first.output;
  const auto second = run_in(d, "--restart out/run.checkpoint problem.t_end=2.0e-4 output.checkpoint_dt=0");
  ASSERT_EQ(second.code, 0) << second.output;
  for (const std::string f : {"history.csv", "run.xdmf", "run.00003.h5", "run.00004.h5"})
    EXPECT_TRUE(read_text_file(ref / "out" / f) == read_text_file(d / "out" / f)) << f << " differs";
}

// Several gases with dust: the partial densities and alpha_g/(gamma-1) are
// part of the checkpoint, so a run stopped half way and continued writes
// the uninterrupted run's files.
TEST(Restart, TwoGasRunContinuesAsIfUninterrupted) {
  const std::string deck =
      "problem: {name: run, t_end: 2.0e-4}\n"
      "mesh: {dim: 1, cells: [400], block_cells: [50], lower: [0.0], upper: [1.0]}\n"
      "boundary: {x_lower: reflecting, x_upper: reflecting}\n"
      "gas:\n"
      "  species: [{name: N2, gamma: 1.4, molecular_weight: 0.0280134}, {name: He, gamma: 1.6667, "
      "molecular_weight: 0.0040026}]\n"
      "  default_species: N2\n"
      "granular: {bins: [{diameter: 10.0e-6, density: 2500.0}]}\n"
      "initial:\n"
      "  state: {T: 300.0, p: 101325.0, bins: [{alpha: 4.555e-4}]}\n"
      "  regions: [{shape: halfspace, axis: x, side: below, position: 0.5, state: {T: 300.0, p: 1013250.0, "
      "mass_fractions: {He: 1.0}}}]\n"
      "output: {dir: out, dt: 1.0e-4, history_every: 5, checkpoint_dt: 0}\n";
  const auto whole = fresh_temp_dir("restart_two_gas_whole"), split = fresh_temp_dir("restart_two_gas_split");
  write_text_file(whole, "deck.yaml", deck);
  write_text_file(split, "deck.yaml", deck);
  ASSERT_EQ(run_in(whole, "deck.yaml").code, 0);
  const auto first = run_in(split, "deck.yaml problem.t_end=1.0e-4 output.checkpoint_dt=1.0e-4");
  ASSERT_EQ(first.code, 0) << first.output;
  const auto second = run_in(split, "--restart out/run.checkpoint problem.t_end=2.0e-4 output.checkpoint_dt=0");
  ASSERT_EQ(second.code, 0) << second.output;
  for (const char* f : {"history.csv", "run.00002.h5"})
    EXPECT_TRUE(read_text_file(whole / "out" / f) == read_text_file(split / "out" / f)) << f << " differs";
}
