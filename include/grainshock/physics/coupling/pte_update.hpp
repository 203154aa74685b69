#pragma once
// Pseudo-thermal energy (PTE) sources of one bin over one source sub-step,
// coefficients frozen (dissertation 4.3.2, eq. 4.43-4.47 as corrected in
// PHYSICS.md). The ODE is
//   (3/2) alpha rho dTheta/dt = -phi_visc + phi_slip - gamma
//                             = -3 K Theta + xi_slip/sqrt(Theta) - c_gamma Theta^{3/2}
// (coefficients from pte_terms.hpp), integrated as three exact sub-solutions
// applied in the text's order: viscous damping, slip production, collisional
// dissipation. Each is stable for any dt and maps Theta >= 0 to Theta >= 0;
// Theta = 0 never gives NaN (no negative power of Theta is formed).
// The energy bookkeeping (4.48-4.50) is in source_terms.hpp.

#include <Kokkos_Core.hpp>

#include "grainshock/core/vector_math.hpp"

#include <cmath>

namespace grainshock {
namespace coupling {

// Fraction of the PTE that viscous damping removes in dt, from the corrected
// 4.43: Theta* = Theta0 exp(-2 K dt/(alpha rho)) (phi_visc = 3 K Theta and
// alpha rho E = 3/2 alpha rho Theta give the rate 2K/(alpha rho); the text's
// "s" is 2). Returned as 1 - exp(-2 K dt/(alpha rho)) via expm1 so that the
// energy handed to the gas keeps full precision for small dt.
KOKKOS_INLINE_FUNCTION double pte_viscous_loss_fraction(double K,
                                                        double alpha_rho,
                                                        double dt) {
  // expm1 called whatever a is (a = 0 gives 0, as NaN or a < 0 must):
  // a loop on the vector lanes then calls it for whole vectors.
  const double a = 2.0 * K * dt / alpha_rho;
  return -expm1(-(a > 0.0 ? a : 0.0));
}

// Corrected 4.43: Theta* = Theta0 exp(-2 K dt/(alpha rho)).
KOKKOS_INLINE_FUNCTION double pte_viscous_update(double theta0, double K,
                                                 double alpha_rho, double dt) {
  return theta0 * (1.0 - pte_viscous_loss_fraction(K, alpha_rho, dt));
}

// Corrected 4.44: with phi_slip = xi_slip/sqrt(Theta),
//   d(Theta^{3/2})/dt = xi_slip/(alpha rho)
// so Theta** = [xi_slip dt/(alpha rho) + (Theta*)^{3/2}]^{2/3} (the text put
// the dt and (Theta*)^{3/2} inside the denominator). Exact for frozen xi_slip,
// including the start from Theta* = 0 (where the rate is singular but the
// solution is finite).
KOKKOS_INLINE_FUNCTION double pte_slip_update(double theta, double xi_slip,
                                              double alpha_rho, double dt) {
  const double t = theta > 0.0 ? theta : 0.0;
  const double g = xi_slip * dt / alpha_rho;
  const bool producing = g > 0.0;
  // pow called in every case, as expm1 above, on a base >= 0 (g < 0 left
  // out, and the result then selected away).
  const double grown = pow_of_nonneg_base((producing ? g : 0.0) + t * sqrt(t), 2.0 / 3.0);
  return producing ? grown : t;
}

// 4.45's last factor: the mean of |dv|^2 over the drag sub-step of length
// dt_drag that follows, 1/(K xi_D dt_drag + 1) times |dv0|^2 (the slip
// decays as 1/(1 + K xi_D t) under the corrected 4.33, and
// (1/T) int_0^T dt/(1 + a t)^2 = 1/(1 + a T)). xi_D = 1/(alpha_g rho_g) + 1/(alpha rho).
KOKKOS_INLINE_FUNCTION double slip_mean_square_factor(double K, double xi_D,
                                                      double dt_drag) {
  const double x = K * xi_D * dt_drag;
  if (!(x > 0.0)) return 1.0;
  return 1.0 / (1.0 + x);
}

// 4.46-4.47: with gamma = c_gamma Theta^{3/2}, d sqrt(Theta)/dt =
// -c_gamma Theta/(3 alpha rho), so
//   Theta = Theta** 9 (alpha rho)^2 / [3 alpha rho + dt c_gamma sqrt(Theta**)]^2
//         = Theta** / [1 + dt c_gamma sqrt(Theta**)/(3 alpha rho)]^2,
// c_gamma = xi_gamma of 4.47 (pte_collisional_dissipation_coefficient).
// Exact for frozen c_gamma; decreasing, never below 0.
KOKKOS_INLINE_FUNCTION double pte_collision_update(double theta,
                                                   double c_gamma,
                                                   double alpha_rho,
                                                   double dt) {
  const double t = theta > 0.0 ? theta : 0.0;
  const double q = dt * c_gamma * sqrt(t) / (3.0 * alpha_rho);
  if (!(q > 0.0)) return t;
  const double den = 1.0 + q;
  return t / den / den;  // two divisions: den^2 may overflow, t/den/den -> 0
}

}  // namespace coupling
}  // namespace grainshock
