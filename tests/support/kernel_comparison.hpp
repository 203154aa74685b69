#pragma once
// Helpers of the tests that hold a specialised kernel against the general
// one it replaces: a small multi-block grid whose rows are no multiple of a
// vector width, fields on it, and the largest per-face difference.
#include <Kokkos_Core.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock::testing {

inline BlockGrid small_grid(int dim) {
  BlockGrid g;
  g.dim = dim;
  const int cells[3] = {11, 6, 5};  // 11: not a multiple of any vector width
  for (int d = 0; d < 3; ++d) {
    g.cells[d] = d < dim ? cells[d] : 1;
    g.blocks[d] = d < dim ? 2 : 1;
    g.upper[d] = 1;
    g.dx[d] = 1.0 / (g.cells[d] * g.blocks[d]);
  }
  g.nblocks = dim == 1 ? 2 : dim == 2 ? 4 : 8;
  return g;
}

inline FieldView field(const char* name, const BlockGrid& g, int ncomp) {
  return FieldView(std::string(name), g.num_stored(), ncomp, g.extent(2), g.extent(1), g.extent(0));
}

// f(b, k, j, i) for every stored cell of a host copy of a field, in storage
// order (the order the random fills draw their numbers in).
template <class Mirror, class F>
void for_each_stored_cell(const Mirror& h, F&& f) {
  for (size_t b = 0; b < h.extent(0); ++b)
    for (size_t k = 0; k < h.extent(2); ++k)
      for (size_t j = 0; j < h.extent(3); ++j)
        for (size_t i = 0; i < h.extent(4); ++i) f(b, k, j, i);
}

// f(blk, k, j, i) for every cell of r.
template <class F>
void for_each_cell_in(const CellRange& r, F&& f) {
  for (int blk = r.lo[0]; blk < r.hi[0]; ++blk)
    for (int k = r.lo[1]; k < r.hi[1]; ++k)
      for (int j = r.lo[2]; j < r.hi[2]; ++j)
        for (int i = r.lo[3]; i < r.hi[3]; ++i) f(blk, k, j, i);
}

// Largest |a - b| over the faces of r, each face's difference relative to
// the largest of its components in b (where HLLC cancels large terms, a
// small component carries the rounding of the large ones).
inline double worst_relative_difference(const FieldView& a, const FieldView& b, int ncomp, const CellRange& r) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  double worst = 0;
  for_each_cell_in(r, [&](int blk, int k, int j, int i) {
    double scale = 1e-300, diff = 0;
    for (int c = 0; c < ncomp; ++c) {
      const double x = ha(blk, c, k, j, i), y = hb(blk, c, k, j, i);
      if (!std::isfinite(x) || !std::isfinite(y)) diff = INFINITY;
      scale = std::fmax(scale, std::fabs(y));
      diff = std::fmax(diff, std::fabs(x - y));
    }
    worst = std::fmax(worst, diff / scale);
  });
  return worst;
}

// Largest |a - b| over the cells of r and the components, each relative to
// its own value in b (with a floor of 1e-300); `where` names the worst.
inline double worst_component_difference(const FieldView& a, const FieldView& b, int ncomp, const CellRange& r,
                                         std::string& where) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  double worst = 0;
  for_each_cell_in(r, [&](int blk, int k, int j, int i) {
    for (int c = 0; c < ncomp; ++c) {
      const double x = ha(blk, c, k, j, i), y = hb(blk, c, k, j, i);
      const double rel =
          std::isfinite(x) && std::isfinite(y) ? std::fabs(x - y) / std::fmax(std::fabs(y), 1e-300) : INFINITY;
      if (rel > worst) {
        worst = rel;
        where = "component " + std::to_string(c) + " cell (" + std::to_string(blk) + "," + std::to_string(k) +
                "," + std::to_string(j) + "," + std::to_string(i) + ")";
      }
    }
  });
  return worst;
}

// As worst_component_difference, relative to each component's largest
// magnitude over the range instead of the cell's own value: for kernels
// whose rounding differs (vector math, contraction) and whose results can
// cancel to far below their terms in a cell.
inline double worst_difference_of_component_scale(const FieldView& a, const FieldView& b, int ncomp,
                                                  const CellRange& r, std::string& where) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  std::vector<double> scale(ncomp, 1e-300);
  for_each_cell_in(r, [&](int blk, int k, int j, int i) {
    for (int c = 0; c < ncomp; ++c) scale[c] = std::fmax(scale[c], std::fabs(hb(blk, c, k, j, i)));
  });
  double worst = 0;
  for_each_cell_in(r, [&](int blk, int k, int j, int i) {
    for (int c = 0; c < ncomp; ++c) {
      const double x = ha(blk, c, k, j, i), y = hb(blk, c, k, j, i);
      const double rel = std::isfinite(x) && std::isfinite(y) ? std::fabs(x - y) / scale[c] : INFINITY;
      if (rel > worst) {
        worst = rel;
        where = "component " + std::to_string(c) + " cell (" + std::to_string(blk) + "," + std::to_string(k) +
                "," + std::to_string(j) + "," + std::to_string(i) + ")";
      }
    }
  });
  return worst;
}

}  // namespace grainshock::testing
