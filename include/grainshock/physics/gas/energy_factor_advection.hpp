#pragma once
// The non-conservative part of the advection of the gas' 1/(gamma-1) = Gamma
// (runs with several species; docs/model.md, "Several gases"). Gamma moves
// with the gas, dGamma/dt + u . grad Gamma = 0; with G = alpha_g Gamma held
// in U and dalpha_g/dt = div(sum alpha_l u_l) (incompressible grains),
//   dG/dt + div(alpha_g Gamma u) = Gamma div(alpha_g u + sum alpha_l u_l).
// The flux part travels with the gas fluxes (GasFaceFlux); this adds the
// right side with Gamma of the cell and the face volume fluxes the flux part
// and the solids used. Where p and u are uniform the total volume flux is
// too, so G moves exactly as the gas internal energy p G does, and p stays
// uniform across a material interface (Abgrall 1996; Shyue 1998; the HLLC
// form of Johnsen & Colonius 2006).
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock::gas {

template <bool CURVILINEAR = false>
struct GasEnergyFactorAdvection {
  FieldView W, A0, A1, A2, dU;
  VariableLayout vars;
  BlockGeometry geom;

  KOKKOS_INLINE_FUNCTION double volume_flux(const FieldView& A, int b, int k, int j, int i) const {
    double v = A(b, vars.face_gas_volume_flux(), k, j, i);
    if (vars.nbins > 0) v += A(b, vars.face_alpha_velocity(), k, j, i);
    return v;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    double div = 0;
    for (int d = 0; d < vars.dim; ++d) {
      const FieldView& A = d == 0 ? A0 : d == 1 ? A1 : A2;
      const int di = d == 0, dj = d == 1, dk = d == 2;
      const double lo = volume_flux(A, b, k, j, i), hi = volume_flux(A, b, k + dk, j + dj, i + di);
      div += CURVILINEAR && d == 0 ? geom.r_divergence(b, i, lo, hi) : (hi - lo) / geom.dx(b, d);
    }
    dU(b, vars.gas_energy_factor(), k, j, i) += W(b, vars.prim_energy_factor(), k, j, i) * div;
  }
};

}  // namespace grainshock::gas
