#include "grainshock/io/history_csv.hpp"

#include <cstdio>

namespace grainshock {

HistoryCsv::HistoryCsv(const std::string& path, const std::vector<std::string>& column_names) : out_(path) {
  std::string header = "step,time,dt";
  for (const auto& n : column_names) header += "," + n;
  out_.append(header + "\n");
}

void HistoryCsv::append(long step, double time, double dt, const std::vector<double>& values) {
  std::string line = std::to_string(step);
  char buf[32];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    line += buf;
  };
  add(time);
  add(dt);
  for (const double v : values) add(v);
  out_.append(line + "\n");
}

}  // namespace grainshock
