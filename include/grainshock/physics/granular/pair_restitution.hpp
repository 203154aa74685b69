#pragma once
// The restitution coefficient of a pair of bins. The dissertation uses one e
// for all pairs; for bins of different e grainshock takes e_lm = (e_l + e_m)/2
// in every pair term: the collisional pressure P_c,lm (3.16), the Syamlal
// drag K_lm (5.3) and, through its mean, the mixture compaction speed
// (3.29). The alpha rho-weighted mean restitution that 3.29 uses is exactly
// this pair rule averaged over all pairs with weights alpha_l rho_l alpha_m
// rho_m, so the three terms agree. With one e in every bin all reduce to it.
#include <Kokkos_Core.hpp>

namespace grainshock {
namespace granular {

KOKKOS_INLINE_FUNCTION double pair_restitution(double e_l, double e_m) { return 0.5 * (e_l + e_m); }

// sum_lm w_l w_m e_lm with w_l = alpha_l rho_l / sum alpha rho (= sum_l w_l e_l);
// `fallback` where no bin is present.
KOKKOS_INLINE_FUNCTION double mixture_restitution(const double* alpha, const double* rho, const double* e, int n,
                                                  double fallback) {
  double arho = 0, arho_e = 0;
  for (int l = 0; l < n; ++l) {
    const double a = alpha[l] > 0.0 ? alpha[l] : 0.0;
    arho += a * rho[l];
    arho_e += a * rho[l] * e[l];
  }
  return arho > 0.0 ? arho_e / arho : fallback;
}

}  // namespace granular
}  // namespace grainshock
