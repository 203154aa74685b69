#pragma once
// dU = -div F on interior cells, all components, from the face fluxes.
// CURVILINEAR: the r-direction (x) divergence is area-weighted,
// (A_{i+1/2} F_{i+1/2} - A_{i-1/2} F_{i-1/2}) / V_i (mesh/geometry.hpp);
// the other directions keep the planar difference. Cartesian runs take the
// planar form in every direction and read no geometry arrays.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

template <bool CURVILINEAR = false>
struct FluxDivergence {
  FieldView F0, F1, F2, dU;
  BlockGrid grid;
  BlockGeometry geom;
  int ncomp;

  // One component (parallel_for_components vectorises its rows).
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int c, const int k, const int j, const int i) const {
    const double* f0 = row_of(F0, b, c, k, j);
    double r;
    if constexpr (CURVILINEAR) {
      const double* area = &geom.r_face_area(b, 0);
      r = -(area[i + 1] * f0[i + 1] - area[i] * f0[i]) * (&geom.inv_radial_volume(b, 0))[i];
    } else {
      r = -(f0[i + 1] - f0[i]) * (1.0 / geom.dx(b, 0));
    }
    if (grid.dim > 1) {
      const double* f1 = row_of(F1, b, c, k, j);
      r -= (f1[i + neighbour_stride(F1, 1)] - f1[i]) * (1.0 / geom.dx(b, 1));
    }
    if (grid.dim > 2) {
      const double* f2 = row_of(F2, b, c, k, j);
      r -= (f2[i + neighbour_stride(F2, 2)] - f2[i]) * (1.0 / geom.dx(b, 2));
    }
    row_of(dU, b, c, k, j)[i] = r;
  }
  // Every component of a cell.
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    for (int c = 0; c < ncomp; ++c) (*this)(b, c, k, j, i);
  }
};

}  // namespace grainshock
