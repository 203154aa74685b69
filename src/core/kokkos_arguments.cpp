#include "grainshock/core/kokkos_arguments.hpp"

#include <cerrno>
#include <cstdlib>

namespace grainshock {

namespace {

// Whole-string decimal integer in [lo, hi].
bool parse_count(const std::string& text, long lo, long hi, long& out) {
  if (text.empty() || text.size() > 18) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(text.c_str(), &end, 10);
  return errno == 0 && *end == '\0' && out >= lo && out <= hi;
}

struct IntegerArgument {
  const char* name;
  long lo, hi;
  const char* expected;
};

const IntegerArgument kIntegerArguments[] = {
    {"--kokkos-threads", 1, kMaxThreads, "an integer from 1 to 512 (Kokkos' thread limit)"},
    {"--kokkos-numa", 1, 1024, "an integer from 1 to 1024"},
    {"--kokkos-device-id", 0, 1024, "an integer from 0 to 1024"},
    {"--kokkos-num-devices", 1, 1024, "an integer from 1 to 1024"},
    {"--kokkos-skip-device", 0, 1024, "an integer from 0 to 1024"},
};

const char* kFlagArguments[] = {"--kokkos-help", "--kokkos-disable-warnings", "--kokkos-tune-internals",
                                "--kokkos-tools-help"};
const char* kTextArguments[] = {"--kokkos-tools-library", "--kokkos-tools-args", "--kokkos-tools-libs"};

std::string check_one(const std::string& arg) {
  const auto eq = arg.find('=');
  const std::string name = arg.substr(0, eq);
  std::string value = eq == std::string::npos ? "" : arg.substr(eq + 1);
  if (name == "--kokkos-num-devices") value = value.substr(0, value.find(','));  // "N[,SKIP]"
  for (const auto& spec : kIntegerArguments) {
    if (name != spec.name) continue;
    long n = 0;
    if (eq == std::string::npos || !parse_count(value, spec.lo, spec.hi, n))
      return "command line '" + arg + "': expected " + name + "=N with N " + spec.expected;
    return "";
  }
  for (const char* flag : kFlagArguments)
    if (arg == flag) return "";
  for (const char* text : kTextArguments)
    if (name == text && !value.empty()) return "";
  return "command line '" + arg + "': unknown Kokkos argument (known: --kokkos-threads=N, --kokkos-numa=N, "
         "--kokkos-device-id=N, --kokkos-num-devices=N, --kokkos-disable-warnings, --kokkos-help)";
}

}  // namespace

std::string check_kokkos_arguments(const std::vector<std::string>& args, const char* omp_num_threads) {
  for (const auto& a : args)
    if (const std::string why = check_one(a); !why.empty()) return why;
  if (omp_num_threads && *omp_num_threads) {
    // OpenMP allows a nesting list "4,2"; its first entry is the thread count.
    const std::string v(omp_num_threads), first = v.substr(0, v.find(','));
    long n = 0;
    if (!parse_count(first, 1, kMaxThreads, n))
      return "environment OMP_NUM_THREADS='" + v + "': expected an integer from 1 to 512 (Kokkos' thread limit)";
  }
  return "";
}

}  // namespace grainshock
