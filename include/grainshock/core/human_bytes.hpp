#pragma once
// Byte counts for messages: "1.2 GB" (powers of 1000).
#include <cstdio>
#include <string>

namespace grainshock {

inline std::string human_bytes(double b) {
  const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1000 && u < 6) {
    b /= 1000;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u ? "%.1f %s" : "%.0f %s", b, unit[u]);
  return buf;
}

}  // namespace grainshock
