#pragma once
// Gravity on the gas and on every bin, as part of the hyperbolic right-hand
// side (the thesis' placement, eq. 4.2-4.5 with the body force on the flux
// side). There it meets the pressure gradient -alpha grad p in the same
// stage, so a gas at rest in discrete hydrostatic balance stays at rest;
// in the drag source step (Strang-split from the transport) every step
// first accelerated the whole column by g dt/2 and left the transport to
// take it back (docs/model.md, "Gravity").
#include <Kokkos_Core.hpp>

#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

// Rates of one phase under gravity g: momentum alpha rho g, and the work
// g . (alpha rho v) on its total energy (the gas; the bins carry no total
// energy, their kinetic energy follows from their momenta).
KOKKOS_INLINE_FUNCTION void gravity_rates(double alpha_rho, const double* momentum, const double* g, int dim,
                                          double* momentum_rate, double& work_rate) {
  work_rate = 0.0;
  for (int d = 0; d < dim; ++d) {
    momentum_rate[d] = alpha_rho * g[d];
    work_rate += g[d] * momentum[d];
  }
}

// Adds gravity to dU on interior cells, for the gas and every bin.
struct GravityForce {
  FieldView U, dU;
  VariableLayout vars;
  double g[3] = {0, 0, 0};

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    double m[3] = {0, 0, 0}, rate[3], work;
    for (int d = 0; d < vars.dim; ++d) m[d] = U(b, vars.gas_momentum(d), k, j, i);
    gravity_rates(U(b, vars.gas_density(), k, j, i), m, g, vars.dim, rate, work);
    for (int d = 0; d < vars.dim; ++d) dU(b, vars.gas_momentum(d), k, j, i) += rate[d];
    dU(b, vars.gas_energy(), k, j, i) += work;
    for (int l = 0; l < vars.nbins; ++l) {
      for (int d = 0; d < vars.dim; ++d) m[d] = U(b, vars.bin_momentum(l, d), k, j, i);
      gravity_rates(U(b, vars.bin_density(l), k, j, i), m, g, vars.dim, rate, work);
      for (int d = 0; d < vars.dim; ++d) dU(b, vars.bin_momentum(l, d), k, j, i) += rate[d];
    }
  }
};

}  // namespace grainshock
