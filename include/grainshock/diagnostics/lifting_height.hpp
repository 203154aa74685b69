#pragma once
// Dust-lifting height behind a shock over a layer (thesis Fig. 5.10-5.18):
// at one output time, the gas shock position (the largest x where the gas
// pressure anywhere across the channel exceeds the ambient by a fraction)
// and, per x column and per bin, the height of that bin's edge (the highest
// cell centre with alpha above a threshold) above the initial layer top.
// x runs along the mesh's first axis, height along its second. Host-side,
// from a snapshot.
#include <string>
#include <vector>

#include "grainshock/io/snapshot.hpp"

namespace grainshock {

struct LiftingSettings {
  double layer_top = 0;        // initial layer top (m, along y)
  double edge_alpha = 5e-5;    // a bin's edge
  double ambient_pressure = 0; // gas pressure ahead of the shock
  double shock_fraction = 0.05;
};

struct LiftingProfile {
  double time = 0;
  bool shock_found = false;
  double shock_x = 0;
  std::vector<double> x;                    // column centres, increasing
  std::vector<std::vector<double>> height;  // [bin][column]: edge height above layer_top (m); may be < 0
};

LiftingProfile lifting_profile(const Snapshot& s, const LiftingSettings& settings);

// lifting_height.csv: time, shock_x, x, distance_behind_shock, then one
// height per bin, one row per column (columns without a shock: distance
// left empty).
std::string lifting_csv_header(const std::vector<std::string>& bin_names);
std::string lifting_csv_rows(const LiftingProfile& p);

}  // namespace grainshock
