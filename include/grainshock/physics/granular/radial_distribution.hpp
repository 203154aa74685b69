#pragma once
// Radial distribution functions at contact, g0 (dissertation eq. 3.15, 5.5-5.7).

#include <Kokkos_Core.hpp>

#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {
namespace granular {

enum class RdfModel : int {
  Lebowitz = 0,          // eq. 3.15 / 5.5 (the dissertation's choice)
  CarnahanStarling = 1,  // eq. 5.7, in its polydisperse (BMCSL) form
};

// xi_2-like sum  S = sum_q alpha_q / d_q  that both RDFs need; d_q > 0 is a
// bin property, so only alpha needs the non-negativity guard.
KOKKOS_INLINE_FUNCTION double sum_alpha_over_d(const double* alpha,
                                               const double* d, int nbins) {
  double s = 0.0;
  for (int q = 0; q < nbins; ++q) s += detail::nonneg(alpha[q]) / d[q];
  return s;
}

// Gas fraction seen by the RDFs; floored so that 1/alpha_g^n stays finite
// even for an (invalid) alpha_t >= 1.
KOKKOS_FORCEINLINE_FUNCTION double rdf_gas_fraction(double alpha_t) {
  return detail::dmax(1.0 - alpha_t, kAlphaGasFloor);
}

// Lebowitz (1964) g0_lm, eq. 3.15, from precomputed alpha_g and
// S = sum_q alpha_q/d_q (lets a caller reuse the sums for all (l,m) pairs).
KOKKOS_INLINE_FUNCTION double lebowitz_g0(double alpha_g, double sum_a_over_d,
                                          double d_l, double d_m) {
  const double ag = detail::dmax(alpha_g, kAlphaGasFloor);
  return 1.0 / ag + 3.0 * d_l * d_m / (ag * ag * (d_l + d_m)) * sum_a_over_d;
}

// Lebowitz g0_lm for bins l, m of an M-bin mixture (eq. 3.15).
KOKKOS_INLINE_FUNCTION double lebowitz_g0(const double* alpha, const double* d,
                                          int nbins, int l, int m) {
  const double ag = rdf_gas_fraction(total_solids_fraction(alpha, nbins));
  return lebowitz_g0(ag, sum_alpha_over_d(alpha, d, nbins), d[l], d[m]);
}

// One-bin Lebowitz form, eq. 5.6 (3.15 with d_l = d_m = d, M = 1).
KOKKOS_INLINE_FUNCTION double lebowitz_g0_single(double alpha_s) {
  const double ag = rdf_gas_fraction(detail::nonneg(alpha_s));
  return 1.0 / ag + 1.5 * detail::nonneg(alpha_s) / (ag * ag);
}

// Carnahan-Starling, eq. 5.7 (single size).
KOKKOS_INLINE_FUNCTION double carnahan_starling_g0(double alpha_s) {
  const double a = detail::nonneg(alpha_s);
  const double ag = rdf_gas_fraction(a);
  return 1.0 / ag + 1.5 * a / (ag * ag) + 0.5 * a * a / (ag * ag * ag);
}

// Carnahan-Starling option for M bins: the Boublik-Mansoori-Carnahan-
// Starling-Leland contact value. The text gives only the one-size form 5.7;
// this is the standard mixture extension (Lebowitz's 3.15 plus the CS third
// term) and reduces to 5.7 for one size:
//   g0_lm = 1/ag + 3 dl dm S/(ag^2 (dl+dm)) + 2 (dl dm S/(dl+dm))^2 / ag^3.
KOKKOS_INLINE_FUNCTION double carnahan_starling_g0(double alpha_g,
                                                   double sum_a_over_d,
                                                   double d_l, double d_m) {
  const double ag = detail::dmax(alpha_g, kAlphaGasFloor);
  const double h = d_l * d_m / (d_l + d_m) * sum_a_over_d;
  return 1.0 / ag + 3.0 * h / (ag * ag) + 2.0 * h * h / (ag * ag * ag);
}

KOKKOS_INLINE_FUNCTION double carnahan_starling_g0(const double* alpha,
                                                   const double* d, int nbins,
                                                   int l, int m) {
  const double ag = rdf_gas_fraction(total_solids_fraction(alpha, nbins));
  return carnahan_starling_g0(ag, sum_alpha_over_d(alpha, d, nbins), d[l],
                              d[m]);
}

// Deck-selectable g0_lm from precomputed sums.
KOKKOS_INLINE_FUNCTION double radial_distribution(RdfModel model,
                                                  double alpha_g,
                                                  double sum_a_over_d,
                                                  double d_l, double d_m) {
  return model == RdfModel::CarnahanStarling
             ? carnahan_starling_g0(alpha_g, sum_a_over_d, d_l, d_m)
             : lebowitz_g0(alpha_g, sum_a_over_d, d_l, d_m);
}

KOKKOS_INLINE_FUNCTION double radial_distribution(RdfModel model,
                                                  const double* alpha,
                                                  const double* d, int nbins,
                                                  int l, int m) {
  const double ag = rdf_gas_fraction(total_solids_fraction(alpha, nbins));
  return radial_distribution(model, ag, sum_alpha_over_d(alpha, d, nbins),
                             d[l], d[m]);
}

}  // namespace granular
}  // namespace grainshock
