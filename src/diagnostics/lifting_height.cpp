#include "grainshock/diagnostics/lifting_height.hpp"

#include <cstdio>
#include <limits>
#include <map>

namespace grainshock {

namespace {

// Global cell index along d of flat snapshot index o.
int global_cell(const BlockGrid& g, size_t o, int d) {
  const size_t per_block = static_cast<size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  const int b = static_cast<int>(o / per_block);
  const size_t r = o % per_block;
  const int idx[3] = {static_cast<int>(r % g.cells[0]), static_cast<int>((r / g.cells[0]) % g.cells[1]),
                      static_cast<int>(r / (static_cast<size_t>(g.cells[0]) * g.cells[1]))};
  int bc[3];
  g.block_coords(b, bc);
  return bc[d] * g.cells[d] + idx[d];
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
  const int nx = g.total_cells(0);
  for (int i = 0; i < nx; ++i) out.x.push_back(g.lower[0] + (i + 0.5) * g.dx[0]);
  const double lowest = -std::numeric_limits<double>::infinity();
  out.height.assign(s.bins.n, std::vector<double>(nx, lowest));
  const auto& p = field(s, "gas.p");
  const double threshold = set.ambient_pressure * (1.0 + set.shock_fraction);
  int shock_i = -1;
  for (size_t o = 0; o < p.size(); ++o)
    if (p[o] > threshold) shock_i = std::max(shock_i, global_cell(g, o, 0));
  out.shock_found = shock_i >= 0;
  if (out.shock_found) out.shock_x = out.x[shock_i];
  for (int l = 0; l < s.bins.n; ++l) {
    const auto& a = field(s, "bin" + std::to_string(l + 1) + ".alpha");
    for (size_t o = 0; o < a.size(); ++o) {
      if (!(a[o] > set.edge_alpha)) continue;
      const int i = global_cell(g, o, 0), j = global_cell(g, o, 1);
      const double y = g.lower[1] + (j + 0.5) * g.dx[1] - set.layer_top;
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
