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
  // Continues a file that was `keep_bytes` long at a checkpoint.
  HistoryCsv(const std::string& path, long long keep_bytes) : out_(path, keep_bytes) {}
  void append(long step, double time, double dt, const std::vector<double>& values);
  long long bytes() const { return out_.size(); }

 private:
  LineAppender out_;
};

}  // namespace grainshock
