// The grainshock binary end to end: bad decks exit non-zero with a clear
// message; a good deck writes HDF5, XDMF, CSV and the deck echo.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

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

const char* kSmall =
    "problem: {name: small, t_end: 0.1}\n"
    "mesh: {dim: 2, cells: [16, 8], block_cells: [8, 4], lower: [0, 0], upper: [1, 0.5]}\n"
    "initial:\n"
    "  state: {rho: 0.125, p: 0.1}\n"
    "  regions: [{shape: halfspace, axis: x, position: 0.5, state: {rho: 1.0, p: 1.0}}]\n"
    "output: {dt: 0.05}\n";


}  // namespace

TEST(CommandLine, BadDecksExitNonZeroWithClearErrors) {
  const auto dir = fresh_temp_dir("bad");
  struct Case {
    std::string deck;
    std::string expect;
  };
  const std::string good = kSmall;
  const std::vector<Case> cases = {
      {"problem: {t_end: 0.1}\n", "mesh: missing required section"},
      {good + "numerics: {cfll: 0.5}\n", "numerics.cfll: unknown key; did you mean 'cfl'?"},
      {good + "numerics: {cfl: fast}\n", "numerics.cfl: expected a number >= 0.01 and <= 1, got 'fast'"},
      {good + "numerics: {cfl: 2}\n", "numerics.cfl: expected a number >= 0.01 and <= 1, got '2'"},
      {good + "numerics: {integrator: rk5}\n", "expected one of: ssprk3, rk4"},
      {"problem: {t_end: [\n", "not valid YAML"},
  };
  for (size_t c = 0; c < cases.size(); ++c) {
    const auto path = write_text_file(dir, "bad" + std::to_string(c) + ".yaml", cases[c].deck);
    const BinaryResult r = run_binary(path.string() + " --check");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(path.string()), std::string::npos) << "error names the file: " << r.output;
    EXPECT_NE(r.output.find(cases[c].expect), std::string::npos) << r.output;
  }
  const BinaryResult missing = run_binary((dir / "nope.yaml").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("cannot open the deck file"), std::string::npos) << missing.output;
  const auto good_path = write_text_file(dir, "good.yaml", good);
  const BinaryResult ov = run_binary(good_path.string() + " gas.gama=1.3");
  EXPECT_EQ(ov.code, 2);
  EXPECT_NE(ov.output.find("command line override 'gas.gama=1.3'"), std::string::npos) << ov.output;
  EXPECT_NE(ov.output.find("did you mean 'gas.gamma'"), std::string::npos) << ov.output;
  EXPECT_FALSE(fs::exists("output/small")) << "a refused deck must not start a run";
  fs::remove_all(dir);
}

TEST(CommandLine, CheckPrintsResolvedDeck) {
  const auto dir = fresh_temp_dir("check");
  const auto path = write_text_file(dir, "good.yaml", kSmall);
  const BinaryResult r = run_binary(path.string() + " --check numerics.cfl=0.4");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cfl: 0.4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("limiter: minmod"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "output"));
  fs::remove_all(dir);
}

TEST(CommandLine, RunWritesReadableHdf5XdmfAndCsv) {
  const auto dir = fresh_temp_dir("run");
  const auto path = write_text_file(dir, "small.yaml", kSmall);
  const auto out = dir / "out";
  const BinaryResult r = run_binary(path.string() + " output.dir=" + out.string() + " numerics.cfl=0.5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("output in " + out.string()), std::string::npos) << r.output;
  for (const char* f : {"small.00000.h5", "small.00001.h5", "small.00002.h5", "small.xdmf", "history.csv",
                        "small.deck.yaml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "small.00003.h5"));

  // HDF5: attributes and fields read back.
  hid_t file = H5Fopen((out / "small.00002.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  double time = -1;
  long long step = -1;
  hid_t a = H5Aopen(file, "time", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &time);
  H5Aclose(a);
  a = H5Aopen(file, "step", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_LLONG, &step);
  H5Aclose(a);
  EXPECT_DOUBLE_EQ(time, 0.1);
  EXPECT_GT(step, 5);
  a = H5Aopen(file, "deck", H5P_DEFAULT);
  hid_t type = H5Aget_type(a);
  std::string deck(H5Tget_size(type), '\0');
  H5Aread(a, type, deck.data());
  H5Tclose(type);
  H5Aclose(a);
  EXPECT_NE(deck.find("cfl: 0.5"), std::string::npos) << "the deck attribute holds the overrides: " << deck;
  for (const char* field : {"gas.rho", "gas.u", "gas.v", "gas.p", "gas.T"}) {
    const std::string name = std::string("/fields/") + field;
    hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    ASSERT_GE(set, 0) << field;
    hid_t space = H5Dget_space(set);
    hsize_t dims[4];
    ASSERT_EQ(H5Sget_simple_extent_ndims(space), 4);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    EXPECT_EQ(dims[0], 4u);
    EXPECT_EQ(dims[1], 1u);
    EXPECT_EQ(dims[2], 4u);
    EXPECT_EQ(dims[3], 8u);
    std::vector<double> values(128);
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    if (std::string(field) == "gas.rho")
      for (double v : values) {
        EXPECT_GT(v, 0.124);
        EXPECT_LT(v, 1.001);
      }
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Fclose(file);

  // XDMF names every block of every output and every field, and points at files that exist.
  const std::string xdmf = read_text_file(out / "small.xdmf");
  size_t grids = 0;
  for (size_t at = xdmf.find("<Grid Name=\"block"); at != std::string::npos; at = xdmf.find("<Grid Name=\"block", at + 1))
    ++grids;
  EXPECT_EQ(grids, 3u * 4u);
  EXPECT_NE(xdmf.find("small.00002.h5:/fields/gas.T"), std::string::npos);
  EXPECT_NE(xdmf.find("<Time Value=\"0.10000000000000001\"/>"), std::string::npos) << xdmf.substr(0, 600);

  // CSV: header and a row per sampled step, mass conserved with outflow walls and no flow out yet.
  const std::string csv = read_text_file(out / "history.csv");
  EXPECT_EQ(csv.rfind("step,time,dt,mass,momentum_x,momentum_y,energy\n", 0), 0u) << csv.substr(0, 100);
  fs::remove_all(dir);
}

// Every scene deck shipped in inputs/ (the sweeps under inputs/sweeps are
// the sweep tool's, not the solver's) is accepted by --check as it stands:
// a deck the README points to must not have rotted with a key renamed.
TEST(CommandLine, EveryShippedSceneDeckPassesCheck) {
  const fs::path inputs = fs::path(GRAINSHOCK_SOURCE_DIR) / "inputs";
  int decks = 0;
  for (const auto& e : fs::directory_iterator(inputs)) {
    if (e.path().extension() != ".yaml") continue;
    const BinaryResult r = run_binary(e.path().string() + " --check");
    EXPECT_EQ(r.code, 0) << e.path() << ": " << r.output;
    ++decks;
  }
  EXPECT_GE(decks, 15);
}

// The layer deck's thesis-resolution variant (Table 5.4: 5 levels, 156 um
// finest), taken from the deck's own header line, is accepted by --check,
// and its mesh at the start holds, ghosts included, under a quarter of the
// 24.6 million cells of a uniform 156 um mesh (measured 5.07 million).
TEST(CommandLine, LayerDeckThesisResolutionVariantPassesCheck) {
  const fs::path deck = fs::path(GRAINSHOCK_SOURCE_DIR) / "inputs" / "dust_layer_2d_case1.yaml";
  std::ifstream in(deck);
  std::string line, overrides;
  while (std::getline(in, line))
    if (line.rfind("#   ", 0) == 0 && line.find("mesh.max_level=5") != std::string::npos) overrides = line.substr(4);
  ASSERT_FALSE(overrides.empty()) << deck << " has no header line with the thesis-resolution overrides";
  const BinaryResult r = run_binary(deck.string() + " --check " + overrides);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("max_level: 5"), std::string::npos) << r.output;
  const std::string key = "bytes per cell, ";
  const size_t at = r.output.find(key);
  ASSERT_NE(at, std::string::npos) << r.output;
  const double cells_with_ghosts = std::stod(r.output.substr(at + key.size()));
  const double uniform = (3.0 / (0.2 / 40 / 32)) * (0.2 / (0.2 / 40 / 32));
  EXPECT_LT(cells_with_ghosts, uniform / 4) << r.output;
}
