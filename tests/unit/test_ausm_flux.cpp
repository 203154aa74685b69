// Unit tests for the granular AUSM+-up face flux (dissertation eq. 4.14-4.23,
// dense-packing modification of PHYSICS.md), include/grainshock/physics/
// granular/ausm_flux.hpp. Each test states what would make it fail.

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <cmath>

#include "grainshock/physics/granular/ausm_flux.hpp"

namespace gg = grainshock::granular;

namespace {

// ---- literal reference of eq. 4.20-4.23 (as printed, fa = 1) -------------
double m1(double M, int s) { return 0.5 * (M + s * std::fabs(M)); }
double m2(double M, int s) { return s * 0.25 * (M + s) * (M + s); }
double m4_literal(double M, int s) {
  const double beta = 0.125;
  if (std::fabs(M) >= 1.0) return m1(M, s);
  return m2(M, s) * (1.0 - s * 16.0 * beta * m2(M, -s));
}
double p5_literal(double M, int s) {
  const double xi = 3.0 / 16.0 * (-4.0 + 5.0);
  if (std::fabs(M) >= 1.0) return m1(M, s) / M;
  return m2(M, s) * ((s * 2.0 - M) - s * 16.0 * xi * M * m2(M, -s));
}

// Literal eq. 4.14-4.19 with the dense-packing terms, written independently
// of the header (same single-eps convention: c12 = sqrt(..) + eps,
// mdot = F + c12 M12 ar_up).
struct RefFlux {
  double mass, mom[3], pte, internal, alpha_face;
};
RefFlux reference_flux(const gg::AusmSide& L, const gg::AusmSide& R, int dir,
                       const gg::DensePacking& dp) {
  const double eps = 1e-10;
  const double arL = L.alpha_rho, arR = R.alpha_rho;
  const double c12 =
      std::sqrt((arL * L.c_mix * L.c_mix + arR * R.c_mix * R.c_mix) / (arL + arR)) + eps;
  const double uL = L.u[dir], uR = R.u[dir];
  const double ML = uL / c12, MR = uR / c12;
  const double Mbar2 = (uL * uL + uR * uR) / (2.0 * c12 * c12);
  const double aM = std::fmax(L.alpha_solid_total, R.alpha_solid_total);
  const double amax = std::fmin(L.alpha_max, R.alpha_max);
  double G = 2.0;
  if (dp.modification_G) {
    const double zeta = aM > dp.alpha_c ? (aM - dp.alpha_c) / (amax - dp.alpha_c) : 0.0;
    G = std::fmax(2.0 * (1.0 - dp.D * zeta * zeta), 0.0);
  }
  const double Kp = 0.25 + 0.75 * (1.0 - G / 2.0);
  const double Ku = 0.75 + 0.25 * (1.0 - G / 2.0);
  const double sigma = 0.75 * G / 2.0;
  const double M12 = m4_literal(ML, +1) + m4_literal(MR, -1) -
                     2.0 * Kp * std::fmax(1.0 - sigma * Mbar2, 0.0) * (R.p_total - L.p_total) /
                         ((arL + arR + eps) * c12 * c12);
  const double p12 = -Ku * (c12 - eps) * p5_literal(ML, +1) * p5_literal(MR, -1) * (arL + arR) *
                         (uR - uL) +
                     p5_literal(ML, +1) * L.p_total + p5_literal(MR, -1) * R.p_total;
  double F = 0.0;
  if (dp.dissipation_F)
    F = (c12 - eps) * (1.0 + std::fabs(M12) * (1.0 - G / 2.0)) * (aM / amax) * (arL - arR) / 2.0;
  const double mdot = F + c12 * M12 * (M12 >= 0.0 ? arL : arR);
  const gg::AusmSide& P = mdot >= 0.0 ? L : R;
  RefFlux f;
  f.mass = mdot;
  for (int m = 0; m < 3; ++m) f.mom[m] = mdot * P.u[m] + (m == dir ? p12 : 0.0);
  f.pte = mdot * P.pte_specific;
  f.internal = mdot * P.e_specific;
  f.alpha_face = M12 >= 0.0 ? L.alpha : R.alpha;
  return f;
}

gg::AusmSide make_side(double alpha, double rho_mat, double u0, double u1, double u2,
                       double theta, double e, double p, double c, double alpha_t,
                       double alpha_max = 0.65) {
  gg::AusmSide s;
  s.alpha = alpha;
  s.alpha_rho = alpha * rho_mat;
  s.u[0] = u0;
  s.u[1] = u1;
  s.u[2] = u2;
  s.pte_specific = 1.5 * theta;
  s.e_specific = e;
  s.p_total = p;
  s.c_mix = c;
  s.alpha_solid_total = alpha_t;
  s.alpha_max = alpha_max;
  return s;
}

gg::AusmFaceFlux flux(const gg::AusmSide& L, const gg::AusmSide& R, int dir,
                      const gg::DensePacking& dp) {
  gg::AusmFaceFlux f;
  gg::ausm_up_flux(L, R, dir, dp, f);
  return f;
}

void expect_close(double a, double b, double rtol, double atol = 0.0) {
  EXPECT_NEAR(a, b, rtol * std::fabs(b) + atol) << "actual " << a << " expected " << b;
}

bool all_finite(const gg::AusmFaceFlux& f) {
  bool ok = std::isfinite(f.mass) && std::isfinite(f.pte) && std::isfinite(f.internal) &&
            std::isfinite(f.alpha_face) && std::isfinite(f.u_face) &&
            std::isfinite(f.u_advect) && std::isfinite(f.p_face);
  for (int m = 0; m < 3; ++m) ok = ok && std::isfinite(f.momentum[m]);
  return ok;
}

void expect_all_zero(const gg::AusmFaceFlux& f) {
  EXPECT_EQ(f.mass, 0.0);
  for (int m = 0; m < 3; ++m) EXPECT_EQ(f.momentum[m], 0.0);
  EXPECT_EQ(f.pte, 0.0);
  EXPECT_EQ(f.internal, 0.0);
  EXPECT_EQ(f.alpha_face, 0.0);
  EXPECT_EQ(f.u_face, 0.0);
  EXPECT_EQ(f.p_face, 0.0);
}

constexpr double kRho = 2500.0;

}  // namespace

// ------------------------------------------------------ polynomials ------

// The header's M4/P5 (symmetric forms) must equal the literal 4.20-4.23 and
// satisfy M4+ + M4- = M, P5+ + P5- = 1 on both branches; continuity at
// |M| = 1. Fails if beta/xi or a sign in the rewritten forms is wrong.
TEST(AusmPolynomials, MatchLiteralAndSumCorrectly) {
  for (int i = -300; i <= 300; ++i) {
    const double M = 0.01 * i + 1e-4;  // avoids exact 0, hits both branches
    for (int s : {+1, -1}) {
      const double m4 = s > 0 ? gg::ausm_m4_plus(M) : gg::ausm_m4_minus(M);
      const double p5 = s > 0 ? gg::ausm_p5_plus(M) : gg::ausm_p5_minus(M);
      EXPECT_NEAR(m4, m4_literal(M, s), 1e-14 * (1.0 + std::fabs(M))) << "M = " << M;
      EXPECT_NEAR(p5, p5_literal(M, s), 1e-14) << "M = " << M;
    }
    EXPECT_NEAR(m4_literal(M, +1) + m4_literal(M, -1), M, 1e-14 * (1.0 + std::fabs(M)));
    EXPECT_NEAR(p5_literal(M, +1) + p5_literal(M, -1), 1.0, 1e-14);
    EXPECT_NEAR(gg::ausm_m4_plus(M) + gg::ausm_m4_minus(M), M, 4e-16 * (1.0 + std::fabs(M)))
        << "M4 sum must be M to round-off, M = " << M;
    EXPECT_NEAR(gg::ausm_p5_plus(M) + gg::ausm_p5_minus(M), 1.0, 2e-16);
  }
  // Continuity of both branches at |M| = 1 (limits from inside).
  const double in = 1.0 - 1e-12;
  EXPECT_NEAR(gg::ausm_m4_plus(in), gg::ausm_m4_plus(1.0), 1e-11);
  EXPECT_NEAR(gg::ausm_m4_minus(-in), gg::ausm_m4_minus(-1.0), 1e-11);
  EXPECT_NEAR(gg::ausm_p5_plus(in), 1.0, 1e-11);
  EXPECT_NEAR(gg::ausm_p5_minus(in), 0.0, 1e-11);
  // Hand values (beta = 1/8 -> 16 beta = 2; xi = 3/16 -> 16 xi = 3):
  //   M4+(0) = M2+(0)[1 - 2 M2-(0)] = 0.25 (1 + 0.5) = 0.375;
  //   P5+(0) = 0.25 * 2 = 0.5;
  //   P5+(0.5) = M2+(0.5)[(2 - 0.5) - 3*0.5*M2-(0.5)], M2+ = 0.5625,
  //     M2- = -0.0625: 0.5625 * (1.5 + 0.09375) = 0.896484375;
  //   M4-(0.5) = M2-(0.5)[1 + 2 M2+(0.5)] = -0.0625 * 2.125 = -0.1328125.
  EXPECT_DOUBLE_EQ(gg::ausm_m4_plus(0.0), 0.375);
  EXPECT_DOUBLE_EQ(gg::ausm_p5_plus(0.0), 0.5);
  EXPECT_DOUBLE_EQ(gg::ausm_p5_plus(0.5), 0.896484375);
  EXPECT_DOUBLE_EQ(gg::ausm_m4_minus(0.5), -0.1328125);
}

// ------------------------------------------------------- whole flux ------

// The header must agree with a literal transcription of 4.14-4.19 and the
// dense-packing terms, for generic unequal states in several regimes (dilute
// subsonic, mixed sub/supersonic, dense with G and F, packed).
TEST(AusmFlux, MatchesLiteralTranscription) {
  struct Case {
    gg::AusmSide L, R;
    int dir;
  };
  const Case cases[] = {
      {make_side(1e-3, kRho, 40, 3, -2, 2.0, 3e5, 3.0e3, 80.0, 2e-3),
       make_side(5e-4, kRho, 25, -1, 1, 1.0, 2e5, 1.5e3, 60.0, 1e-3), 0},
      {make_side(0.2, kRho, 5, 30, 0, 0.5, 3e5, 2.0e5, 20.0, 0.3),
       make_side(0.1, kRho, -3, 25, 0, 0.7, 3e5, 1.0e5, 25.0, 0.25), 1},
      {make_side(0.3, kRho, 12, 0, -4, 0.1, 3e5, 8.0e5, 9.0, 0.58),
       make_side(0.25, kRho, 7, 0, -9, 0.2, 3e5, 5.0e5, 7.0, 0.55), 2},
      {make_side(0.35, kRho, 1, 0, 0, 0.01, 3e5, 4.0e6, 50.0, 0.64),
       make_side(0.33, kRho, -0.5, 0, 0, 0.01, 3e5, 3.0e6, 45.0, 0.63), 0},
      {make_side(0.05, kRho, 300, 0, 0, 1.0, 3e5, 1.0e3, 30.0, 0.1),
       make_side(0.02, kRho, 10, 0, 0, 1.0, 3e5, 5.0e2, 20.0, 0.05), 0},
      {make_side(0.05, kRho, -10, 0, 0, 1.0, 3e5, 1.0e3, 30.0, 0.1),
       make_side(0.02, kRho, -300, 0, 0, 1.0, 3e5, 5.0e2, 20.0, 0.05), 0},
  };
  for (const bool G : {true, false})
    for (const bool F : {true, false}) {
      gg::DensePacking dp;
      dp.modification_G = G;
      dp.dissipation_F = F;
      for (const Case& c : cases) {
        const gg::AusmFaceFlux f = flux(c.L, c.R, c.dir, dp);
        const RefFlux r = reference_flux(c.L, c.R, c.dir, dp);
        const double scale = std::fabs(r.mass) + 1e-12;
        EXPECT_NEAR(f.mass, r.mass, 1e-12 * scale) << "G " << G << " F " << F;
        for (int m = 0; m < 3; ++m)
          EXPECT_NEAR(f.momentum[m], r.mom[m], 1e-12 * (std::fabs(r.mom[m]) + 1.0));
        EXPECT_NEAR(f.pte, r.pte, 1e-12 * (std::fabs(r.pte) + 1e-12));
        EXPECT_NEAR(f.internal, r.internal, 1e-12 * (std::fabs(r.internal) + 1e-12));
        EXPECT_EQ(f.alpha_face, r.alpha_face);
        EXPECT_TRUE(all_finite(f));
      }
    }
}

// Equal states: the flux must be the physical one, alpha rho u,
// alpha rho u u + p e_dir, alpha rho u E, alpha rho u e, in every direction,
// subsonic and supersonic, dilute and dense, with both switches on (F = 0
// for equal alpha rho).
TEST(AusmFlux, ConsistencyEqualStates) {
  const gg::AusmSide states[] = {
      make_side(1e-3, kRho, 20, -5, 3, 2.0, 3e5, 5.0e3, 90.0, 2e-3),   // subsonic
      make_side(1e-3, kRho, -400, 5, 1, 2.0, 3e5, 5.0e3, 90.0, 2e-3),  // supersonic
      make_side(0.3, kRho, 2, 1, -1, 0.05, 3e5, 2.0e6, 40.0, 0.6),     // dense
      make_side(0.2, kRho, 30, 0, 0, 0.0, 3e5, 0.0, 0.0, 0.2),         // Theta = 0
  };
  gg::DensePacking dp;
  for (const gg::AusmSide& s : states)
    for (int dir = 0; dir < 3; ++dir) {
      const gg::AusmFaceFlux f = flux(s, s, dir, dp);
      const double un = s.u[dir];
      const double m = s.alpha_rho * un;
      expect_close(f.mass, m, 1e-14);
      for (int k = 0; k < 3; ++k)
        expect_close(f.momentum[k], m * s.u[k] + (k == dir ? s.p_total : 0.0), 1e-14, 1e-12);
      expect_close(f.pte, m * s.pte_specific, 1e-14);
      expect_close(f.internal, m * s.e_specific, 1e-14);
      EXPECT_EQ(f.alpha_face, s.alpha);
      EXPECT_EQ(f.u_face, un);
      EXPECT_EQ(f.p_face, s.p_total);
    }
}

// Both sides supersonic (Mbar^2 > 4/3 so the pressure diffusion is off):
// the flux is the upwind side's physical flux and does not depend on the
// downwind state at all (F off; F depends on both alpha rho by design).
TEST(AusmFlux, SupersonicUpwinding) {
  gg::DensePacking dp;
  dp.dissipation_F = false;
  const gg::AusmSide L = make_side(2e-3, kRho, 250, 10, 0, 1.0, 3e5, 7.5e3, 50.0, 3e-3);
  const gg::AusmSide R1 = make_side(1e-3, kRho, 180, -30, 5, 4.0, 1e5, 3.0e3, 70.0, 1e-3);
  const gg::AusmSide R2 = make_side(5e-4, kRho, 300, 0, 1, 0.3, 2e5, 1.0e3, 30.0, 6e-4);
  for (const gg::AusmSide* R : {&R1, &R2}) {
    const gg::AusmFaceFlux f = flux(L, *R, 0, dp);
    const double m = L.alpha_rho * L.u[0];
    expect_close(f.mass, m, 1e-14);
    expect_close(f.momentum[0], m * L.u[0] + L.p_total, 1e-14);
    expect_close(f.momentum[1], m * L.u[1], 1e-14);
    EXPECT_EQ(f.momentum[2], 0.0);
    expect_close(f.pte, m * L.pte_specific, 1e-14);
    expect_close(f.internal, m * L.e_specific, 1e-14);
    EXPECT_EQ(f.alpha_face, L.alpha);
    EXPECT_EQ(f.u_face, L.u[0]);
  }
  // Leftward supersonic: right state wins.
  gg::AusmSide Lm = R1, Rm = L;
  for (int k = 0; k < 3; ++k) {
    Lm.u[k] = -Lm.u[k];
    Rm.u[k] = -Rm.u[k];
  }
  const gg::AusmFaceFlux f = flux(Lm, Rm, 0, dp);
  const double m = Rm.alpha_rho * Rm.u[0];
  expect_close(f.mass, m, 1e-14);
  expect_close(f.momentum[0], m * Rm.u[0] + Rm.p_total, 1e-14);
  expect_close(f.momentum[1], m * Rm.u[1], 1e-14);
  EXPECT_EQ(f.alpha_face, Rm.alpha);
}

// The lead's consistency requirement: equal velocity and equal (here zero or
// uniform) solids pressure across an alpha jump give mdot == u * ar_up bit
// for bit. Theta = 0 (c = 0: supersonic branch, F = 0 automatically, even
// with F and G on and a dense bed), and c > 0 with F off in both branches.
// With eq. 4.15 as printed ((c12 + eps) on top of 4.16's eps) the c = 0 case
// would give 2 u ar_up and fail.
TEST(AusmFlux, UniformVelocityAlphaJumpExactMassFlux) {
  for (const double u : {37.0, -12.5, 1e-3, -3e3}) {
    // Theta = 0, zero solids pressure, both switches on, dense and dilute.
    for (const double at : {1e-3, 0.45, 0.62}) {
      gg::DensePacking dp;
      const gg::AusmSide L = make_side(0.3 * at, kRho, u, 2.0, 0, 0.0, 3e5, 0.0, 0.0, at);
      const gg::AusmSide R = make_side(0.1 * at, kRho, u, 2.0, 0, 0.0, 1e5, 0.0, 0.0, 0.5 * at);
      const gg::AusmFaceFlux f = flux(L, R, 0, dp);
      const gg::AusmSide& up = u >= 0 ? L : R;
      EXPECT_EQ(f.mass, u * up.alpha_rho) << "u " << u << " at " << at;
      EXPECT_EQ(f.momentum[0], f.mass * u);
      EXPECT_EQ(f.momentum[1], f.mass * 2.0);
      EXPECT_EQ(f.alpha_face, up.alpha);
      EXPECT_EQ(f.u_face, u);
      EXPECT_EQ(f.u_advect, u);
      expect_close(f.alpha_face * f.u_face * kRho, f.mass, 1e-15);  // volume flux == mdot/rho
      EXPECT_TRUE(all_finite(f));
    }
    // c > 0, uniform nonzero pressure, F off: subsonic (c = 5e3) and
    // supersonic (c = 1e-3) branches.
    for (const double c : {5e3, 1e-3}) {
      gg::DensePacking dp;
      dp.dissipation_F = false;
      const gg::AusmSide L = make_side(0.2, kRho, u, 0, 0, 0.3, 3e5, 2.5e4, c, 0.4);
      const gg::AusmSide R = make_side(0.05, kRho, u, 0, 0, 0.9, 1e5, 2.5e4, 0.5 * c, 0.1);
      const gg::AusmFaceFlux f = flux(L, R, 0, dp);
      const gg::AusmSide& up = u >= 0 ? L : R;
      EXPECT_EQ(f.mass, u * up.alpha_rho) << "u " << u << " c " << c;
      EXPECT_EQ(f.p_face, 2.5e4);
      EXPECT_EQ(f.momentum[0], f.mass * u + 2.5e4);
      EXPECT_EQ(f.alpha_face, up.alpha);
    }
  }
}

// Absent bins: alpha rho = 0 (or negative from truncation) on both sides
// gives exactly zero fluxes with no NaN, whatever the other fields hold
// (including c = 0 and nonzero velocity / pressure / c).
TEST(AusmFlux, AbsentBinGivesExactZero) {
  gg::DensePacking dp;
  const gg::AusmSide states[] = {
      make_side(0.0, kRho, 0, 0, 0, 0.0, 0.0, 0.0, 0.0, 0.0),
      make_side(0.0, kRho, 15, -3, 2, 1.0, 3e5, 1e3, 40.0, 0.6),
      make_side(-1e-18, kRho, -7, 0, 0, 0.0, 3e5, 0.0, 0.0, 0.3),
  };
  for (const gg::AusmSide& L : states)
    for (const gg::AusmSide& R : states)
      for (int dir = 0; dir < 3; ++dir) {
        const gg::AusmFaceFlux f = flux(L, R, dir, dp);
        expect_all_zero(f);
        EXPECT_TRUE(all_finite(f));
      }
  // Present on one side only: finite, and flux leaves the occupied side.
  const gg::AusmSide occ = make_side(0.1, kRho, 5, 0, 0, 0.0, 3e5, 0.0, 0.0, 0.1);
  const gg::AusmFaceFlux f = flux(occ, states[0], 0, dp);
  EXPECT_TRUE(all_finite(f));
  EXPECT_GT(f.mass, 0.0);
}

// Theta = 0 (c_mix = 0) anywhere must not produce NaN/inf, including
// opposing velocities, pressure jumps with friction-like pressure and one
// empty side; both switch settings.
TEST(AusmFlux, ZeroCompactionSpeedNoNaN) {
  const gg::AusmSide a = make_side(0.3, kRho, 10, 1, 0, 0.0, 3e5, 0.0, 0.0, 0.6);
  const gg::AusmSide b = make_side(0.2, kRho, -10, 0, 0, 0.0, 3e5, 0.0, 0.0, 0.55);
  const gg::AusmSide c = make_side(0.3, kRho, 0, 0, 0, 0.0, 3e5, 1e5, 0.0, 0.62);
  const gg::AusmSide d = make_side(0.0, kRho, 0, 0, 0, 0.0, 0.0, 0.0, 0.0, 0.0);
  const gg::AusmSide e = make_side(0.01, kRho, 0, 0, 0, 0.0, 3e5, 0.0, 0.0, 0.02);
  const gg::AusmSide* all[] = {&a, &b, &c, &d, &e};
  for (const bool G : {true, false})
    for (const bool F : {true, false}) {
      gg::DensePacking dp;
      dp.modification_G = G;
      dp.dissipation_F = F;
      for (const gg::AusmSide* L : all)
        for (const gg::AusmSide* R : all) EXPECT_TRUE(all_finite(flux(*L, *R, 0, dp)));
    }
  // Both at rest, zero pressure: no flux at all.
  gg::DensePacking dp;
  const gg::AusmFaceFlux f = flux(e, make_side(0.3, kRho, 0, 0, 0, 0, 3e5, 0, 0, 0.3), 0, dp);
  EXPECT_EQ(f.mass, 0.0);
  EXPECT_EQ(f.momentum[0], 0.0);
}

// G switch: Kp, Ku, sigma are the dilute 0.25, 0.75, 0.75 at or below
// alpha_c whether or not the modification is on; above alpha_c they move
// towards the packed 1, 1, 0, reached at alpha_max (D = 1), and the whole
// flux changes only there.
TEST(AusmDensePacking, GSwitchActsOnlyAboveAlphaC) {
  gg::DensePacking on, off;
  off.modification_G = false;
  for (const double aM : {0.0, 0.1, 0.3, 0.5}) {
    const gg::AusmCoefficients k = gg::ausm_dense_coefficients(aM, 0.65, on);
    const gg::AusmCoefficients k0 = gg::ausm_dense_coefficients(aM, 0.65, off);
    EXPECT_EQ(k.G, 2.0);
    EXPECT_EQ(k.Kp, 0.25);
    EXPECT_EQ(k.Ku, 0.75);
    EXPECT_EQ(k.sigma, 0.75);
    EXPECT_EQ(k0.Kp, k.Kp);
    EXPECT_EQ(k0.Ku, k.Ku);
    EXPECT_EQ(k0.sigma, k.sigma);
  }
  // zeta = (0.6 - 0.5)/(0.65 - 0.5) = 2/3, G = 2(1 - 4/9) = 10/9,
  // 1 - G/2 = 4/9: Kp = 0.25 + 0.75*4/9 = 7/12, Ku = 0.75 + 0.25*4/9 = 31/36,
  // sigma = 0.75 * 5/9 = 5/12.
  const gg::AusmCoefficients k = gg::ausm_dense_coefficients(0.6, 0.65, on);
  EXPECT_NEAR(k.G, 10.0 / 9.0, 1e-14);
  EXPECT_NEAR(k.Kp, 7.0 / 12.0, 1e-14);
  EXPECT_NEAR(k.Ku, 31.0 / 36.0, 1e-14);
  EXPECT_NEAR(k.sigma, 5.0 / 12.0, 1e-14);
  const gg::AusmCoefficients k0 = gg::ausm_dense_coefficients(0.6, 0.65, off);
  EXPECT_EQ(k0.Kp, 0.25);
  EXPECT_EQ(k0.Ku, 0.75);
  EXPECT_EQ(k0.sigma, 0.75);
  for (const double aM : {0.65, 0.7}) {
    const gg::AusmCoefficients kp = gg::ausm_dense_coefficients(aM, 0.65, on);
    EXPECT_EQ(kp.G, 0.0);
    EXPECT_EQ(kp.Kp, 1.0);
    EXPECT_EQ(kp.Ku, 1.0);
    EXPECT_EQ(kp.sigma, 0.0);
  }
  // Whole flux, F off so only G can act; a subsonic state with pressure and
  // velocity jumps (both diffusion terms active).
  on.dissipation_F = off.dissipation_F = false;
  for (const double at : {0.3, 0.5, 0.58}) {
    const gg::AusmSide L = make_side(0.5 * at, kRho, 3, 0, 0, 0.2, 3e5, 4.0e5, 30.0, at);
    const gg::AusmSide R = make_side(0.4 * at, kRho, -1, 0, 0, 0.1, 3e5, 2.0e5, 25.0, 0.9 * at);
    const gg::AusmFaceFlux a = flux(L, R, 0, on), b = flux(L, R, 0, off);
    if (at <= 0.5) {
      EXPECT_EQ(a.mass, b.mass) << at;
      EXPECT_EQ(a.momentum[0], b.momentum[0]) << at;
    } else {
      EXPECT_GT(std::fabs(a.mass - b.mass), 1e-6 * std::fabs(b.mass)) << at;
      EXPECT_GT(std::fabs(a.momentum[0] - b.momentum[0]), 1e-6 * std::fabs(b.momentum[0])) << at;
    }
  }
}

// F: zero when alpha_M <= 0 or when alpha rho_L == alpha rho_R; otherwise
// equal to the hand formula and dissipative (mass moves from the larger
// alpha rho to the smaller).
TEST(AusmDensePacking, DissipationFVanishesAndHasHandValue) {
  gg::DensePacking on, off;
  off.dissipation_F = false;
  // alpha_M <= 0 (inconsistent with a present bin, but F must vanish).
  for (const double at : {0.0, -1e-12}) {
    const gg::AusmSide L = make_side(0.1, kRho, 3, 0, 0, 0.5, 3e5, 1e4, 30.0, at);
    const gg::AusmSide R = make_side(0.05, kRho, 1, 0, 0, 0.5, 3e5, 5e3, 25.0, at);
    EXPECT_EQ(flux(L, R, 0, on).mass, flux(L, R, 0, off).mass) << at;
  }
  // Equal alpha rho, different velocity, pressure, Theta, dense.
  {
    const gg::AusmSide L = make_side(0.3, kRho, 3, 1, 0, 0.5, 3e5, 6e5, 30.0, 0.6);
    const gg::AusmSide R = make_side(0.3, kRho, -2, 0, 0, 0.1, 1e5, 4e5, 20.0, 0.58);
    EXPECT_EQ(flux(L, R, 0, on).mass, flux(L, R, 0, off).mass);
  }
  // Hand value: c_L = c_R = 40 -> c_raw = 40; u = 0, p equal -> M12 = 0;
  // alpha_M = 0.6, alpha_max = 0.65; alpha rho 750 vs 500.
  // F = 40 * 1 * (0.6/0.65) * 125 = 4615.384615...
  {
    const gg::AusmSide L = make_side(0.3, kRho, 0, 0, 0, 0.5, 3e5, 1e5, 40.0, 0.6);
    const gg::AusmSide R = make_side(0.2, kRho, 0, 0, 0, 0.5, 3e5, 1e5, 40.0, 0.5);
    const gg::AusmFaceFlux f = flux(L, R, 0, on);
    expect_close(f.mass, 40.0 * (0.6 / 0.65) * 125.0, 1e-13);
    EXPECT_EQ(flux(L, R, 0, off).mass, 0.0);
    const gg::AusmFaceFlux g = flux(R, L, 0, on);  // reversed jump
    expect_close(g.mass, -40.0 * (0.6 / 0.65) * 125.0, 1e-13);
  }
  // With |M12| > 0 and G < 2, the [1 + |M12|(1 - G/2)] factor: compare the
  // F part against the formula built from the header's own M12 and G.
  {
    const gg::AusmSide L = make_side(0.32, kRho, 6, 0, 0, 0.5, 3e5, 1e5, 40.0, 0.62);
    const gg::AusmSide R = make_side(0.2, kRho, 6, 0, 0, 0.5, 3e5, 1e5, 40.0, 0.5);
    const gg::AusmFaceFlux a = flux(L, R, 0, on), b = flux(L, R, 0, off);
    const double M12 = b.u_advect / (40.0 + 1e-10);
    const gg::AusmCoefficients k = gg::ausm_dense_coefficients(0.62, 0.65, on);
    const double F = 40.0 * (1.0 + std::fabs(M12) * (1.0 - 0.5 * k.G)) * (0.62 / 0.65) * 0.5 *
                     (L.alpha_rho - R.alpha_rho);
    expect_close(a.mass - b.mass, F, 1e-12);
    EXPECT_GT(a.mass - b.mass, 0.0);
  }
}

// F from the friction onset (granular.dense_packing.dissipation_onset:
// friction, the default). Fails if F acts on a face whose larger total
// solids fraction is at or below alpha_c (a resting alpha 0.47 layer's top
// would creep upward), if it differs from the literal F past it, or if the
// time step's speed lambda does not switch with it.
TEST(AusmDensePacking, DissipationFromTheFrictionOnsetOnly) {
  gg::DensePacking literal, onset;
  onset.F_from_friction_onset = true;
  auto F_part = [](const gg::AusmSide& L, const gg::AusmSide& R, const gg::DensePacking& dp) {
    gg::DensePacking off = dp;
    off.dissipation_F = false;
    return flux(L, R, 0, dp).mass - flux(L, R, 0, off).mass;
  };
  // A layer's top: alpha 0.47 against empty, and a dense cell just at alpha_c.
  for (const double at : {0.47, 0.5}) {
    const gg::AusmSide L = make_side(0.5 * at, kRho, -0.01, 0, 0, 1e-7, 3e5, 50.0, 2e-3, at);
    const gg::AusmSide R = make_side(0.0, kRho, 0, 0, 0, 0, 3e5, 0.0, 0.0, 0.0);
    EXPECT_GT(F_part(L, R, literal), 0.0) << at;
    EXPECT_EQ(F_part(L, R, onset), 0.0) << at;
    EXPECT_GT(gg::dense_packing_speed(2e-3, 0.01, at, 0.65, literal), 0.0) << at;
    EXPECT_EQ(gg::dense_packing_speed(2e-3, 0.01, at, 0.65, onset), 0.0) << at;
  }
  // Past the onset on either side of the face, and at packing: the literal F.
  for (const double at : {0.52, 0.62, 0.65}) {
    const gg::AusmSide L = make_side(0.32, kRho, 6, 0, 0, 0.5, 3e5, 1e5, 40.0, at);
    const gg::AusmSide R = make_side(0.2, kRho, 6, 0, 0, 0.5, 3e5, 1e5, 40.0, 0.3);
    EXPECT_GT(F_part(L, R, onset), 0.0) << at;
    EXPECT_EQ(F_part(L, R, onset), F_part(L, R, literal)) << at;
    EXPECT_EQ(F_part(R, L, onset), F_part(R, L, literal)) << at;
    EXPECT_EQ(gg::dense_packing_speed(40.0, 6.0, at, 0.65, onset),
              gg::dense_packing_speed(40.0, 6.0, at, 0.65, literal)) << at;
  }
}

// Upwinding choices: alpha rho and alpha_face follow the sign of M12, Psi
// and u_face the sign of mdot. F can make them differ: M12 > 0 while a big
// alpha rho jump towards the left makes mdot < 0.
TEST(AusmFlux, UpwindingOfAlphaByMachAndPsiByMassFlux) {
  gg::DensePacking dp;
  const gg::AusmSide L = make_side(0.05, kRho, 0.5, 1, 0, 0.5, 3e5, 1e5, 40.0, 0.6);
  const gg::AusmSide R = make_side(0.4, kRho, 0.3, 2, 0, 0.1, 1e5, 1e5, 40.0, 0.6);
  const gg::AusmFaceFlux f = flux(L, R, 0, dp);
  ASSERT_GT(f.u_advect, 0.0);
  ASSERT_LT(f.mass, 0.0);
  EXPECT_EQ(f.alpha_face, L.alpha);  // by M12
  EXPECT_EQ(f.u_face, R.u[0]);       // by mdot
  expect_close(f.momentum[1], f.mass * R.u[1], 1e-15);
  expect_close(f.pte, f.mass * R.pte_specific, 1e-15);
  expect_close(f.internal, f.mass * R.e_specific, 1e-15);
}

// Mirror symmetry (reflection in the face plane): swapping L and R and
// negating the normal velocity negates the
// mass, tangential momentum, PTE and internal energy fluxes (mass bit for
// bit), keeps the normal momentum flux and swaps alpha_face consistently.
TEST(AusmFlux, MirrorSymmetry) {
  struct Pair {
    gg::AusmSide L, R;
  };
  const Pair pairs[] = {
      {make_side(1e-3, kRho, 40, 3, -2, 2.0, 3e5, 3.0e3, 80.0, 2e-3),
       make_side(5e-4, kRho, 25, -1, 1, 1.0, 2e5, 1.5e3, 60.0, 1e-3)},
      {make_side(0.3, kRho, 12, 1, -4, 0.1, 3e5, 8.0e5, 9.0, 0.58),
       make_side(0.25, kRho, -7, 0, -9, 0.2, 1e5, 5.0e5, 7.0, 0.55)},
      {make_side(0.05, kRho, 300, 5, 0, 1.0, 3e5, 1.0e3, 30.0, 0.1),
       make_side(0.02, kRho, 10, 0, 0, 1.0, 2e5, 5.0e2, 20.0, 0.05)},
      {make_side(0.3, kRho, 0.5, 1, 0, 0.0, 3e5, 0.0, 0.0, 0.6),
       make_side(0.1, kRho, 0.5, 2, 0, 0.0, 1e5, 0.0, 0.0, 0.6)},
  };
  gg::DensePacking dp;
  for (const Pair& p : pairs) {
    gg::AusmSide Lm = p.R, Rm = p.L;
    Lm.u[0] = -Lm.u[0];
    Rm.u[0] = -Rm.u[0];
    const gg::AusmFaceFlux f = flux(p.L, p.R, 0, dp), g = flux(Lm, Rm, 0, dp);
    ASSERT_NE(f.mass, 0.0);
    EXPECT_EQ(g.mass, -f.mass);
    expect_close(g.momentum[0], f.momentum[0], 1e-14);
    expect_close(g.momentum[1], -f.momentum[1], 1e-14);
    expect_close(g.momentum[2], -f.momentum[2], 1e-14);
    expect_close(g.pte, -f.pte, 1e-14);
    expect_close(g.internal, -f.internal, 1e-14);
    EXPECT_EQ(g.alpha_face, f.alpha_face);  // the same physical side
    EXPECT_EQ(g.u_face, -f.u_face);
  }
}

// ------------------------------------------------------- device callable --

// Called from a named functor (CUDA-safe) in a parallel_reduce; results must
// equal the host call.
namespace {
struct AusmKernel {
  KOKKOS_INLINE_FUNCTION void operator()(const int i, double& sum) const {
    gg::AusmSide L, R;
    L.alpha = 0.2 + 1e-3 * i;
    L.alpha_rho = 2500.0 * L.alpha;
    L.u[0] = 3.0;
    L.p_total = 2e5;
    L.c_mix = 20.0;
    L.alpha_solid_total = L.alpha + 0.35;
    R.alpha = 0.1;
    R.alpha_rho = 250.0;
    R.u[0] = -1.0;
    R.p_total = 1e5;
    R.c_mix = (i % 2) ? 0.0 : 15.0;
    R.alpha_solid_total = 0.5;
    gg::DensePacking dp;
    gg::AusmFaceFlux f;
    gg::ausm_up_flux(L, R, 0, dp, f);
    sum += f.mass + 1e-3 * f.momentum[0];
  }
};
}  // namespace

TEST(AusmFlux, RunsInsideKernel) {
  const int n = 32;
  double dev = 0.0;
  Kokkos::parallel_reduce("ausm_flux_test", Kokkos::RangePolicy<>(0, n), AusmKernel(), dev);
  double host = 0.0;
  AusmKernel k;
  for (int i = 0; i < n; ++i) k(i, host);
  EXPECT_TRUE(std::isfinite(dev));
  EXPECT_NE(host, 0.0);
  EXPECT_NEAR(dev, host, 1e-12 * std::fabs(host));
}
