#include "grainshock/io/output_dir.hpp"

#include <cctype>
#include <ctime>
#include <filesystem>
#include <regex>
#include <stdexcept>

namespace grainshock {

namespace fs = std::filesystem;

namespace {

std::string file_name_safe(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) out += std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+' ? c : '_';
  return out;
}

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &local);
  return buf;
}

bool is_run_file(const std::string& name) {
  static const std::regex pattern(R"(history\.csv|history\.columns\.csv|.+\.xdmf|.+\.deck\.yaml|.+\.[0-9]{5}\.h5|.+\.lifting\.[0-9]{5}\.csv|.+\.checkpoint)");
  return std::regex_match(name, pattern);
}

}  // namespace

std::string expand_output_dir(const std::string& pattern,
                              const std::function<std::string(const std::string&)>& lookup) {
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    const size_t close = pattern[i] == '{' ? pattern.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      out += pattern[i];
      continue;
    }
    const std::string key = pattern.substr(i + 1, close - i - 1);
    out += file_name_safe(key == "timestamp" ? timestamp() : lookup(key));
    i = close;
  }
  return out;
}

std::vector<std::string> run_files_in(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(ec) && is_run_file(name)) found.push_back(name);
  }
  return found;
}

void clear_run_files(const std::string& dir) {
  std::error_code ec;
  for (const auto& name : run_files_in(dir)) fs::remove(fs::path(dir) / name, ec);
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".tmp") fs::remove(entry.path(), ec);
}

}  // namespace grainshock
