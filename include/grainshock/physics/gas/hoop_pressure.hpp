#pragma once
// Geometric source of the gas momentum in curvilinear coordinates (gas-only
// runs, where the pressure travels inside the HLLC momentum flux).
// The r-momentum equation in area-weighted form, d(rho u)/dt +
// (1/A) d(A (rho u^2 + p))/dr = p (1/A) dA/dr, takes the right side
// discretised as p_i (A_{i+1/2} - A_{i-1/2}) / V_i: a uniform pressure then
// cancels its own flux divergence to round-off (free-stream preservation).
// Granular runs carry the gas pressure as -alpha_g grad p instead, a
// gradient that needs no such term.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock::gas {

struct GasHoopPressure {
  FieldView W, dU;
  VariableLayout vars;
  BlockGeometry geom;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    dU(b, vars.gas_momentum(0), k, j, i) += W(b, vars.prim_pressure(), k, j, i) * geom.hoop_factor(b, i);
  }
};

}  // namespace grainshock::gas
