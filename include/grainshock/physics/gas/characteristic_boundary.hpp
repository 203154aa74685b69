#pragma once
// The gas state outside a non-reflecting boundary (docs/model.md,
// "Non-reflecting boundaries"). The ghost starts as the interior state
// (zero gradient: every wave that leaves, leaves unchanged) and takes from
// a target state only the waves that enter, measured in the characteristic
// variables of the interior state linearised along the outward normal n:
//   w1 = p - rho c u_n  (acoustic, speed u_n - c),
//   w2 = p - c^2 rho    (entropy, speed u_n),  u_t (shear, speed u_n),
//   w4 = p + rho c u_n  (acoustic, speed u_n + c).
// An entering acoustic wave of a subsonic face takes `relaxation` (in
// [0, 1]) of the target's deviation: the NSCBC idea of Poinsot & Lele
// (1992), an incoming amplitude proportional to the distance from the
// target, so that a leaving wave passes while the mean state is pulled
// slowly to the target. Entropy and shear enter (u_n < 0) from the target
// in full, and at a supersonic inflow every wave does.
#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/physics/gas/ideal_gas.hpp"

namespace grainshock::gas {

// `d`: the normal direction; `outward`: +1 at an upper face, -1 at a lower.
KOKKOS_INLINE_FUNCTION GasPrimitive characteristic_ghost_state(const GasPrimitive& in, const GasPrimitive& target,
                                                               double gamma, int d, double outward,
                                                               double relaxation) {
  const double c = sqrt(gamma * in.p / in.rho);
  const double rc = in.rho * c;
  const double un = outward * in.u[d];
  const double dp = target.p - in.p, drho = target.rho - in.rho, dun = outward * (target.u[d] - in.u[d]);
  const bool supersonic_in = un + c <= 0.0;
  double a1 = 0, a2 = 0, a4 = 0;
  if (un - c < 0.0) a1 = (supersonic_in ? 1.0 : relaxation) * (dp - rc * dun);
  if (un < 0.0) a2 = dp - c * c * drho;
  if (supersonic_in) a4 = dp + rc * dun;
  GasPrimitive g = in;
  const double ghost_dp = 0.5 * (a1 + a4);
  g.p = in.p + ghost_dp;
  g.rho = in.rho + (ghost_dp - a2) / (c * c);
  g.u[d] = in.u[d] + outward * (a4 - a1) / (2.0 * rc);
  if (un < 0.0)
    for (int m = 0; m < 3; ++m)
      if (m != d) g.u[m] = target.u[m];
  // A target far from the state (a linearisation pushed past its range) must
  // not make the ghost non-physical: zero gradient then.
  return g.p > 0.0 && g.rho > 0.0 ? g : in;
}

}  // namespace grainshock::gas
