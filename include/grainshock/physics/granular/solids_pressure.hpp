#pragma once
// Kinetic-collisional solids pressure (dissertation eq. 3.12-3.20).
// Friction (3.21-3.22) is separate: see friction.hpp.

#include <Kokkos_Core.hpp>

#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/physics/granular/pair_restitution.hpp"
#include "grainshock/physics/granular/radial_distribution.hpp"

namespace grainshock {
namespace granular {

// Monodisperse solids pressure, eq. 3.12: p_s = a rho Theta [1 + 2(1+e) a g0].
KOKKOS_INLINE_FUNCTION double solids_pressure_mono(double alpha, double rho,
                                                   double theta, double e,
                                                   double g0) {
  const double a = detail::nonneg(alpha);
  return a * rho * detail::nonneg(theta) * (1.0 + 2.0 * (1.0 + e) * a * g0);
}

// Collisional pressure between bins l and m, eq. 3.14 with 3.16-3.20.
//
// Evaluated in scaled variables so that nothing under- or overflows for
// 1 um grains (m ~ 1e-15 kg) or Theta -> 0:
//   mu_k = m_k/m0 (mass fractions of the pair), tau_k = Theta_k/T,
//   T = Theta_l + Theta_m.
// Every mass and temperature ratio in 3.14/3.20 is then O(1) and
//   n_l n_m m0 = 6 a_l a_m (rho_l d_l^3 + rho_m d_m^3) / (pi d_l^3 d_m^3),
// so 3.14 becomes
//   P = 2(1+e) d_lm^3 g0 a_l a_m (rho_l d_l^3 + rho_m d_m^3)/(d_l^3 d_m^3)
//       * T * mu_l mu_m tau_l tau_m / D1 * (tau_l tau_m / D1)^{3/2}
//       * (1 - 3 Delta + 6 Delta^2 - 10 Delta^3),   D1 = mu_l^2 tau_l + mu_m^2 tau_m.
// P -> 0 continuously (like Theta^{5/2}) when either Theta -> 0, and
// T == 0 or tau_l tau_m == 0 returns exactly 0 rather than 0/0.
//
// Note (model, not code): |Delta| <= 1 and the cubic is negative for
// Delta > ~0.44 (e.g. equal Theta, mass ratio > ~10), so one bin's
// P_c,lm can be negative; the pair sum P_c,lm + P_c,ml (cubic sum
// 2 + 12 Delta^2) is always >= 0. This is the text's formula, kept as is.
KOKKOS_INLINE_FUNCTION double collisional_pressure_pair(
    double alpha_l, double rho_l, double d_l, double theta_l, double alpha_m,
    double rho_m, double d_m, double theta_m, double g0_lm, double e) {
  const double al = detail::nonneg(alpha_l);
  const double am = detail::nonneg(alpha_m);
  const double tl = detail::nonneg(theta_l);
  const double tm = detail::nonneg(theta_m);
  const double T = tl + tm;
  // Branch-free (measured faster in the closures than the early returns): with
  // T > 0 every factor below is finite, and a_l a_m = 0 or tau_l tau_m = 0
  // give exactly 0 through the products; T = 0 is formed from a harmless T
  // and selected away at the end.
  const bool has_temperature = T > 0.0;
  const double T_safe = has_temperature ? T : 1.0;
  const double taul = tl / T_safe;
  const double taum = tm / T_safe;
  const double tt = taul * taum;

  const double vl = rho_l * d_l * d_l * d_l;  // 6 m_l / pi
  const double vm = rho_m * d_m * d_m * d_m;
  const double mul = vl / (vl + vm);
  const double mum = vm / (vl + vm);

  const double D1 = mul * mul * taul + mum * mum * taum;  // > 0 since T > 0
  const double bracket = tt / D1;
  const double delta_den =
      sqrt(mul * mul * taul * taul + mum * mum * taum * taum +
           tt * (mul * mul + mum * mum));
  const double Delta = (mul * taul - mum * taum) / delta_den;
  const double poly =
      1.0 - 3.0 * Delta + 6.0 * Delta * Delta - 10.0 * Delta * Delta * Delta;

  const double dlm = 0.5 * (d_l + d_m);
  const double dl3 = d_l * d_l * d_l;
  const double dm3 = d_m * d_m * d_m;
  const double pref = 2.0 * (1.0 + e) * dlm * dlm * dlm * g0_lm * al * am *
                      (vl + vm) / (dl3 * dm3);
  const double p = pref * T * (mul * mum * tt / D1) * bracket * sqrt(bracket) * poly;
  return has_temperature ? p : 0.0;
}

// Polydisperse solids pressure of bin l, eq. 3.13:
//   P_s,l = a_l rho_l Theta_l + sum_m P_c,lm,
// with g0_lm from the selected RDF (Lebowitz 3.15 by default) and the pair
// restitution e_lm of pair_restitution.hpp from the bins' own e. NB > 0
// fixes the count (nbins is then NB) and unrolls the pair loop, which a
// kernel on the vector lanes needs (GCC leaves it rolled from 3 bins on).
template <int NB = 0>
KOKKOS_INLINE_FUNCTION double solids_pressure_poly(
    int l, const double* alpha, const double* rho, const double* d,
    const double* theta, int nbins, const double* e,
    RdfModel rdf = RdfModel::Lebowitz) {
  const double ag = rdf_gas_fraction(total_solids_fraction(alpha, nbins));
  const double S = sum_alpha_over_d(alpha, d, nbins);
  double p = detail::nonneg(alpha[l]) * rho[l] * detail::nonneg(theta[l]);
  for_each_bin_of<NB>(nbins, [&](const int m) {
    const double g0 = radial_distribution(rdf, ag, S, d[l], d[m]);
    p += collisional_pressure_pair(alpha[l], rho[l], d[l], theta[l], alpha[m],
                                   rho[m], d[m], theta[m], g0, pair_restitution(e[l], e[m]));
  });
  return p;
}

// The same with one e for every pair (the dissertation's case).
KOKKOS_INLINE_FUNCTION double solids_pressure_poly(
    int l, const double* alpha, const double* rho, const double* d,
    const double* theta, int nbins, double e,
    RdfModel rdf = RdfModel::Lebowitz) {
  double each[kMaxBins];
  for (int m = 0; m < nbins; ++m) each[m] = e;
  return solids_pressure_poly(l, alpha, rho, d, theta, nbins, each, rdf);
}

// Sum over bins of eq. 3.13 (the mixture's kinetic-collisional pressure).
KOKKOS_INLINE_FUNCTION double solids_pressure_poly_total(
    const double* alpha, const double* rho, const double* d,
    const double* theta, int nbins, double e,
    RdfModel rdf = RdfModel::Lebowitz) {
  double p = 0.0;
  for (int l = 0; l < nbins; ++l)
    p += solids_pressure_poly(l, alpha, rho, d, theta, nbins, e, rdf);
  return p;
}

}  // namespace granular
}  // namespace grainshock
