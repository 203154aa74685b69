#pragma once
// Convective heat exchange between the gas and one bin over one source
// sub-step with the coefficient h frozen (dissertation eq. 4.37-4.38, 4.41-4.42).

#include <Kokkos_Core.hpp>

#include "grainshock/core/vector_math.hpp"

#include <cmath>

namespace grainshock {
namespace coupling {

// Energy (J/m^3) added to phase a by exchange with phase b, eq. 4.37-4.38:
//   Delta e = (T_a0 - T_b0)/xi_e [exp(-h xi_e dt) - 1],
//   xi_e = 1/C_a + 1/C_b,   C = alpha rho Cv (J m^-3 K^-1),
// exact for frozen h and constant heat capacities: the temperature difference
// decays as exp(-h xi_e t) and is never reversed, for any dt.
// Written with the internal energies E = C T and expm1 (full precision for a
// tiny exponent): (T_a - T_b)/xi_e = (E_a C_b - E_b C_a)/(C_a + C_b).
// C_a, C_b > 0 and h >= 0 are the caller's job; h dt = inf gives the
// equilibrium exchange.
KOKKOS_INLINE_FUNCTION double heat_pair_exchange(double E_a, double C_a,
                                                 double E_b, double C_b,
                                                 double h, double dt) {
  const double y = h * dt * (1.0 / C_a + 1.0 / C_b);
  const bool exchanging = y > 0.0;
  // expm1 called in every case: a loop on the vector lanes then calls it
  // for whole vectors.
  const double decay = expm1(-(exchanging ? y : 0.0));
  return exchanging ? (E_a * C_b - E_b * C_a) / (C_a + C_b) * decay : 0.0;
}

}  // namespace coupling
}  // namespace grainshock
