#pragma once
// Units and meaning of everything grainshock writes: the snapshot fields,
// the mesh datasets and the history.csv columns. The HDF5 writer stores
// them as `units` and `description` attributes, history.columns.csv lists
// them for the history, and the README's output tables follow this file.
#include <string>

namespace grainshock {

struct Described {
  std::string units;        // SI, "1" for dimensionless
  std::string description;
};

// A snapshot field: "gas.rho", "bin2.theta", "solid.alpha_total", ...
// Throws std::invalid_argument for a name it does not know.
Described describe_field(const std::string& name);

// A history.csv column of a run whose cell volumes span `dim` dimensions
// (mesh/geometry.hpp measured_dimensions: totals are per unit length or
// area of the others).
Described describe_history_column(const std::string& name, int dim);

}  // namespace grainshock
