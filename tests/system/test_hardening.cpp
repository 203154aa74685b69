// The binary never exits 0 with wrong output, and never crashes, on input
// that used to do either (issue: hardening). Each case failed before its fix.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/binary_runs.hpp"

namespace fs = std::filesystem;
using grainshock::testing::BinaryResult;
using grainshock::testing::fresh_temp_dir;
using grainshock::testing::read_text_file;
using grainshock::testing::run_binary;
using grainshock::testing::write_text_file;

namespace {

const std::string kSod = std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/sod.yaml";

}  // namespace

TEST(Hardening, AFinalStepThatGoesNonPhysicalIsNeverWritten) {
  const auto dir = fresh_temp_dir("final");
  // p = 1e299 is admissible, but its energy flux overflows in the first step.
  const auto deck = write_text_file(dir, "overflow.yaml",
                               "problem: {name: overflow, t_end: 0.1, max_steps: 1}\n"
                               "mesh: {dim: 1, cells: [100], lower: [0], upper: [1]}\n"
                               "initial:\n"
                               "  state: {rho: 1, p: 1}\n"
                               "  regions: [{shape: halfspace, axis: x, position: 0.5, state: {rho: 1, p: 1e299}}]\n");
  const auto out = dir / "out";
  const BinaryResult r = run_binary(deck.string() + " output.dir=" + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("grainshock: error: non-physical state at step 1"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "overflow.00000.h5"));
  EXPECT_FALSE(fs::exists(out / "overflow.00001.h5")) << "the non-physical final state was written";
  const std::string csv = read_text_file(out / "history.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos) << csv;
  fs::remove_all(dir);
}

TEST(Hardening, AStalledRunStopsWithAMessageAndAValidLastSnapshot) {
  const auto dir = fresh_temp_dir("stall");
  const auto out = dir / "out";
  // 1e12 s at dt ~ 1e-3 s: 1e15 steps to go; stopped after the detector's patience.
  const BinaryResult r = run_binary(kSod + " mesh.cells=[40] mesh.block_cells=[20] problem.t_end=1e12 output.dt=0 output.dir=" +
                       out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("the run has stalled"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "sod.00001.h5")) << r.output;
  fs::remove_all(dir);
}

TEST(Hardening, ThreadCountsKokkosCannotHoldAreInputErrors) {
  for (const auto& [args, env] : {std::pair<std::string, std::string>{"--kokkos-threads=600", ""},
                                  {"--kokkos-threads=abc", ""},
                                  {"", "OMP_NUM_THREADS=1000"}}) {
    const BinaryResult r = run_binary(kSod + " --check " + args, env);
    EXPECT_EQ(r.code, 2) << args << env << ": " << r.output;
    EXPECT_NE(r.output.find("Kokkos' thread limit"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
}

TEST(Hardening, ADeckThatDoesNotFitInMemoryIsRefusedWithTheFigure) {
  // 1e10 cells: about 2 TB of fields.
  const std::string big = kSod + " mesh.dim=2 mesh.cells=[100000,100000] mesh.block_cells=[1000,1000] "
                                 "mesh.lower=[0,0] mesh.upper=[1,1]";
  for (const char* mode : {"--check", ""}) {
    const BinaryResult r = run_binary(big + " " + mode);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("mesh: the run needs about "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" TB of memory"), std::string::npos) << r.output;
  }
  const BinaryResult forced = run_binary(big + " --check --ignore-memory-limit");
  EXPECT_EQ(forced.code, 0) << forced.output.substr(0, 400);
  EXPECT_NE(forced.output.find("# memory: needs about"), std::string::npos);
}

TEST(Hardening, ADeckOver64kBIsStoredAsADataset) {
  const auto dir = fresh_temp_dir("bigdeck");
  std::string deck =
      "problem: {name: bigdeck, t_end: 0.01, max_steps: 1}\n"
      "mesh: {dim: 1, cells: [16], lower: [0], upper: [1]}\n"
      "initial:\n"
      "  state: {rho: 1, p: 1}\n"
      "  regions:\n";
  for (int r = 0; r < 700; ++r)
    deck += "    - {shape: halfspace, axis: x, side: below, position: 0.5, state: {rho: 1.5, p: 1.5}}\n";
  const auto path = write_text_file(dir, "big.yaml", deck);
  const BinaryResult r = run_binary(path.string() + " output.dir=" + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output.substr(0, 2000);
  hid_t file = H5Fopen((dir / "out" / "bigdeck.00001.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hid_t set = H5Dopen2(file, "deck", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  hid_t type = H5Dget_type(set);
  std::string stored(H5Tget_size(type), '\0');
  H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, stored.data());
  H5Tclose(type);
  H5Dclose(set);
  EXPECT_GT(stored.size(), 65536u);
  EXPECT_NE(stored.find("bigdeck"), std::string::npos);
  EXPECT_EQ(H5Aexists(file, "deck"), 0) << "an attribute cannot hold it";
  H5Fclose(file);
  fs::remove_all(dir);
}

TEST(Hardening, LeftoverTemporariesOfAKilledRunAreCleanedUp) {
  const auto dir = fresh_temp_dir("stale");
  const auto out = dir / "out";
  fs::create_directories(out);
  write_text_file(out, "sod.00007.h5.tmp", "torn");
  write_text_file(out, "sod.xdmf.tmp", "<Xdmf");
  const BinaryResult r = run_binary(kSod + " problem.max_steps=2 output.dir=" + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("removed 2 temporary file(s)"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  fs::remove_all(dir);
}
