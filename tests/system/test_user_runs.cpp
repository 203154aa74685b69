// What a user sees running the binary: the start-up banner, and reruns that
// never silently mix two runs' files (issue: users' side, items 5 and 6).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(GRAINSHOCK_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grainshock_user_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const std::string kSod = std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/sod.yaml";

}  // namespace

TEST(UserRuns, StartUpBannerSaysWhatRuns) {
  const auto dir = temp_dir("banner");
  const Result r = run(kSod + " problem.max_steps=2 output.dir=" + (dir / "out").string());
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
  const auto dir = temp_dir("rerun");
  const auto out = dir / "out";
  ASSERT_EQ(run(kSod + " output.dt=0.1 problem.t_end=0.2 output.dir=" + out.string()).code, 0);
  ASSERT_TRUE(fs::exists(out / "sod.00002.h5"));
  std::ofstream(out / "notes.txt") << "the user's own file";
  const Result again = run(kSod + " problem.max_steps=2 output.dir=" + out.string());
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("output.dir: '" + out.string() + "' holds the output of an earlier run"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "sod.00002.h5")) << "a refused run must not touch the earlier files";
  // --check says the same, so a deck that checks clean also runs.
  EXPECT_EQ(run(kSod + " --check output.dir=" + out.string()).code, 2);
  const Result over = run(kSod + " problem.max_steps=2 --overwrite output.dir=" + out.string());
  EXPECT_EQ(over.code, 0) << over.output;
  EXPECT_FALSE(fs::exists(out / "sod.00002.h5")) << "--overwrite clears the earlier run's snapshots";
  EXPECT_TRUE(fs::exists(out / "sod.00001.h5"));
  EXPECT_TRUE(fs::exists(out / "notes.txt")) << "files that are not grainshock's are kept";
  fs::remove_all(dir);
}

TEST(UserRuns, ATemplatedOutputDirIsUniquePerRun) {
  const auto dir = temp_dir("template");
  const std::string pattern = (dir / "{name}-{mesh.cells[0]}").string();
  const Result r = run(kSod + " problem.max_steps=1 'output.dir=" + pattern + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "sod-400" / "sod.00001.h5")) << r.output;
  fs::remove_all(dir);
}
