#pragma once
// Mixture granular compaction (sound) speed shared by all bins,
// dissertation eq. 3.28-3.36.

#include <Kokkos_Core.hpp>
#include "grainshock/core/vector_math.hpp"

#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/physics/granular/friction.hpp"

namespace grainshock {
namespace granular {

// Floor on 1 - (alpha/alpha_max)^{1/3} in eq. 3.35: keeps g0_mix <= 1e12 if a
// state reaches alpha_max (friction, not this, is what stops compaction).
constexpr double kG0MixDenFloor = 1e-12;

// Mixture RDF used only for the compaction speed, eq. 3.35:
//   1/g0_mix = 1 - (alpha_mix/alpha_max)^{1/3},
// and alpha_mix * g0'_mix with g0' from eq. 3.32, written as
//   alpha g0' = g0^2 (alpha/alpha_max)^{1/3} / 3
// because 3.32's (alpha_max/alpha)^{2/3} is singular at alpha = 0 while the
// product alpha g0' (all that 3.31 needs) goes to 0. Both from one cube
// root: the compaction speed needs both in every cell.
struct MixtureCompactionRdf {
  double g0, alpha_g0prime;
};
KOKKOS_INLINE_FUNCTION MixtureCompactionRdf mixture_compaction_rdf(double alpha_mix, double alpha_max) {
  const double r = cbrt(detail::nonneg(alpha_mix) / alpha_max);
  const double g0 = 1.0 / detail::dmax(1.0 - r, kG0MixDenFloor);
  return {g0, g0 * g0 * r / 3.0};
}
KOKKOS_INLINE_FUNCTION double g0_mix_compaction(double alpha_mix, double alpha_max) {
  return mixture_compaction_rdf(alpha_mix, alpha_max).g0;
}
KOKKOS_INLINE_FUNCTION double alpha_g0prime_mix(double alpha_mix, double alpha_max) {
  return mixture_compaction_rdf(alpha_mix, alpha_max).alpha_g0prime;
}

// Kinetic-collisional part of eq. 3.29, Theta (A + 2/3 A^2 + alpha B), for
// mixture averages alpha_mix, Theta_mix (3.30-3.32, 3.35):
//   A = 1 + 2(1+e) alpha g0,  alpha B = 2(1+e)(alpha g0 + alpha^2 g0').
// (3.29 follows from 3.28 applied to p = alpha rho Theta A; note 3.28's
// second derivative is dP/dTheta at fixed alpha - the text prints
// "|_alpha_mix" on a d/dalpha, which is garbled.)
KOKKOS_INLINE_FUNCTION double collisional_compaction_speed_sq(
    double alpha_mix, double theta_mix, double e, double alpha_max) {
  const double a = detail::nonneg(alpha_mix);
  const MixtureCompactionRdf rdf = mixture_compaction_rdf(a, alpha_max);
  const double g0 = rdf.g0;
  const double A = 1.0 + 2.0 * (1.0 + e) * a * g0;
  const double aB = 2.0 * (1.0 + e) * (a * g0 + a * rdf.alpha_g0prime);
  return detail::nonneg(theta_mix) * (A + (2.0 / 3.0) * A * A + aB);
}

// c_fric^2 = (1/rho_mix) dP_fric,mix/dalpha_mix (PHYSICS.md; eq. 3.28-3.29).
KOKKOS_INLINE_FUNCTION double friction_compaction_speed_sq(
    double alpha_mix, double rho_mix, double alpha_max,
    const FrictionParams& fp) {
  if (!(rho_mix > 0.0)) return 0.0;
  return friction_pressure_mixture_derivative(alpha_mix, alpha_max, fp) /
         rho_mix;
}

// c_s,mix^2, eq. 3.29, from the bins' alpha, rho (material density) and
// Theta with the averages 3.33, 3.34, 3.36. No solids (alpha_mix == 0)
// returns 0; the flux's epsilon rule (4.15-4.16) handles c = 0.
KOKKOS_INLINE_FUNCTION double mixture_compaction_speed_sq(
    const double* alpha, const double* rho, const double* theta, int nbins,
    double e, double alpha_max, const FrictionParams& fp) {
  double a_mix = 0.0, arho = 0.0, arho_theta = 0.0;
  for (int m = 0; m < nbins; ++m) {
    const double a = detail::nonneg(alpha[m]);
    a_mix += a;                                        // 3.33
    arho += a * rho[m];
    arho_theta += a * rho[m] * detail::nonneg(theta[m]);
  }
  // Branch-free, as the rest of the closures: without solids the averages
  // are formed from harmless values and selected away.
  // (arho > 0 alone: material densities are positive, so it implies a_mix >
  // 0, and with one bin GCC turned the pair of tests into a select of the
  // invariant density, which it cannot put on the vector lanes.)
  const bool solids = arho > 0.0;
  const double rho_mix = solids ? arho / a_mix : 1.0;          // 3.34
  const double theta_mix = solids ? arho_theta / arho : 0.0;   // 3.36
  const double c2 = collisional_compaction_speed_sq(a_mix, theta_mix, e, alpha_max) +
                    friction_compaction_speed_sq(a_mix, rho_mix, alpha_max, fp);
  return solids ? c2 : 0.0;
}

KOKKOS_INLINE_FUNCTION double mixture_compaction_speed(
    const double* alpha, const double* rho, const double* theta, int nbins,
    double e, double alpha_max, const FrictionParams& fp) {
  return sqrt(mixture_compaction_speed_sq(alpha, rho, theta, nbins, e,
                                          alpha_max, fp));
}

}  // namespace granular
}  // namespace grainshock
