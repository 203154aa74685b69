#include "grainshock/diagnostics/lifting_height.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace grainshock {

namespace {

// Where flat snapshot index o lies: its block and its interior cell (i, j).
struct SnapshotCell {
  int block, i, j;
};
SnapshotCell snapshot_cell(const BlockGrid& g, size_t o) {
  const size_t per_block = static_cast<size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  const size_t r = o % per_block;
  return {static_cast<int>(o / per_block), static_cast<int>(r % g.cells[0]), static_cast<int>((r / g.cells[0]) % g.cells[1])};
}

// The columns (cells along x on the finest level present) a cell spans: [first, first + count).
void columns_of(const Snapshot& s, const SnapshotCell& c, double dx_finest, long& first, long& count) {
  const BlockBox& box = s.boxes[c.block];
  const double x0 = box.lower[0] + c.i * box.dx[0];
  first = std::lround((x0 - s.grid.lower[0]) / dx_finest);
  count = std::max(1L, std::lround(box.dx[0] / dx_finest));
}

const std::vector<double>& field(const Snapshot& s, const std::string& name) {
  for (size_t f = 0; f < s.names.size(); ++f)
    if (s.names[f] == name) return s.values[f];
  static const std::vector<double> none;
  return none;
}

}  // namespace

LiftingProfile lifting_profile(const Snapshot& s, const LiftingSettings& set) {
  const BlockGrid& g = s.grid;
  LiftingProfile out;
  out.time = s.time;
  double dxf = g.dx[0];
  for (const auto& box : s.boxes) dxf = std::min(dxf, box.dx[0]);
  const long nx = std::lround((g.upper[0] - g.lower[0]) / dxf);
  for (long i = 0; i < nx; ++i) out.x.push_back(g.lower[0] + (i + 0.5) * dxf);
  const double lowest = -std::numeric_limits<double>::infinity();
  out.height.assign(s.bins.n, std::vector<double>(nx, lowest));
  const auto& p = field(s, "gas.p");
  const double threshold = set.ambient_pressure * (1.0 + set.shock_fraction);
  long shock_i = -1, first, count;
  for (size_t o = 0; o < p.size(); ++o)
    if (p[o] > threshold) {
      columns_of(s, snapshot_cell(g, o), dxf, first, count);
      shock_i = std::max(shock_i, first + count - 1);
    }
  out.shock_found = shock_i >= 0;
  if (out.shock_found) out.shock_x = out.x[shock_i];
  for (int l = 0; l < s.bins.n; ++l) {
    const auto& a = field(s, "bin" + std::to_string(l + 1) + ".alpha");
    for (size_t o = 0; o < a.size(); ++o) {
      if (!(a[o] > set.edge_alpha)) continue;
      const SnapshotCell c = snapshot_cell(g, o);
      const double y = s.boxes[c.block].center(1, c.j, 0) - set.layer_top;
      columns_of(s, c, dxf, first, count);
      for (long i = first; i < first + count && i < nx; ++i)
        if (y > out.height[l][i]) out.height[l][i] = y;
    }
  }
  return out;
}

std::string lifting_csv_header(const std::vector<std::string>& bin_names) {
  std::string h = "time,shock_x,x,distance_behind_shock";
  for (const auto& n : bin_names) h += ",height_" + n;
  return h + "\n";
}

std::string lifting_csv_rows(const LiftingProfile& p) {
  std::string rows;
  char buf[64];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.10g", v);
    rows += buf;
  };
  for (size_t i = 0; i < p.x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.10g", p.time);
    rows += buf;
    if (p.shock_found) add(p.shock_x); else rows += ",";
    add(p.x[i]);
    if (p.shock_found) add(p.shock_x - p.x[i]); else rows += ",";
    for (const auto& h : p.height) {
      if (h[i] == -std::numeric_limits<double>::infinity()) rows += ",";  // the bin is absent from the column
      else add(h[i]);
    }
    rows += "\n";
  }
  return rows;
}

}  // namespace grainshock
