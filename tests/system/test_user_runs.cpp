// What a user sees running the binary: the start-up banner, and reruns that
// never silently mix two runs' files (issue: users' side, items 5 and 6).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/binary_runs.hpp"

namespace fs = std::filesystem;
using grainshock::testing::BinaryResult;
using grainshock::testing::fresh_temp_dir;
using grainshock::testing::read_text_file;
using grainshock::testing::run_binary;

namespace {

const std::string kSod = std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/sod.yaml";

}  // namespace

TEST(UserRuns, StartUpBannerSaysWhatRuns) {
  const auto dir = fresh_temp_dir("banner");
  const BinaryResult r = run_binary(kSod + " problem.max_steps=2 output.dir=" + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line : {"grainshock 0.", "  deck     ", "problem.max_steps=2", "  backend  Kokkos ",
                           " thread(s)", "  mesh     1D, 400 cells in 8 blocks of 50", "  physics  gas only",
                           "  output   "})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  // The last progress line shows the last step's dt, not 0.
  EXPECT_EQ(r.output.find("dt 0.000e+00"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(UserRuns, ARerunIntoAnEarlierRunsDirectoryIsRefusedUnlessOverwritten) {
  const auto dir = fresh_temp_dir("rerun");
  const auto out = dir / "out";
  ASSERT_EQ(run_binary(kSod + " output.dt=0.1 problem.t_end=0.2 output.dir=" + out.string()).code, 0);
  ASSERT_TRUE(fs::exists(out / "sod.00002.h5"));
  std::ofstream(out / "notes.txt") << "the user's own file";
  const BinaryResult again = run_binary(kSod + " problem.max_steps=2 output.dir=" + out.string());
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("output.dir: '" + out.string() + "' holds the output of an earlier run"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "sod.00002.h5")) << "a refused run must not touch the earlier files";
  // --check says the same, so a deck that checks clean also runs.
  EXPECT_EQ(run_binary(kSod + " --check output.dir=" + out.string()).code, 2);
  const BinaryResult over = run_binary(kSod + " problem.max_steps=2 --overwrite output.dir=" + out.string());
  EXPECT_EQ(over.code, 0) << over.output;
  EXPECT_FALSE(fs::exists(out / "sod.00002.h5")) << "--overwrite clears the earlier run's snapshots";
  EXPECT_TRUE(fs::exists(out / "sod.00001.h5"));
  EXPECT_TRUE(fs::exists(out / "notes.txt")) << "files that are not grainshock's are kept";
  fs::remove_all(dir);
}

TEST(UserRuns, ATemplatedOutputDirIsUniquePerRun) {
  const auto dir = fresh_temp_dir("template");
  const std::string pattern = (dir / "{name}-{mesh.cells[0]}").string();
  const BinaryResult r = run_binary(kSod + " problem.max_steps=1 'output.dir=" + pattern + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "sod-400" / "sod.00001.h5")) << r.output;
  fs::remove_all(dir);
}

namespace {

// Every dataset in an HDF5 file, with whether it has non-missing units and
// description attributes.
herr_t collect_dataset(hid_t obj, const char* name, const H5O_info_t* info, void* out) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  auto& found = *static_cast<std::vector<std::pair<std::string, bool>>*>(out);
  const bool described = H5Aexists_by_name(obj, name, "units", H5P_DEFAULT) > 0 &&
                         H5Aexists_by_name(obj, name, "description", H5P_DEFAULT) > 0;
  found.emplace_back(name, described);
  return 0;
}

// Runs inputs/DECK (2 steps, 200 cells) into `out`; the datasets of its
// second snapshot NAME.00001.h5 (empty, with a test failure, if the run or
// the file fails).
std::vector<std::pair<std::string, bool>> short_run_datasets(const std::string& deck, const std::string& name,
                                                             const fs::path& out) {
  std::vector<std::pair<std::string, bool>> datasets;
  const BinaryResult r = run_binary(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/" + deck +
                                    " problem.max_steps=2 mesh.cells=[200] mesh.block_cells=[50] output.dir=" +
                                    out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  hid_t file = H5Fopen((out / (name + ".00001.h5")).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0);
  if (file < 0) return datasets;
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &datasets);
  H5Fclose(file);
  return datasets;
}

}  // namespace

TEST(UserRuns, OutputIsSelfDescribingAndTheReadmeListsEveryField) {
  const auto dir = fresh_temp_dir("described");
  const auto out = dir / "out";
  const auto datasets = short_run_datasets("shock_cloud_1d_case1.yaml", "shock_cloud_1d_case1", out);
  ASSERT_FALSE(datasets.empty());
  const std::string readme = read_text_file(std::string(GRAINSHOCK_SOURCE_DIR) + "/README.md");
  size_t fields = 0;
  for (const auto& [name, described] : datasets) {
    EXPECT_TRUE(described) << name << " lacks units or description";
    if (name.rfind("fields/", 0) != 0) continue;
    ++fields;
    // README names bin fields as binN.<x>.
    std::string shown = name.substr(7);
    if (shown.rfind("bin", 0) == 0) shown = "binN" + shown.substr(shown.find('.'));
    EXPECT_NE(readme.find("`" + shown + "`"), std::string::npos) << "README's field table lacks " << shown;
  }
  EXPECT_EQ(fields, 17u);
  for (const char* group : {"bins/names", "bins/diameter", "bins/density", "deck", "blocks/level"})
    EXPECT_NE(std::find_if(datasets.begin(), datasets.end(), [&](const auto& d) { return d.first == group; }),
              datasets.end())
        << group;
  // history.columns.csv describes every history.csv column, and the README lists them.
  std::string header = read_text_file(out / "history.csv");
  header = header.substr(0, header.find('\n'));
  const std::string columns = read_text_file(out / "history.columns.csv");
  std::stringstream names(header);
  for (std::string c; std::getline(names, c, ',');) {
    EXPECT_NE(columns.find("\n" + c + ","), std::string::npos) << c;
    std::string shown = c.rfind("bin", 0) == 0 ? "binN" + c.substr(c.find('.')) : c;
    EXPECT_NE(readme.find("`" + shown + "`"), std::string::npos) << "README's history table lacks " << shown;
  }
  fs::remove_all(dir);
}

// Several gases: the species fields and history columns are described in
// the files and listed in the README (as gas.Y_NAME, gas.mass_NAME).
TEST(UserRuns, TwoGasOutputIsSelfDescribingAndInTheReadme) {
  const auto dir = fresh_temp_dir("described_two_gas");
  const auto out = dir / "out";
  const auto datasets = short_run_datasets("he_n2_dusty_tube.yaml", "he_n2_dusty_tube", out);
  ASSERT_FALSE(datasets.empty());
  const std::string readme = read_text_file(std::string(GRAINSHOCK_SOURCE_DIR) + "/README.md");
  std::set<std::string> species_fields;
  for (const auto& [name, described] : datasets) {
    EXPECT_TRUE(described) << name << " lacks units or description";
    if (name.rfind("fields/gas.Y_", 0) == 0 || name == "fields/gas.gamma") species_fields.insert(name);
  }
  EXPECT_EQ(species_fields, (std::set<std::string>{"fields/gas.Y_He", "fields/gas.Y_N2", "fields/gas.gamma"}));
  for (const char* shown : {"`gas.Y_NAME`", "`gas.gamma`", "`gas.mass_NAME`"})
    EXPECT_NE(readme.find(shown), std::string::npos) << "README lacks " << shown;
  const std::string columns = read_text_file(out / "history.columns.csv");
  for (const char* c : {"\ngas.mass_N2,", "\ngas.mass_He,"}) EXPECT_NE(columns.find(c), std::string::npos) << c;
  fs::remove_all(dir);
}
