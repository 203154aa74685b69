#pragma once
// history.csv: a header, then one row per sampled step: step, time, dt and
// the named diagnostics of that step. Rows are written whole (LineAppender),
// so the file ends at a row boundary whatever stops the run.
#include <string>
#include <vector>

#include "grainshock/io/durable_file.hpp"

namespace grainshock {

class HistoryCsv {
 public:
  HistoryCsv(const std::string& path, const std::vector<std::string>& column_names);
  void append(long step, double time, double dt, const std::vector<double>& values);

 private:
  LineAppender out_;
};

}  // namespace grainshock
