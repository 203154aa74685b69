#pragma once
// AUSM+-up flux of ONE particle bin through ONE face (dissertation sec. 4.2.3,
// eq. 4.14-4.23; Liou 2006) with the dense-packing modification of Houim &
// Oran (2016) as PHYSICS.md gives it ("Fluxes (Ch. 4.2)").
//
// Equation map (L/R = reconstructed states either side of the face; u is the
// velocity component normal to the face, u[dir]):
//   4.16  c_raw = sqrt((arL cL^2 + arR cR^2)/(arL + arR)),  c12 = c_raw + eps
//         (ar = alpha rho of THIS bin, c = the cell's shared c_s,mix).
//   4.19  M_K = u_K / c12,  Mbar^2 = (uL^2 + uR^2) / (2 c12^2),  f_a = 1.
//   4.20-4.22  M4^{+-}(M), beta = 1/8.
//   4.23  P5^{+-}(M), xi = 3/16 (-4 + 5 f_a^2) = 3/16.
//   4.17  M12 = M4+(ML) + M4-(MR)
//               - 2 Kp/f_a max(1 - sigma Mbar^2, 0) (pR - pL)/((arL+arR+eps) c12^2)
//   4.18  p12 = -Ku f_a c_raw P5+(ML) P5-(MR) (arL + arR)(uR - uL)
//               + P5+(ML) pL + P5-(MR) pR          (c12 - eps == c_raw)
//   4.15  mdot = F + c12 M12 ar_up,  ar_up = arL if M12 >= 0 else arR.
//         NOTE: 4.15 prints (c12 + eps) although 4.16 already adds eps; with
//         c = 0 (Theta = 0) that would give mdot = 2 u ar. Here eps enters
//         once, through c12 (lead's design; see "uniform velocity" below).
//   4.14  F_mass = mdot,  F_mom = mdot u_up + p12 e_dir,  F_pte = mdot E_up,
//         F_int = mdot e_up,  with Psi_up = Psi_L if mdot >= 0 else Psi_R.
//   Dense packing (PHYSICS.md / blastFoam guide):
//     alpha_M = max(alpha_s,L, alpha_s,R)  (TOTAL solids fractions),
//     zeta = (alpha_M - alpha_c)/(alpha_max - alpha_c) if alpha_M > alpha_c else 0,
//     G = max(2(1 - D zeta^2), 0),  Kp = 0.25 + 0.75(1 - G/2),
//     Ku = 0.75 + 0.25(1 - G/2),  sigma = 0.75 G/2,
//     F = c_raw [1 + |M12|(1 - G/2)] (alpha_M/alpha_max) (arL - arR)/2.
//   modification_G = false -> G = 2 (dilute Kp = 0.25, Ku = 0.75,
//   sigma = 0.75; also in F);  dissipation_F = false -> F = 0.
//   F_from_friction_onset = true (the deck's default): F only on faces
//   with alpha_M > alpha_c, where friction acts on a side and G departs from
//   2 (docs/model.md, "Dense-packing flux at a layer's free surface": at any
//   alpha, F diffuses a resting layer's top upward at the compaction speed
//   of its settling Theta).
//
// Exact forms used (algebraically identical to 4.20-4.23, checked against the
// literal polynomials in tests/unit/test_ausm_flux.cpp):
//   M4^{+-}(M) = M/2 +- h(M),  h = |M|/2 (|M| >= 1),
//                              h = (M^2+1)/4 + beta (M^2-1)^2 (|M| < 1);
//   P5^{+-}(M) = 1/2 +- g(M),  g = sign(M)/2 (|M| >= 1),
//                              g = (3M - M^3)/4 + xi M (M^2-1)^2 (|M| < 1).
// Because h is even and g odd, the sums M4+(M)+M4-(M) = M and
// P5+(M)+P5-(M) = 1 hold by construction. The advection velocity
// U12 = c12 M12 is evaluated as
//   U12 = (uL + uR)/2 + c12 (h(ML) - h(MR)) + c12 * (pressure-diffusion term),
// (c12 ML == uL exactly in exact arithmetic), and
//   p12 = (pL + pR)/2 + g(ML) pL - g(MR) pR - (velocity-diffusion term).
// Uniform velocity: with uL == uR == u and pL == pR, U12 == u and p12 == p
// bit-for-bit, in BOTH the subsonic and the supersonic branch, so with F = 0
// (c = 0, or F off, or equal ar) mdot == u * ar_up exactly and
// alpha_face * u_face == mdot / rho_material: the solids volume flux and the
// alpha_g = 1 - sum alpha_face the gas side uses agree, which preserves a
// uniform p, u state across a volume-fraction jump.
//
// Absent bins (alpha_rho <= 0 on both sides) return all-zero fluxes and face
// values; negative alpha / alpha_rho (truncation error) are read as 0.
// c_mix = 0 (Theta = 0) gives c12 = eps, huge M (supersonic branch) and no
// NaN: the velocity-diffusion term and F carry c_raw = 0.

#include <Kokkos_Core.hpp>

#include <cmath>

#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {
namespace granular {

// Constants of sec. 4.2.3.
constexpr double kAusmEps = 1e-10;            // eq. 4.15-4.16 epsilon
constexpr double kAusmBeta = 0.125;           // eq. 4.22
constexpr double kAusmFa = 1.0;               // eq. 4.19
constexpr double kAusmXi =                    // eq. 4.23: 3/16 (-4 + 5 f_a^2)
    3.0 / 16.0 * (-4.0 + 5.0 * kAusmFa * kAusmFa);

// One side of the face, for one bin. u[] is the full velocity vector;
// u[dir] is the normal component. c_mix, alpha_solid_total and alpha_max are
// per-cell mixture quantities shared by all bins of that cell.
struct AusmSide {
  double alpha = 0.0;              // this bin's volume fraction
  double alpha_rho = 0.0;          // this bin's alpha * rho (kg/m^3)
  double u[3] = {0.0, 0.0, 0.0};   // this bin's velocity (m/s)
  double pte_specific = 0.0;       // E = 3/2 Theta (J/kg)
  double e_specific = 0.0;         // e = Cv T (J/kg)
  double p_total = 0.0;            // this bin's p_s,tot incl. friction (Pa)
  double c_mix = 0.0;              // the cell's mixture compaction speed (m/s)
  double alpha_solid_total = 0.0;  // sum over all bins of alpha (the cell's)
  double alpha_max = 0.65;         // the cell's mixture max packing (Yu-Standish)
};

// Switches and constants of the dense-packing modification. The maximum
// packing is taken from the sides (AusmSide::alpha_max), not from here: with
// polydisperse bins it varies from cell to cell. The face value is
// min(alpha_max,L, alpha_max,R) (the more dissipative choice; with one
// alpha_max everywhere this is PHYSICS.md's formula unchanged).
struct DensePacking {
  bool dissipation_F = true;   // extra mass-flux dissipation F
  bool modification_G = true;  // G-dependent Kp, Ku, sigma (else dilute, G = 2)
  double alpha_c = 0.5;        // friction onset
  double D = 1.0;
  bool F_from_friction_onset = false;  // F only where alpha_M > alpha_c; false: at any alpha (literal)
};

struct AusmFaceFlux {
  double mass = 0.0;                        // mdot (kg/m^2/s)
  double momentum[3] = {0.0, 0.0, 0.0};     // mdot u_up + p12 e_dir
  double pte = 0.0;                         // mdot E_up
  double internal = 0.0;                    // mdot e_up
  double alpha_face = 0.0;  // this bin's alpha, upwinded like alpha rho in mdot
  double u_face = 0.0;      // normal velocity, upwinded like Psi (sign of mdot)
  double u_advect = 0.0;    // U12 = c12 M12: mdot = U12 ar_up + F
  double p_face = 0.0;      // p12 of eq. 4.18 (already inside momentum[dir])
  double dissipation = 0.0; // F, the dense-packing part of mdot (kg/m^2/s)
};

struct AusmCoefficients {
  double G, Kp, Ku, sigma;
  double F_weight;  // 0 at alpha_M <= alpha_c with F_from_friction_onset, else 1
};

namespace ausm_detail {

// Even part h of the split Mach polynomials: M4^{+-}(M) = M/2 +- h(M).
// Both branches are evaluated and one selected, so that a row of faces runs
// on the vector lanes (also in the functions below).
KOKKOS_FORCEINLINE_FUNCTION double m4_even(double M) {
  const double a = detail::dabs(M);
  const double m2 = M * M;
  const double q = m2 - 1.0;
  const double subsonic = 0.25 * (m2 + 1.0) + kAusmBeta * q * q;  // eq. 4.21-4.22
  return a >= 1.0 ? 0.5 * a : subsonic;                           // M1 of eq. 4.20
}

// Odd part g of the split pressure polynomials: P5^{+-}(M) = 1/2 +- g(M).
KOKKOS_FORCEINLINE_FUNCTION double p5_odd(double M) {
  const double m2 = M * M;
  const double q = m2 - 1.0;
  const double subsonic = 0.25 * M * (3.0 - m2) + kAusmXi * M * q * q;  // eq. 4.23
  // M1+/M = 1, M1-/M = 0
  return M >= 1.0 ? 0.5 : M <= -1.0 ? -0.5 : subsonic;
}

// v where the bin is present on a side of the face, else 0.
KOKKOS_FORCEINLINE_FUNCTION double kept_if(bool present, double v) { return present ? v : 0.0; }

}  // namespace ausm_detail

KOKKOS_INLINE_FUNCTION double ausm_m4_plus(double M) { return 0.5 * M + ausm_detail::m4_even(M); }
KOKKOS_INLINE_FUNCTION double ausm_m4_minus(double M) { return 0.5 * M - ausm_detail::m4_even(M); }
KOKKOS_INLINE_FUNCTION double ausm_p5_plus(double M) { return 0.5 + ausm_detail::p5_odd(M); }
KOKKOS_INLINE_FUNCTION double ausm_p5_minus(double M) { return 0.5 - ausm_detail::p5_odd(M); }

// G, Kp, Ku, sigma of the dense-packing modification for the face's
// alpha_M (max total solids fraction either side) and alpha_max.
KOKKOS_FORCEINLINE_FUNCTION AusmCoefficients ausm_dense_coefficients(
    double alpha_M, double alpha_max, const DensePacking& dp) {
  // Without the modification D = 0 gives G = 2 exactly (the dilute
  // limit): a branch here, even on a switch of the whole run, keeps GCC from
  // vectorising a row of faces.
  const double D = dp.modification_G ? dp.D : 0.0;
  const double zeta = alpha_M > dp.alpha_c
                          ? (alpha_M - dp.alpha_c) / detail::dmax(alpha_max - dp.alpha_c, 1e-12)
                          : 0.0;
  const double G = detail::dmax(2.0 * (1.0 - D * zeta * zeta), 0.0);
  const double h = 1.0 - 0.5 * G;
  AusmCoefficients k;
  k.G = G;
  k.Kp = 0.25 + 0.75 * h;
  k.Ku = 0.75 + 0.25 * h;
  k.sigma = 0.75 * 0.5 * G;
  k.F_weight = dp.F_from_friction_onset && !(alpha_M > dp.alpha_c) ? 0.0 : 1.0;
  return k;
}

// Branch-free: an absent bin's arithmetic runs on a guarded denominator and
// its result is replaced by zeros at the end, so the values are those of the
// early-return form and a row of faces vectorises.
KOKKOS_FORCEINLINE_FUNCTION void ausm_up_flux(const AusmSide& L, const AusmSide& R, int dir,
                                         const DensePacking& dp, AusmFaceFlux& out) {
  const double arL = detail::nonneg(L.alpha_rho);
  const double arR = detail::nonneg(R.alpha_rho);
  const double ar_sum = arL + arR;
  const bool present = ar_sum > 0.0;  // else: bin absent on both sides, exactly zero flux
  const double ar_weight = present ? ar_sum : 1.0;

  const double uL = L.u[dir], uR = R.u[dir];
  const double pL = L.p_total, pR = R.p_total;

  // eq. 4.16, weighted by this bin's alpha rho.
  const double cL = detail::nonneg(L.c_mix), cR = detail::nonneg(R.c_mix);
  const double c_raw = sqrt((arL * cL * cL + arR * cR * cR) / ar_weight);
  const double c12 = c_raw + kAusmEps;

  // eq. 4.19
  const double ML = uL / c12, MR = uR / c12;
  const double Mbar2 = (uL * uL + uR * uR) / (2.0 * c12 * c12);

  // Dense-packing coefficients.
  const double alpha_M = detail::nonneg(detail::dmax(L.alpha_solid_total, R.alpha_solid_total));
  const double alpha_max = detail::dmin(L.alpha_max, R.alpha_max);
  const AusmCoefficients k = ausm_dense_coefficients(alpha_M, alpha_max, dp);

  // eq. 4.17, times c12 (advection velocity U12 = c12 M12).
  const double pdiff = -2.0 * (k.Kp / kAusmFa) * detail::dmax(1.0 - k.sigma * Mbar2, 0.0) * (pR - pL) /
                       ((ar_sum + kAusmEps) * c12);
  const double U12 = 0.5 * (uL + uR) + c12 * (ausm_detail::m4_even(ML) - ausm_detail::m4_even(MR)) + pdiff;
  const double M12 = U12 / c12;

  // eq. 4.18
  const double gL = ausm_detail::p5_odd(ML), gR = ausm_detail::p5_odd(MR);
  const double p12 = 0.5 * (pL + pR) + gL * pL - gR * pR -
                     k.Ku * kAusmFa * c_raw * (0.5 + gL) * (0.5 - gR) * ar_sum * (uR - uL);

  // Extra dissipation F (HO16 / PHYSICS.md); c_raw = 0 -> F = 0.
  const bool dissipating = dp.dissipation_F && c_raw > 0.0 && alpha_max > 0.0;  // alpha_M >= 0 (nonneg)
  const double F = dissipating ? k.F_weight * c_raw * (1.0 + detail::dabs(M12) * (1.0 - 0.5 * k.G)) *
                                     (alpha_M / (alpha_max > 0.0 ? alpha_max : 1.0)) * 0.5 * (arL - arR)
                               : 0.0;

  // eq. 4.15: alpha rho (and alpha_face) upwinded by the sign of M12.
  const bool up_left = M12 >= 0.0;
  const double ar_up = up_left ? arL : arR;
  const double mdot = U12 * ar_up + F;

  // eq. 4.14: Psi upwinded by the sign of mdot.
  const bool psi_left = mdot >= 0.0;
  using ausm_detail::kept_if;
  out.mass = kept_if(present, mdot);
  for (int m = 0; m < 3; ++m) out.momentum[m] = kept_if(present, mdot * (psi_left ? L.u[m] : R.u[m]));
  out.momentum[dir] = kept_if(present, out.momentum[dir] + p12);
  out.pte = kept_if(present, mdot * (psi_left ? L.pte_specific : R.pte_specific));
  out.internal = kept_if(present, mdot * (psi_left ? L.e_specific : R.e_specific));
  out.alpha_face = kept_if(present, detail::nonneg(up_left ? L.alpha : R.alpha));
  out.u_face = kept_if(present, psi_left ? uL : uR);
  out.u_advect = kept_if(present, U12);
  out.p_face = kept_if(present, p12);
  out.dissipation = kept_if(present, F);
}

// Signal speed of the dense-packing dissipation F in a cell, for the time
// step. F adds lambda (arL - arR)/2 to the mass flux, lambda =
// c [1 + |M|(1 - G/2)] alpha_s/alpha_max, on top of AUSM's own dissipation,
// so the bin's signal rate is |u| + c + lambda (numerics/cfl.hpp): in a
// packed bed at rest lambda ~ c, moving (G = 0) lambda ~ c + |u|. Counting
// only max(c, lambda) left a standing grid-scale oscillation in a frictional
// bed at CFL 0.8 (tests/verification: FrictionalCompactionShockSpeed...).
// The cell's own alpha_s stands in for the face's max of both sides.
KOKKOS_INLINE_FUNCTION double dense_packing_speed(double c, double u_normal, double alpha_solid_total,
                                                  double alpha_max, const DensePacking& dp) {
  if (!dp.dissipation_F || !(c > 0.0) || !(alpha_max > 0.0)) return 0.0;
  const double a = detail::nonneg(alpha_solid_total);
  const AusmCoefficients k = ausm_dense_coefficients(a, alpha_max, dp);
  return k.F_weight * (c + detail::dabs(u_normal) * (1.0 - 0.5 * k.G)) * (a / alpha_max);
}

}  // namespace granular
}  // namespace grainshock
