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
//   alpha_i^T = a_i^max / (1 - sum_{j != i} c_ij x_j),
//   c_ij = (1 - a_i^max/p_ij) / X_ij,
// r_ij = d_fine/d_coarse of the pair, x_j = alpha_j/alpha_t. c_ij depends
// on the bins' sizes and single-size limits only, so a run computes it once
// (PackingTable) and a cell pays n^2 multiply-adds, with no sort by size.
// - pairs with r >= 0.741 have p_ij = a_i^max, so their c_ij is exactly
//   zero (X_ij can be 0 at r = 1, which would give 0/0), and so is c_ii;
// - each term is >= 0 and below x_j, so alpha_i^T >= a_i^max and the sum < 1
//   in exact arithmetic; it tends to 1 only for an absent bin i (x_i -> 0)
//   beside much finer bins, where alpha_i^T -> +inf. A denominator <= 1e-12
//   (round-off only) is therefore skipped as "no limit from bin i" instead
//   of risking a huge or negative alpha_i^T. With one a^max for all bins the
//   finest bin's sum is < 1 - a^max, so the min always has a candidate
//   (fallback: min_i a_i^max; nbins = 0 returns 1);
// - alpha_t = 0 gives x_j = 0, all sums 0, result min_i a_i^max.
// Bins beyond CAP are ignored (no exceptions on device): decks must be
// refused before that.
template <int CAP = kMaxBins>
struct PackingTable {
  int n = 0;
  double fallback = 1.0;  // min_i a_i^max
  double alpha_max[CAP];
  double coef[CAP][CAP];  // c_ij (only the first n rows and columns are set)
};

template <int CAP = kMaxBins>
KOKKOS_INLINE_FUNCTION PackingTable<CAP> make_packing_table(
    const double* d, const double* alpha_max_bin, int nbins) {
  PackingTable<CAP> t;
  t.n = nbins < CAP ? nbins : CAP;
  for (int i = 0; i < t.n; ++i) {
    const double ai = alpha_max_bin[i];
    t.alpha_max[i] = ai;
    t.fallback = detail::dmin(t.fallback, ai);
    for (int j = 0; j < t.n; ++j) {
      t.coef[i][j] = 0.0;
      if (j == i) continue;
      const bool j_coarser = d[j] > d[i];
      const double r = j_coarser ? d[i] / d[j] : d[j] / d[i];
      if (r >= kYuStandishRatioCut) continue;
      const double pij = yu_standish_p(ai, r);
      t.coef[i][j] = (1.0 - ai / pij) / yu_standish_X(ai, r, j_coarser);
    }
  }
  return t;
}

// nbins: the table's count. NB > 0 fixes it at compile time (nbins is then
// NB) and unrolls the loops, which a kernel on the vector lanes needs (GCC
// vectorises no loop nest around the run-time form for 1, 3 or 4 bins);
// one bin is a^max itself (an empty sum gives den = 1, and a^max <= 1).
template <int NB = 0, int CAP>
KOKKOS_FORCEINLINE_FUNCTION double yu_standish_max_packing(
    const PackingTable<CAP>& t, const double* alpha, int nbins) {
  if constexpr (NB == 1) {
    return t.alpha_max[0];
  } else {
    const int n = NB > 0 ? NB : nbins < CAP ? nbins : CAP;  // tells the compiler x[] is in bounds
    double at = 0.0;
    for_each_bin_of<NB>(n, [&](const int j) { at += detail::nonneg(alpha[j]); });
    double x[CAP] = {};  // (zeroed: GCC cannot see that j < n <= CAP is set)
    // A quotient, not a product with 1/at: at a denormal trace (2.7e-322 met
    // at the edge of lifted dust) 1/at overflows and 0 * inf gave NaN.
    for_each_bin_of<NB>(n, [&](const int j) { x[j] = at > 0.0 ? detail::nonneg(alpha[j]) / at : 0.0; });
    double result = 1.0;
    bool any = false;
    // Branch-free (selects, no early exit from the cell's arithmetic).
    for_each_bin_of<NB>(n, [&](const int i) {
      double sum = 0.0;
      for_each_bin_of<NB>(n, [&](const int j) { sum += t.coef[i][j] * x[j]; });
      const double den = 1.0 - sum;
      const bool usable = den > 1e-12;  // round-off guard, see above
      const double bound = t.alpha_max[i] / (usable ? den : 1.0);
      result = usable ? detail::dmin(result, bound) : result;
      any = any | usable;
    });
    return any ? result : t.fallback;
  }
}

template <int CAP>
KOKKOS_INLINE_FUNCTION double yu_standish_max_packing(
    const PackingTable<CAP>& t, const double* alpha) {
  return yu_standish_max_packing(t, alpha, t.n);
}

// The same from the sizes, for one cell (the table built on the spot).
KOKKOS_INLINE_FUNCTION double yu_standish_max_packing(
    const double* alpha, const double* d, const double* alpha_max_bin,
    int nbins) {
  return yu_standish_max_packing(make_packing_table(d, alpha_max_bin, nbins),
                                 alpha);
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
