#pragma once
// Maximum packing of a size mixture, Yu & Standish (1987, their eq. 22-26),
// replacing the garbled dissertation eq. 3.23-3.27 as PHYSICS.md directs.

#include <Kokkos_Core.hpp>

#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {
namespace granular {

// Size ratio above which two sizes pack like one size (Yu & Standish).
constexpr double kYuStandishRatioCut = 0.741;

// Binary packing limit p_ij, eq. 3.26, for r = d_fine/d_coarse <= 1.
KOKKOS_INLINE_FUNCTION double yu_standish_p(double alpha_max_i, double r) {
  if (r >= kYuStandishRatioCut) return alpha_max_i;
  return alpha_max_i +
         alpha_max_i * (1.0 - alpha_max_i) * (1.0 - 2.35 * r + 1.35 * r * r);
}

// X_ij, eq. 3.25; `j_coarser` is true when bin j is coarser than bin i
// (j < i after sorting coarse -> fine).
KOKKOS_INLINE_FUNCTION double yu_standish_X(double alpha_max_i, double r,
                                            bool j_coarser) {
  const double f = (1.0 - r * r) / (2.0 - alpha_max_i);
  return j_coarser ? f : 1.0 - f;
}

// Mixture packing limit alpha_max,mix = min_i alpha_i^T with
//   alpha_i^T = a_i^max / (1 - sum_{j != i} (1 - a_i^max/p_ij) x_j / X_ij),
// bins sorted coarsest -> finest, r_ij = d_fine/d_coarse, x_j = alpha_j/alpha_t.
// - pairs with r >= 0.741 have p_ij = a_i^max, so their term is exactly zero:
//   skipped (X_ij can be 0 at r = 1, which would give 0/0);
// - each term is >= 0 and below x_j, so alpha_i^T >= a_i^max and the sum < 1
//   in exact arithmetic; it tends to 1 only for an absent bin i (x_i -> 0)
//   beside much finer bins, where alpha_i^T -> +inf. A denominator <= 1e-12
//   (round-off only) is therefore skipped as "no limit from bin i" instead
//   of risking a huge or negative alpha_i^T. With one a^max for all bins the
//   finest bin's sum is < 1 - a^max, so the min always has a candidate
//   (fallback: min_i a_i^max; nbins = 0 returns 1);
// - alpha_t = 0 gives x_j = 0, all sums 0, result min_i a_i^max.
// Ties in d keep input order (stable insertion sort); they do not matter
// because equal sizes are skipped pairs. Bins beyond kMaxBins are ignored
// (no exceptions on device): decks must be refused before that.
KOKKOS_INLINE_FUNCTION double yu_standish_max_packing(
    const double* alpha, const double* d, const double* alpha_max_bin,
    int nbins) {
  double ds[kMaxBins], xs[kMaxBins], ams[kMaxBins];
  const int n = nbins < kMaxBins ? nbins : kMaxBins;
  const double at = total_solids_fraction(alpha, n);
  for (int k = 0; k < n; ++k) {
    // insertion sort, descending d (coarse first)
    const double dk = d[k];
    // A quotient, not a product with 1/at: at a denormal trace (2.7e-322 met
    // at the edge of lifted dust) 1/at overflows and 0 * inf gave NaN.
    const double xk = at > 0.0 ? detail::nonneg(alpha[k]) / at : 0.0;
    const double ak = alpha_max_bin[k];
    int p = k;
    while (p > 0 && ds[p - 1] < dk) {
      ds[p] = ds[p - 1];
      xs[p] = xs[p - 1];
      ams[p] = ams[p - 1];
      --p;
    }
    ds[p] = dk;
    xs[p] = xk;
    ams[p] = ak;
  }

  double fallback = 1.0;
  for (int i = 0; i < n; ++i) fallback = detail::dmin(fallback, ams[i]);

  double result = 1.0;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const double ai = ams[i];
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == i || xs[j] <= 0.0) continue;
      const double r = j < i ? ds[i] / ds[j] : ds[j] / ds[i];
      if (r >= kYuStandishRatioCut) continue;
      const double pij = yu_standish_p(ai, r);
      sum += (1.0 - ai / pij) * xs[j] / yu_standish_X(ai, r, j < i);
    }
    const double den = 1.0 - sum;
    if (den <= 1e-12) continue;  // round-off guard, see above
    result = detail::dmin(result, ai / den);
    any = true;
  }
  return any ? result : fallback;
}

// Convenience form with one single-size limit for every bin (0.65 in the
// text, 0.63 also used).
KOKKOS_INLINE_FUNCTION double yu_standish_max_packing(const double* alpha,
                                                      const double* d,
                                                      double alpha_max_single,
                                                      int nbins) {
  double am[kMaxBins];
  const int n = nbins < kMaxBins ? nbins : kMaxBins;
  for (int k = 0; k < n; ++k) am[k] = alpha_max_single;
  return yu_standish_max_packing(alpha, d, am, n);
}

}  // namespace granular
}  // namespace grainshock
