#pragma once
// Momentum exchange by drag over one source sub-step with the exchange
// coefficients frozen (dissertation 4.3.1, eq. 4.33-4.36 as corrected in
// PHYSICS.md). Pure numerics on masses and momenta: the caller
// (source_terms.hpp) decides which phases take part and evaluates the
// coefficients; the energy bookkeeping of eq. 4.41 is done there too.
//
// Notation: a phase ("node") has mass m = alpha rho > 0 (constant over the
// source step) and momentum p = m v. The exchange between two nodes a, b is
// f_a = K (v_b - v_a) with K >= 0 (Gidaspow for gas-bin, Syamlal for bin-bin).
// Callers pass kdt = K dt.

#include <Kokkos_Core.hpp>

#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {
namespace coupling {

// Nodes of the coupled drag system: the gas and up to kMaxBins bins.
constexpr int kMaxDragNodes = granular::kMaxBins + 1;

// Cap on K dt (kg/m^3) before it enters a sum: K dt / m is then still huge
// (relaxation complete to round-off) while no sum of a few such terms can
// overflow to inf (inf/inf would be NaN). Only reached for absurd dt.
constexpr double kMaxExchangeWeight = 1e250;

// K dt guarded: NaN or negative -> 0 (no exchange), inf -> the cap.
KOKKOS_INLINE_FUNCTION double exchange_weight(double K, double dt) {
  const double w = K * dt;
  if (!(w > 0.0)) return 0.0;
  return w < kMaxExchangeWeight ? w : kMaxExchangeWeight;
}

// Fraction of a pair's velocity difference that one sub-step removes,
// r = 1 - 1/(1 + x) with x = K xi_D dt >= 0 (the corrected bracket of 4.33,
// negated). Written as x/(1+x) for x < 1 so that r keeps full relative
// precision when x is tiny; 1 - 1/(1+x) otherwise, which is exactly 1 for
// x = inf. 0 <= r <= 1 for every x >= 0: the difference is never reversed.
KOKKOS_INLINE_FUNCTION double drag_relaxation_fraction(double x) {
  if (!(x > 0.0)) return 0.0;
  return x < 1.0 ? x / (1.0 + x) : 1.0 - 1.0 / (1.0 + x);
}

// One pair, eq. 4.33-4.36 with the PHYSICS.md correction:
//   Delta M_a = (v_a0 - v_b0)/xi_D [1/(1 + K xi_D dt) - 1],
//   xi_D = 1/m_a + 1/m_b,
// added to a and subtracted from b (so the pair's momentum is conserved to
// round-off, and v_a - v_b -> (v_a - v_b)/(1 + K xi_D dt)). This is exact for a
// drag force quadratic in the slip (K = k |dv| with k frozen) and is the
// backward-Euler step of the linear (K frozen) law: stable for any dt.
// (v_a - v_b)/xi_D is evaluated as (m_b p_a - m_a p_b)/(m_a + m_b): no
// division by a small mass. m_a, m_b > 0 is the caller's job.
KOKKOS_INLINE_FUNCTION void drag_pair_update(double m_a, double* p_a,
                                             double m_b, double* p_b,
                                             double kdt, int dim) {
  const double x = kdt * (1.0 / m_a + 1.0 / m_b);
  const double r = drag_relaxation_fraction(x);
  if (r == 0.0) return;
  const double msum = m_a + m_b;
  for (int c = 0; c < dim; ++c) {
    const double dM = r * (m_a * p_b[c] - m_b * p_a[c]) / msum;  // to a
    p_a[c] += dM;
    p_b[c] -= dM;
  }
}

// All pairs at once: the backward-Euler step of the frozen-K linear system
//   m_i dv_i/dt = sum_j K_ij (v_j - v_i),
// i.e. (diag(m) + L(w)) v_new = diag(m) v_old with L the weighted graph
// Laplacian of w_ij = K_ij dt (symmetric, >= 0; diagonal ignored). For a
// single pair this is exactly drag_pair_update (the corrected 4.33/4.35),
// so it is the multi-bin form of the same analytic update, with no
// ordering of the pairs.
// Properties (all hold in floating point up to round-off):
//   * every v_new is a convex combination of the v_old: no overshoot, no
//     reversal, for any dt;
//   * dt -> inf gives the common (mass-weighted mean) velocity of each
//     connected group;
//   * kinetic energy never increases (backward Euler on a symmetric
//     dissipative system);
//   * total momentum is conserved: the round-off residual is put back on the
//     heaviest node.
// Algorithm: Gaussian elimination in the GTH form (Grassmann-Taksar-Heyman):
// the matrix is an M-matrix with row sums m_i, and the elimination updates
// the off-diagonal magnitudes and the row sums s_i instead of the diagonal,
// so no step subtracts (the diagonal is s_i + sum_j w_ij). The back
// substitution v_k = (b_k + sum_j w_kj v_j)/(s_k + sum_j w_kj) is then an
// explicit weighted mean. Accurate for any ratio of K dt to m (1e250 and up).
// Inputs: n nodes (<= N, the capacity of the caller's arrays), m[n] > 0,
// p[n][3] (first `dim` components used; replaced by the new momenta),
// w[n][n] (overwritten).
template <int N>
KOKKOS_INLINE_FUNCTION void coupled_drag_update(int n, const double* m,
                                                double (*p)[3],
                                                double (*w)[N],
                                                int dim) {
  if (n < 2) return;
  double s[N], D[N], b[N][3];
  double p_old_sum[3] = {0.0, 0.0, 0.0};
  int heaviest = 0;
  for (int i = 0; i < n; ++i) {
    s[i] = m[i];
    for (int c = 0; c < dim; ++c) {
      b[i][c] = p[i][c];
      p_old_sum[c] += p[i][c];
    }
    if (m[i] > m[heaviest]) heaviest = i;
  }
  // Forward elimination (no pivoting needed: diagonally dominant M-matrix).
  for (int k = 0; k < n; ++k) {
    double Dk = s[k];
    for (int j = k + 1; j < n; ++j) Dk += w[k][j];
    D[k] = Dk;
    for (int i = k + 1; i < n; ++i) {
      const double f = w[i][k] / Dk;  // in [0, 1]
      if (f == 0.0) continue;
      s[i] += f * s[k];
      for (int c = 0; c < dim; ++c) b[i][c] += f * b[k][c];
      for (int j = k + 1; j < n; ++j)
        if (j != i) w[i][j] += f * w[k][j];
    }
  }
  // Back substitution: v_k as a weighted mean; p = m v.
  double v[N][3];
  for (int k = n - 1; k >= 0; --k) {
    for (int c = 0; c < dim; ++c) {
      double num = b[k][c];
      for (int j = k + 1; j < n; ++j) num += w[k][j] * v[j][c];
      v[k][c] = num / D[k];
    }
  }
  double p_new_sum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < dim; ++c) {
      p[i][c] = m[i] * v[i][c];
      p_new_sum[c] += p[i][c];
    }
  for (int c = 0; c < dim; ++c) p[heaviest][c] += p_old_sum[c] - p_new_sum[c];
}

}  // namespace coupling
}  // namespace grainshock
