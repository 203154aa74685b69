// Output files under a file-size limit (the same EFBIG path as a full disk):
// earlier files stay whole, no temporary is left, the message says why and
// how much was needed, and history rows are never cut (issue: hardening).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grainshock/core/error.hpp"
#include "grainshock/io/durable_file.hpp"

namespace fs = std::filesystem;
namespace gs = grainshock;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gs_durable_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sets RLIMIT_FSIZE for the test's lifetime (SIGXFSZ ignored, as the binary does).
struct FileSizeLimit {
  rlimit saved{};
  void (*saved_handler)(int);
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved);
    saved_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = saved;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, saved_handler);
  }
};

}  // namespace

TEST(DurableFile, WritesWholeFilesAndReplacesAtomically) {
  const fs::path dir = fresh_dir("ok");
  gs::write_file_durably((dir / "a.txt").string(), std::string("first"), "test file");
  gs::write_file_durably((dir / "a.txt").string(), std::string("second"), "test file");
  EXPECT_EQ(read_text(dir / "a.txt"), "second");
  EXPECT_FALSE(fs::exists(dir / "a.txt.tmp"));
  fs::remove_all(dir);
}

TEST(DurableFile, AFailedWriteKeepsTheEarlierFileAndNamesTheSpaceNeeded) {
  const fs::path dir = fresh_dir("limit");
  const fs::path file = dir / "snap.h5";
  gs::write_file_durably(file.string(), std::string(1000, 'a'), "snapshot");
  std::string message;
  {
    FileSizeLimit limit(4096);
    try {
      gs::write_file_durably(file.string(), std::string(100000, 'b'), "snapshot");
    } catch (const gs::RunError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("cannot write the snapshot " + file.string()), std::string::npos) << message;
  EXPECT_NE(message.find("needs 100.0 kB"), std::string::npos) << message;
  EXPECT_NE(message.find("file-size limit"), std::string::npos) << message;
  EXPECT_EQ(read_text(file), std::string(1000, 'a')) << "the earlier file must be left whole";
  EXPECT_FALSE(fs::exists(dir / "snap.h5.tmp"));
  fs::remove_all(dir);
}

TEST(DurableFile, MissingDirectoryIsAClearError) {
  try {
    gs::write_file_durably("/nonexistent_dir_gs/x.h5", std::string("x"), "snapshot");
    ADD_FAILURE();
  } catch (const gs::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(LineAppender, RowsAreNeverCutByAFullFile) {
  const fs::path dir = fresh_dir("lines");
  const fs::path csv = dir / "history.csv";
  std::string message;
  {
    FileSizeLimit limit(1000);
    gs::LineAppender out(csv.string());
    const std::string row = "12345,0.1,0.2,0.3,0.4,0.5,0.6,0.7\n";  // 34 bytes: 1000 is not a multiple
    try {
      for (int i = 0; i < 100; ++i) out.append(row);
    } catch (const gs::RunError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("cannot write " + csv.string()), std::string::npos) << message;
  const std::string text = read_text(csv);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.size(), 29u * 34u) << "whole rows up to the limit";
  fs::remove_all(dir);
}

TEST(DurableFile, StaleTemporariesOfAKilledRunAreRemoved) {
  const fs::path dir = fresh_dir("stale");
  for (const char* f : {"run.00003.h5.tmp", "run.xdmf.tmp", "run.00002.h5"}) std::ofstream(dir / f) << "x";
  const auto removed = gs::remove_stale_temporaries(dir.string());
  EXPECT_EQ(removed.size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "run.00003.h5.tmp"));
  EXPECT_TRUE(fs::exists(dir / "run.00002.h5"));
  fs::remove_all(dir);
}
