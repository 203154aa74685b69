// Magnus lift: the sign of thesis eq. 5.1 and a zero force without slip or curl.
#include <gtest/gtest.h>

#include "grainshock/physics/coupling/lift_force.hpp"

TEST(Lift, MatchesThesisEquation5_1In2D) {
  // Boundary-layer flow u_g(y) with du_g/dy = 1000 1/s: omega_z = -1000.
  // A lagging particle (u_s = 20 < u_g = 100) is lifted: f_y = C_l a rho_g (u_s - u_g) omega_z > 0.
  const double slip[3] = {100.0 - 20.0, 0.0, 0.0}, omega[3] = {0.0, 0.0, -1000.0};
  double f[3];
  grainshock::magnus_lift(0.5, 0.01, 1.2, slip, omega, f);
  EXPECT_DOUBLE_EQ(f[1], 0.5 * 0.01 * 1.2 * (20.0 - 100.0) * (-1000.0));
  EXPECT_GT(f[1], 0.0);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(f[2], 0.0);
}

TEST(Lift, VanishesWithoutSlipOrCurlAndIsNormalToBoth) {
  const double zero[3] = {0, 0, 0}, slip[3] = {3.0, -2.0, 1.0}, omega[3] = {0.5, 4.0, -1.0};
  double f[3];
  grainshock::magnus_lift(0.5, 0.2, 1.0, zero, omega, f);
  for (double v : f) EXPECT_EQ(v, 0.0);
  grainshock::magnus_lift(0.5, 0.2, 1.0, slip, zero, f);
  for (double v : f) EXPECT_EQ(v, 0.0);
  grainshock::magnus_lift(0.5, 0.2, 1.0, slip, omega, f);
  EXPECT_NEAR(f[0] * slip[0] + f[1] * slip[1] + f[2] * slip[2], 0.0, 1e-12);
  EXPECT_NEAR(f[0] * omega[0] + f[1] * omega[1] + f[2] * omega[2], 0.0, 1e-12);
}
