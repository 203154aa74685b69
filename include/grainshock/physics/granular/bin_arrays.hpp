#pragma once
// Fixed-capacity bin conventions and small scalar helpers shared by the
// granular closures. Closures take `const double*` arrays of length `nbins`
// (<= kMaxBins) so they can run inside Kokkos kernels without allocation.

#include <Kokkos_Core.hpp>

#include <cmath>

#include "grainshock/core/unroll.hpp"

namespace grainshock {
namespace granular {

// Upper bound on particle bins per cell. Closures that need scratch storage
// (e.g. the sorted copy in Yu-Standish) use stack arrays of this size, so it
// must stay small; decks with more bins must be rejected before any kernel.
constexpr int kMaxBins = 16;

constexpr double kPi = 3.14159265358979323846;

// Smallest gas volume fraction the radial distribution functions accept.
// A valid state has alpha_g >= 1 - alpha_max (~0.2-0.35); the floor only keeps
// g0 finite if a corrupted state (alpha_t >= 1) reaches a closure.
constexpr double kAlphaGasFloor = 1e-8;

// Granular-temperature floor (m^2/s^2) used only where the model has a
// negative power of Theta (slip production ~ Theta^{-1/2}); with it the value
// stays finite at Theta = 0. Integrators should use the Theta-free
// coefficient forms instead (see pte_terms.hpp).
constexpr double kThetaFloor = 1e-12;

namespace detail {

// Own min/max/abs so that no std:: call or overload ambiguity appears in
// device code.
KOKKOS_INLINE_FUNCTION double dmax(double a, double b) { return a > b ? a : b; }
KOKKOS_INLINE_FUNCTION double dmin(double a, double b) { return a < b ? a : b; }
KOKKOS_INLINE_FUNCTION double dabs(double a) { return a < 0.0 ? -a : a; }
// Negative volume fractions / temperatures can appear from truncation error;
// every closure reads them through this so that sqrt/pow see x >= 0.
KOKKOS_INLINE_FUNCTION double nonneg(double a) { return a > 0.0 ? a : 0.0; }

}  // namespace detail

// f(l) for the bins 0..n-1: unrolled when NB fixes the count (so a cell's
// per-bin arrays become registers, and a loop over cells can take the
// vector lanes), a plain loop over the run-time count n otherwise
// (unrolling that made the closures 3x slower).
template <int NB, class F>
KOKKOS_FORCEINLINE_FUNCTION void for_each_bin_of(int n, F&& f) {
  if constexpr (NB > 0) {
    GS_UNROLL
    for (int l = 0; l < NB; ++l) f(l);
  } else {
    for (int l = 0; l < n; ++l) f(l);
  }
}

// Total solids volume fraction alpha_t = sum_l alpha_l (negative entries,
// from truncation error, count as zero).
KOKKOS_INLINE_FUNCTION double total_solids_fraction(const double* alpha,
                                                    int nbins) {
  double s = 0.0;
  for (int q = 0; q < nbins; ++q) s += detail::nonneg(alpha[q]);
  return s;
}

}  // namespace granular
}  // namespace grainshock
