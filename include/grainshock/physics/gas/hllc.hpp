#pragma once
// HLLC approximate Riemann solver (Toro, Spruce & Speares 1994) with the
// Einfeldt/Roe signal-speed estimates (Batten et al. 1997), returning the
// fluxes and the primitive state on the interface (thesis eq. 4.8-4.13); the
// interface pressure and velocity feed the non-conservative terms of the
// multiphase model.
//
// Branch-free: the four wave cases (left/right supersonic, left/right star
// region) are one side K and a weight on its star correction, chosen by
// selects, so that a loop of faces vectorises (one instruction stream for
// every lane). NV is the number of velocity components the caller carries
// (its dimension; 3 by default); the others are neither read nor written.
#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/core/unroll.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"

namespace grainshock::gas {

struct GasFlux {
  double mass = 0, momentum[3] = {0, 0, 0}, energy = 0;
};

struct InterfaceState {
  double rho = 0, un = 0, p = 0;  // primitive state on the face (un: normal velocity)
};

template <int NV = 3>
KOKKOS_FORCEINLINE_FUNCTION double speed_squared(const GasPrimitive& w) {
  double v2 = 0;
  GS_UNROLL
  for (int m = 0; m < NV; ++m) v2 += w.u[m] * w.u[m];
  return v2;
}

template <int NV = 3>
KOKKOS_FORCEINLINE_FUNCTION void physical_flux(const IdealGas& eos, const GasPrimitive& w, int dir, GasFlux& f) {
  const double un = w.u[dir];
  const double E = eos.energy_per_volume(w.rho, speed_squared<NV>(w), w.p);
  f.mass = w.rho * un;
  GS_UNROLL
  for (int m = 0; m < NV; ++m) f.momentum[m] = w.rho * w.u[m] * un;
  f.momentum[dir] += w.p;
  f.energy = (E + w.p) * un;
}

// Flux of the star state on side K (U*_K of Toro eq. 10.39): F_K + S_K (U*_K - U_K),
// the correction taken only in the star region (`star`; where side K is
// supersonic the correction may divide by zero and is discarded by a select).
template <int NV = 3>
KOKKOS_FORCEINLINE_FUNCTION void star_flux(const IdealGas& eos, const GasPrimitive& w, int dir, double S,
                                           double s_star, bool star, GasFlux& f) {
  physical_flux<NV>(eos, w, dir, f);
  const double un = w.u[dir];
  const double E = eos.energy_per_volume(w.rho, speed_squared<NV>(w), w.p);
  const double factor = w.rho * (S - un) / (S - s_star);
  const double E_star = factor * (E / w.rho + (s_star - un) * (s_star + w.p / (w.rho * (S - un))));
  f.mass = star ? f.mass + S * (factor - w.rho) : f.mass;
  GS_UNROLL
  for (int m = 0; m < NV; ++m) {
    const double corrected = f.momentum[m] + S * (factor * (m == dir ? s_star : w.u[m]) - w.rho * w.u[m]);
    f.momentum[m] = star ? corrected : f.momentum[m];
  }
  f.energy = star ? f.energy + S * (E_star - E) : f.energy;
}

template <int NV = 3>
KOKKOS_FORCEINLINE_FUNCTION GasPrimitive select(bool c, const GasPrimitive& a, const GasPrimitive& b) {
  GasPrimitive w;
  w.rho = c ? a.rho : b.rho;
  GS_UNROLL
  for (int m = 0; m < NV; ++m) w.u[m] = c ? a.u[m] : b.u[m];
  w.p = c ? a.p : b.p;
  return w;
}

// Each side with its own gas (several species: the two sides may differ);
// only gamma is read. The Roe-averaged sound speed takes the Roe average of
// 1/(gamma-1) when the gammas differ. ONE_GAS: eosL is eosR (no test, no
// extra division in the one-gas kernels).
template <bool ONE_GAS = false, int NV = 3>
KOKKOS_FORCEINLINE_FUNCTION void hllc_flux(const IdealGas& eosL, const IdealGas& eosR, const GasPrimitive& L,
                                      const GasPrimitive& R, int dir, GasFlux& flux, InterfaceState& face) {
  const double cL = eosL.sound_speed(L.rho, L.p);
  const double cR = eosR.sound_speed(R.rho, R.p);
  const double v2L = speed_squared<NV>(L), v2R = speed_squared<NV>(R);
  const double HL = (eosL.energy_per_volume(L.rho, v2L, L.p) + L.p) / L.rho;
  const double HR = (eosR.energy_per_volume(R.rho, v2R, R.p) + R.p) / R.rho;
  // Roe averages for the Einfeldt speeds.
  const double sL = std::sqrt(L.rho), sR = std::sqrt(R.rho);
  const double wl = sL / (sL + sR), wr = 1.0 - wl;
  double v2roe = 0;
  GS_UNROLL
  for (int m = 0; m < NV; ++m) {
    const double um = wl * L.u[m] + wr * R.u[m];
    v2roe += um * um;
  }
  const double un_roe = wl * L.u[dir] + wr * R.u[dir];
  const double H_roe = wl * HL + wr * HR;
  const double gm1_roe = ONE_GAS || eosL.gamma == eosR.gamma
                             ? eosL.gamma - 1.0
                             : 1.0 / (wl / (eosL.gamma - 1.0) + wr / (eosR.gamma - 1.0));
  const double c2_roe = gm1_roe * (H_roe - 0.5 * v2roe);
  const double c_roe = std::sqrt(c2_roe > 0.0 ? c2_roe : 0.0);
  const double uL = L.u[dir], uR = R.u[dir];
  // Selects, not fmin/fmax, whose NaN rules GCC does not vectorise.
  const double SL = uL - cL < un_roe - c_roe ? uL - cL : un_roe - c_roe;
  const double SR = uR + cR > un_roe + c_roe ? uR + cR : un_roe + c_roe;
  const double mL = L.rho * (SL - uL), mR = R.rho * (SR - uR);
  const double s_star = (R.p - L.p + mL * uL - mR * uR) / (mL - mR);

  // Side K: L if it is supersonic to the right or the face is in its star region.
  const bool left = SL >= 0.0 || (SR > 0.0 && s_star >= 0.0);
  const bool star = SL < 0.0 && SR > 0.0;
  const GasPrimitive K = select<NV>(left, L, R);
  const double SK = left ? SL : SR, mK = left ? mL : mR, uK = left ? uL : uR;
  if (ONE_GAS) {
    star_flux<NV>(eosL, K, dir, SK, s_star, star, flux);
  } else {
    IdealGas eosK = eosL;
    eosK.gamma = left ? eosL.gamma : eosR.gamma;
    star_flux<NV>(eosK, K, dir, SK, s_star, star, flux);
  }
  face.rho = star ? mK / (SK - s_star) : K.rho;
  face.un = star ? s_star : uK;
  face.p = star ? K.p + mK * (s_star - uK) : K.p;
}

// One gas on both sides.
template <int NV = 3>
KOKKOS_FORCEINLINE_FUNCTION void hllc_flux(const IdealGas& eos, const GasPrimitive& L, const GasPrimitive& R, int dir,
                                      GasFlux& flux, InterfaceState& face) {
  hllc_flux<true, NV>(eos, eos, L, R, dir, flux, face);
}

}  // namespace grainshock::gas
