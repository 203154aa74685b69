#pragma once
// Gas-particle drag, Gidaspow (dissertation eq. 3.39-3.42), and
// particle-particle drag, Syamlal symmetric model with the optional Gera term
// (eq. 5.3-5.4, which supersede 3.46).

#include <Kokkos_Core.hpp>

#include "grainshock/core/vector_math.hpp"

#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {
namespace granular {

// Gidaspow/Wen-Yu switch: gas fraction below which Ergun is used (3.40).
constexpr double kGidaspowAlphaSwitch = 0.8;
// Effective Reynolds number alpha_g Re above which Cd = 0.44 (3.41).
constexpr double kCdReSwitch = 1000.0;
// Floor on alpha_g Re in the bare Cd (which is ~24/Re): finite at Re = 0.
constexpr double kReFloor = 1e-30;

// Particle Reynolds number, eq. 3.42 / 3.53 (no alpha_g in it).
KOKKOS_FORCEINLINE_FUNCTION double particle_reynolds(double rho_g, double slip,
                                                double d, double mu_g) {
  return rho_g * detail::dabs(slip) * d / mu_g;
}

// Cd * (alpha_g Re): the product is finite at Re = 0 (-> 24, Stokes), so the
// exchange coefficient never forms 0 * inf.
// Correction (PHYSICS.md): 3.41 prints "0.44 if alpha_g Re <= 1000"; the
// Schiller-Naumann / 0.44 switch is Cd = 0.44 for alpha_g Re >= 1000.
// Branch-free (both sides taken, one selected), as are the voidage factor
// and the exchange coefficient below: so the source kernel's rows can put
// them on the vector lanes.
KOKKOS_FORCEINLINE_FUNCTION double gidaspow_cd_times_re(double re_eff) {
  const double r = detail::nonneg(re_eff);
  const double r0687 = pow_of_nonneg_base(r, 0.687);
  const double schiller_naumann = 24.0 * (1.0 + 0.15 * (r > 0.0 ? r0687 : 0.0));
  return r >= kCdReSwitch ? 0.44 * r : schiller_naumann;
}

// Drag coefficient Cd(alpha_g Re), eq. 3.41 (corrected switch).
KOKKOS_INLINE_FUNCTION double gidaspow_drag_coefficient(double re_eff) {
  const double r = detail::dmax(re_eff, kReFloor);
  if (r >= kCdReSwitch) return 0.44;
  return 24.0 / r * (1.0 + 0.15 * pow(r, 0.687));
}

// Gas-solid exchange coefficient K_gm (kg m^-3 s^-1), eq. 3.40, with
// f_drag,gm = K_gm (v_m - v_g) (3.39). `slip` = |v_m - v_g|.
// Wen-Yu branch (alpha_g >= 0.8), written through Cd*(alpha_g Re):
//   0.75 Cd rho_g alpha_g alpha_m |dv| / (d alpha_g^2.65)
//   = 0.75 [Cd alpha_g Re] mu_g alpha_m / (d^2 alpha_g^2.65).
// Ergun branch (alpha_g < 0.8):
//   150 alpha_m (1 - alpha_g) mu_g / (alpha_g d^2) + 1.75 rho_g alpha_m |dv| / d.
// Choice: the text writes alpha_{s,m}^2 in the Ergun viscous term; for one
// bin alpha_m (1 - alpha_g) = alpha_m^2 is the same, but alpha_m^2 makes the
// total drag depend on how one size is split into bins (two identical
// half-bins would feel half the viscous drag). Ergun's term scales with the
// bed's total solids fraction, so alpha_m * alpha_s,total is used (as MFiX
// does for its multi-phase Gidaspow). The 0.8 switch is discontinuous in the
// original model and is kept so.
// alpha_g is floored only in the Ergun 1/alpha_g (valid states have
// alpha_g >= 1 - alpha_max).
// alpha_g^2.65 of the Wen-Yu branch (1 where Ergun applies). It depends on
// the cell only, so a caller with several bins takes it once per cell and
// passes it to the overload below.
KOKKOS_FORCEINLINE_FUNCTION double gidaspow_voidage_factor(double alpha_g) {
  const double wen_yu = pow(alpha_g, 2.65);
  return alpha_g >= kGidaspowAlphaSwitch ? wen_yu : 1.0;
}

// The Ergun branch alone, for a caller that knows its cells have
// alpha_g < 0.8: the Wen-Yu branch's two pow are then not needed.
KOKKOS_FORCEINLINE_FUNCTION double ergun_exchange_coefficient(
    double alpha_g, double alpha_m, double rho_g, double mu_g, double d,
    double slip) {
  const double am = detail::nonneg(alpha_m);
  const double v = detail::dabs(slip);
  const double ag = detail::dmax(alpha_g, kAlphaGasFloor);
  const double as_tot = detail::nonneg(1.0 - alpha_g);
  const double ergun = 150.0 * am * as_tot * mu_g / (ag * d * d) + 1.75 * rho_g * am * v / d;
  return am == 0.0 ? 0.0 : ergun;
}

KOKKOS_FORCEINLINE_FUNCTION double gidaspow_exchange_coefficient(
    double alpha_g, double voidage_factor, double alpha_m, double rho_g,
    double mu_g, double d, double slip) {
  const double am = detail::nonneg(alpha_m);
  const double v = detail::dabs(slip);
  const double re_eff = alpha_g * particle_reynolds(rho_g, v, d, mu_g);
  const double wen_yu = 0.75 * gidaspow_cd_times_re(re_eff) * mu_g * am / (d * d * voidage_factor);
  const double ergun = ergun_exchange_coefficient(alpha_g, alpha_m, rho_g, mu_g, d, slip);
  const double K = alpha_g >= kGidaspowAlphaSwitch ? wen_yu : ergun;
  return am == 0.0 ? 0.0 : K;
}

KOKKOS_INLINE_FUNCTION double gidaspow_exchange_coefficient(
    double alpha_g, double alpha_m, double rho_g, double mu_g, double d,
    double slip) {
  return gidaspow_exchange_coefficient(
      alpha_g, gidaspow_voidage_factor(alpha_g), alpha_m, rho_g, mu_g, d, slip);
}

// Syamlal symmetric particle-particle exchange coefficient K_lm, eq. 5.3/5.4:
//   K_lm = 3(1+e)(pi/2 + C_fr pi^2/8) a_l rho_l a_m rho_m (d_l+d_m)^2 g0_lm
//          |v_l - v_m| / (2 pi (rho_l d_l^3 + rho_m d_m^3)) + S_coef P_c.
// Correction (PHYSICS.md): 3.46 lacks the leading factor 3.
// The Gera term's P_c is passed in: the text calls it the granular
// (collisional) pressure, while MFiX's Gera term uses its plastic pressure
// P*; the caller decides (default S_coef = 0 makes it irrelevant).
// C_fr = 0 in the text.
KOKKOS_INLINE_FUNCTION double syamlal_drag_coefficient(
    double alpha_l, double rho_l, double d_l, double alpha_m, double rho_m,
    double d_m, double g0_lm, double e_lm, double slip, double C_fr = 0.0,
    double S_coef = 0.0, double P_c = 0.0) {
  const double al = detail::nonneg(alpha_l);
  const double am = detail::nonneg(alpha_m);
  const double dsum = d_l + d_m;
  const double k = 3.0 * (1.0 + e_lm) * (0.5 * kPi + C_fr * kPi * kPi / 8.0) *
                   al * rho_l * am * rho_m * dsum * dsum * g0_lm *
                   detail::dabs(slip) /
                   (2.0 * kPi *
                    (rho_l * d_l * d_l * d_l + rho_m * d_m * d_m * d_m));
  return k + S_coef * P_c;
}

}  // namespace granular
}  // namespace grainshock
