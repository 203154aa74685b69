#pragma once
// HLLC approximate Riemann solver (Toro, Spruce & Speares 1994) with the
// Einfeldt/Roe signal-speed estimates (Batten et al. 1997), returning the
// fluxes and the primitive state on the interface (thesis eq. 4.8-4.13); the
// interface pressure and velocity feed the non-conservative terms of the
// multiphase model.
#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/physics/gas/ideal_gas.hpp"

namespace grainshock::gas {

struct GasFlux {
  double mass = 0, momentum[3] = {0, 0, 0}, energy = 0;
};

struct InterfaceState {
  double rho = 0, un = 0, p = 0;  // primitive state on the face (un: normal velocity)
};

KOKKOS_INLINE_FUNCTION void physical_flux(const IdealGas& eos, const GasPrimitive& w, int dir, GasFlux& f) {
  double v2 = 0;
  for (int m = 0; m < 3; ++m) v2 += w.u[m] * w.u[m];
  const double un = w.u[dir];
  const double E = eos.energy_per_volume(w.rho, v2, w.p);
  f.mass = w.rho * un;
  for (int m = 0; m < 3; ++m) f.momentum[m] = w.rho * w.u[m] * un;
  f.momentum[dir] += w.p;
  f.energy = (E + w.p) * un;
}

// Flux of the star state on side K (U*_K of Toro eq. 10.39): F_K + S_K (U*_K - U_K).
KOKKOS_INLINE_FUNCTION void star_flux(const IdealGas& eos, const GasPrimitive& w, int dir, double S,
                                      double s_star, GasFlux& f) {
  physical_flux(eos, w, dir, f);
  double v2 = 0;
  for (int m = 0; m < 3; ++m) v2 += w.u[m] * w.u[m];
  const double un = w.u[dir];
  const double E = eos.energy_per_volume(w.rho, v2, w.p);
  const double factor = w.rho * (S - un) / (S - s_star);
  const double u_star[3] = {dir == 0 ? s_star : w.u[0], dir == 1 ? s_star : w.u[1], dir == 2 ? s_star : w.u[2]};
  const double E_star = factor * (E / w.rho + (s_star - un) * (s_star + w.p / (w.rho * (S - un))));
  f.mass += S * (factor - w.rho);
  for (int m = 0; m < 3; ++m) f.momentum[m] += S * (factor * u_star[m] - w.rho * w.u[m]);
  f.energy += S * (E_star - E);
}

// Each side with its own gas (several species: the two sides may differ);
// only gamma is read. The Roe-averaged sound speed takes the Roe average of
// 1/(gamma-1) when the gammas differ. ONE_GAS: eosL is eosR (no test, no
// extra division in the one-gas kernels).
template <bool ONE_GAS = false>
KOKKOS_INLINE_FUNCTION void hllc_flux(const IdealGas& eosL, const IdealGas& eosR, const GasPrimitive& L,
                                      const GasPrimitive& R, int dir, GasFlux& flux, InterfaceState& face) {
  const double cL = eosL.sound_speed(L.rho, L.p);
  const double cR = eosR.sound_speed(R.rho, R.p);
  double v2L = 0, v2R = 0;
  for (int m = 0; m < 3; ++m) {
    v2L += L.u[m] * L.u[m];
    v2R += R.u[m] * R.u[m];
  }
  const double HL = (eosL.energy_per_volume(L.rho, v2L, L.p) + L.p) / L.rho;
  const double HR = (eosR.energy_per_volume(R.rho, v2R, R.p) + R.p) / R.rho;
  // Roe averages for the Einfeldt speeds.
  const double sL = std::sqrt(L.rho), sR = std::sqrt(R.rho);
  const double wl = sL / (sL + sR), wr = 1.0 - wl;
  double v2roe = 0;
  for (int m = 0; m < 3; ++m) {
    const double um = wl * L.u[m] + wr * R.u[m];
    v2roe += um * um;
  }
  const double un_roe = wl * L.u[dir] + wr * R.u[dir];
  const double H_roe = wl * HL + wr * HR;
  const double gm1_roe = ONE_GAS || eosL.gamma == eosR.gamma
                             ? eosL.gamma - 1.0
                             : 1.0 / (wl / (eosL.gamma - 1.0) + wr / (eosR.gamma - 1.0));
  const double c_roe = std::sqrt(fmax(gm1_roe * (H_roe - 0.5 * v2roe), 0.0));
  const double uL = L.u[dir], uR = R.u[dir];
  const double SL = fmin(uL - cL, un_roe - c_roe);
  const double SR = fmax(uR + cR, un_roe + c_roe);
  const double mL = L.rho * (SL - uL), mR = R.rho * (SR - uR);
  const double s_star = (R.p - L.p + mL * uL - mR * uR) / (mL - mR);

  if (SL >= 0.0) {
    physical_flux(eosL, L, dir, flux);
    face = {L.rho, uL, L.p};
  } else if (SR <= 0.0) {
    physical_flux(eosR, R, dir, flux);
    face = {R.rho, uR, R.p};
  } else if (s_star >= 0.0) {
    star_flux(eosL, L, dir, SL, s_star, flux);
    face = {mL / (SL - s_star), s_star, L.p + mL * (s_star - uL)};
  } else {
    star_flux(eosR, R, dir, SR, s_star, flux);
    face = {mR / (SR - s_star), s_star, R.p + mR * (s_star - uR)};
  }
}

// One gas on both sides.
KOKKOS_INLINE_FUNCTION void hllc_flux(const IdealGas& eos, const GasPrimitive& L, const GasPrimitive& R, int dir,
                                      GasFlux& flux, InterfaceState& face) {
  hllc_flux<true>(eos, eos, L, R, dir, flux, face);
}

}  // namespace grainshock::gas
