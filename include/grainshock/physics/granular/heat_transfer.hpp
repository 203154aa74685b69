#pragma once
// Gas-particle convective heat transfer, Gunn (1978) Nusselt number
// (dissertation eq. 3.50-3.53).

#include <Kokkos_Core.hpp>

#include "grainshock/core/vector_math.hpp"

#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {
namespace granular {

// Gunn's Nusselt number, eq. 3.52, with Re_m of eq. 3.53 (no alpha_g factor,
// as the text writes it) and the gas Prandtl number. Valid for porosity
// 0.35-1 and Re up to 1e5. alpha_g = 1, Re = 0 gives Nu = 2 (single sphere).
// pr13 = Pr^(1/3): the same for every bin of a cell, and for a whole run
// with one gas, so callers take it once (prandtl_cbrt).
KOKKOS_INLINE_FUNCTION double prandtl_cbrt(double pr) {
  return cbrt(detail::nonneg(pr));
}

KOKKOS_FORCEINLINE_FUNCTION double gunn_nusselt_of_pr13(double alpha_g, double re,
                                                   double pr13) {
  const double ag = alpha_g;
  const double r = detail::nonneg(re);
  // Re^0.7 as Re^0.5 Re^0.2: one pow less per bin (within 2 ulp of pow).
  const double r02_of_positive = pow_of_nonneg_base(r, 0.2);
  const double r02 = r > 0.0 ? r02_of_positive : 0.0;
  const double r07 = sqrt(r) * r02;
  return (7.0 - 10.0 * ag + 5.0 * ag * ag) * (1.0 + 0.7 * r02 * pr13) +
         (1.33 - 2.4 * ag + 1.2 * ag * ag) * r07 * pr13;
}

KOKKOS_INLINE_FUNCTION double gunn_nusselt(double alpha_g, double re,
                                           double pr) {
  return gunn_nusselt_of_pr13(alpha_g, re, prandtl_cbrt(pr));
}

// Volumetric heat exchange coefficient h_mg (W m^-3 K^-1), eq. 3.51:
// h = 6 alpha_m lambda_g Nu / d^2 (interfacial area 6 alpha/d times lambda Nu/d);
// q_conv,gm = h (T_g - T_m), eq. 3.50.
KOKKOS_FORCEINLINE_FUNCTION double gunn_heat_transfer_coefficient_of_pr13(
    double alpha_g, double alpha_m, double lambda_g, double d, double re,
    double pr13) {
  return 6.0 * detail::nonneg(alpha_m) * lambda_g *
         gunn_nusselt_of_pr13(alpha_g, re, pr13) / (d * d);
}

KOKKOS_INLINE_FUNCTION double gunn_heat_transfer_coefficient(
    double alpha_g, double alpha_m, double lambda_g, double d, double re,
    double pr) {
  return gunn_heat_transfer_coefficient_of_pr13(alpha_g, alpha_m, lambda_g, d,
                                                re, prandtl_cbrt(pr));
}

}  // namespace granular
}  // namespace grainshock
