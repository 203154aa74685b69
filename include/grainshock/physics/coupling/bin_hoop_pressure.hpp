#pragma once
// Geometric source of each bin's r-momentum in curvilinear coordinates. The
// AUSM+-up momentum flux carries the bin's total solids pressure p_s,tot =
// p_s + p_f (kinetic-collisional plus frictional), so, as for the gas,
// p_s,tot/r (cylindrical, r-z) or 2 p_s,tot/r (spherical) is added back,
// discretised as p_s,tot,i (A_{i+1/2} - A_{i-1/2}) / V_i so that a uniform
// granular pressure exerts no net force.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

struct BinHoopPressure {
  FieldView C, dU;
  VariableLayout vars;
  BlockGeometry geom;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const double hoop = geom.hoop_factor(b, i);
    for (int l = 0; l < vars.nbins; ++l) {
      const double p_total = C(b, vars.closure_solids_pressure(l), k, j, i) + C(b, vars.closure_friction_pressure(l), k, j, i);
      dU(b, vars.bin_momentum(l, 0), k, j, i) += p_total * hoop;
    }
  }
};

}  // namespace grainshock
