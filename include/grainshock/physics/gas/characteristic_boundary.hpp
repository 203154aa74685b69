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

#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"

namespace grainshock::gas {

// Per-cell outward change of the characteristic amplitudes (linearised at
// the face cell's state) of the waves that leave: what a ghost at distance
// n cells past the face adds to the face cell's state, n times over. Zero:
// the leaving waves continue unchanged (zero gradient).
struct LeavingWaveSlope {
  double w1 = 0, w2 = 0, w4 = 0;
  double ut[3] = {0, 0, 0};
};

// The leaving waves' slope from the face cell `in` and the two cells behind
// it (`inner1` next to it, `inner2` beyond), minmod-limited per wave so that
// a shock or a wave's crest leaving is continued no steeper than its last
// two cells show and no new extremum appears in the ghosts. Linear
// continuation removes the first-order kink a zero-gradient ghost puts into
// a leaving wave, which is what reflects (docs/model.md).
KOKKOS_INLINE_FUNCTION LeavingWaveSlope leaving_wave_slope(const GasPrimitive& in, const GasPrimitive& inner1,
                                                           const GasPrimitive& inner2, double gamma, int d,
                                                           double outward) {
  const double c = sqrt(gamma * in.p / in.rho);
  const double rc = in.rho * c;
  // Outward differences: cell N - cell N-1 (near), cell N-1 - cell N-2 (far).
  const double dp_n = in.p - inner1.p, dp_f = inner1.p - inner2.p;
  const double dr_n = in.rho - inner1.rho, dr_f = inner1.rho - inner2.rho;
  const double du_n = outward * (in.u[d] - inner1.u[d]), du_f = outward * (inner1.u[d] - inner2.u[d]);
  LeavingWaveSlope s;
  s.w1 = minmod(dp_n - rc * du_n, dp_f - rc * du_f);
  s.w2 = minmod(dp_n - c * c * dr_n, dp_f - c * c * dr_f);
  s.w4 = minmod(dp_n + rc * du_n, dp_f + rc * du_f);
  for (int m = 0; m < 3; ++m)
    if (m != d) s.ut[m] = minmod(in.u[m] - inner1.u[m], inner1.u[m] - inner2.u[m]);
  return s;
}

// `d`: the normal direction; `outward`: +1 at an upper face, -1 at a lower.
// `slope`, `distance`: the leaving waves continue past the face by
// `distance` (in cells, the ghost layer's 1, 2, ...) times `slope`.
KOKKOS_INLINE_FUNCTION GasPrimitive characteristic_ghost_state(const GasPrimitive& in, const GasPrimitive& target,
                                                               double gamma, int d, double outward,
                                                               double relaxation,
                                                               const LeavingWaveSlope& slope = LeavingWaveSlope(),
                                                               double distance = 0.0) {
  const double c = sqrt(gamma * in.p / in.rho);
  const double rc = in.rho * c;
  const double un = outward * in.u[d];
  const double dp = target.p - in.p, drho = target.rho - in.rho, dun = outward * (target.u[d] - in.u[d]);
  const bool supersonic_in = un + c <= 0.0;
  const bool supersonic_out = un - c >= 0.0;
  double a1 = 0, a2 = 0, a4 = 0;
  if (supersonic_out)
    a1 = distance * slope.w1;
  else
    a1 = (supersonic_in ? 1.0 : relaxation) * (dp - rc * dun);
  a2 = un < 0.0 ? dp - c * c * drho : distance * slope.w2;
  a4 = supersonic_in ? dp + rc * dun : distance * slope.w4;
  GasPrimitive g = in;
  const double ghost_dp = 0.5 * (a1 + a4);
  g.p = in.p + ghost_dp;
  g.rho = in.rho + (ghost_dp - a2) / (c * c);
  g.u[d] = in.u[d] + outward * (a4 - a1) / (2.0 * rc);
  for (int m = 0; m < 3; ++m)
    if (m != d) g.u[m] = un < 0.0 ? target.u[m] : in.u[m] + distance * slope.ut[m];
  // A target far from the state (a linearisation pushed past its range) must
  // not make the ghost non-physical: zero gradient then.
  return g.p > 0.0 && g.rho > 0.0 ? g : in;
}

}  // namespace grainshock::gas
