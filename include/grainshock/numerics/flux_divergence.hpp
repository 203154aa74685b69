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

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const double inv_dx = 1.0 / geom.dx(b, 0);
    const double inv_dy = 1.0 / geom.dx(b, 1);
    const double inv_dz = 1.0 / geom.dx(b, 2);
    double a_lo = 1.0, a_hi = 1.0, inv_v = inv_dx;
    if (CURVILINEAR) {
      a_lo = geom.r_face_area(b, i);
      a_hi = geom.r_face_area(b, i + 1);
      inv_v = geom.inv_radial_volume(b, i);
    }
    for (int c = 0; c < ncomp; ++c) {
      double r = CURVILINEAR ? -(a_hi * F0(b, c, k, j, i + 1) - a_lo * F0(b, c, k, j, i)) * inv_v
                             : -(F0(b, c, k, j, i + 1) - F0(b, c, k, j, i)) * inv_dx;
      if (grid.dim > 1) r -= (F1(b, c, k, j + 1, i) - F1(b, c, k, j, i)) * inv_dy;
      if (grid.dim > 2) r -= (F2(b, c, k + 1, j, i) - F2(b, c, k, j, i)) * inv_dz;
      dU(b, c, k, j, i) = r;
    }
  }
};

}  // namespace grainshock
