#pragma once
// Running the grainshock binary from a system test: its exit code and
// combined output, and scratch directories and files for its decks.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace grainshock::testing {

struct BinaryResult {
  int code;            // exit status; 128 + N when killed by signal N
  std::string output;  // stdout and stderr together
};

// `env` is prepended to the command line ("OMP_NUM_THREADS=3").
inline BinaryResult run_binary(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(GRAINSHOCK_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

// A fresh, empty directory under the system's temporary directory.
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("grainshock_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::filesystem::path write_text_file(const std::filesystem::path& dir, const std::string& name,
                                             const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

inline std::string read_text_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace grainshock::testing
