// Unit tests for the granular closures (dissertation Ch. 3, PHYSICS.md).
// Hand values are worked in the comments; tolerances are relative unless
// stated otherwise.

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <cmath>
#include <random>

#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/physics/granular/compaction_speed.hpp"
#include "grainshock/physics/granular/drag.hpp"
#include "grainshock/physics/granular/friction.hpp"
#include "grainshock/physics/granular/heat_transfer.hpp"
#include "grainshock/physics/granular/max_packing.hpp"
#include "grainshock/physics/granular/pte_terms.hpp"
#include "grainshock/physics/granular/radial_distribution.hpp"
#include "grainshock/physics/granular/solids_pressure.hpp"

namespace gg = grainshock::granular;

namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_rel(double actual, double expected, double rtol) {
  EXPECT_NEAR(actual, expected, rtol * std::fabs(expected))
      << "actual " << actual << " expected " << expected;
}

}  // namespace

// ---------------------------------------------------------------- g0 ------

// alpha = 0.3, eq. 5.6: 1/0.7 + 1.5*0.3/0.7^2 = 1.4285714 + 0.9183673
//                                             = 2.3469388.
TEST(GranularRdf, LebowitzSingleBinMatchesEq56) {
  const double hand = 2.3469387755102042;
  expect_rel(gg::lebowitz_g0_single(0.3), hand, 1e-14);
  const double a[1] = {0.3}, d[1] = {1e-4};
  expect_rel(gg::lebowitz_g0(a, d, 1, 0, 0), hand, 1e-14);
}

// One size split into two bins must see the same g0 for every pair.
TEST(GranularRdf, LebowitzIdenticalBinsReduceToSingleBin) {
  const double a[2] = {0.12, 0.18}, d[2] = {5e-5, 5e-5};
  const double g1 = gg::lebowitz_g0_single(0.3);
  for (int l = 0; l < 2; ++l)
    for (int m = 0; m < 2; ++m) expect_rel(gg::lebowitz_g0(a, d, 2, l, m), g1, 1e-13);
}

// alpha = {0.2, 0.1}, d = {100, 50} um: alpha_g = 0.7,
// S = 0.2/1e-4 + 0.1/5e-5 = 4000 1/m.
// g0_12 = 1/0.7 + 3*(1e-4*5e-5)/(0.49*1.5e-4)*4000 = 1.4285714 + 0.8163265
//       = 2.2448980;  g0_11 = 1.4285714 + 3e-8/(0.49*2e-4)*4000 = 2.6530612;
// g0_22 = 1.4285714 + 7.5e-9/(0.49*1e-4)*4000 = 2.0408163.
TEST(GranularRdf, LebowitzTwoSizesHandValues) {
  const double a[2] = {0.2, 0.1}, d[2] = {1e-4, 5e-5};
  expect_rel(gg::lebowitz_g0(a, d, 2, 0, 1), 2.2448979591836737, 1e-13);
  expect_rel(gg::lebowitz_g0(a, d, 2, 1, 0), 2.2448979591836737, 1e-13);
  expect_rel(gg::lebowitz_g0(a, d, 2, 0, 0), 2.6530612244897960, 1e-13);
  expect_rel(gg::lebowitz_g0(a, d, 2, 1, 1), 2.0408163265306123, 1e-13);
}

// Eq. 5.7 at alpha = 0.3: 2.3469388 + 0.09/(2*0.343) = 2.4781341; its
// polydisperse (BMCSL) form must reduce to it; and CS > Lebowitz (Fig. 5.22).
TEST(GranularRdf, CarnahanStarlingSingleAndPolyForm) {
  expect_rel(gg::carnahan_starling_g0(0.3), 2.478134110787172, 1e-14);
  const double a[2] = {0.1, 0.2}, d[2] = {3e-5, 3e-5};
  expect_rel(gg::carnahan_starling_g0(a, d, 2, 0, 1), 2.478134110787172, 1e-13);
  expect_rel(gg::radial_distribution(gg::RdfModel::CarnahanStarling, a, d, 2, 1, 1),
             2.478134110787172, 1e-13);
  expect_rel(gg::radial_distribution(gg::RdfModel::Lebowitz, a, d, 2, 1, 1),
             2.3469387755102042, 1e-13);
  for (double al = 0.05; al < 0.65; al += 0.05)
    EXPECT_GT(gg::carnahan_starling_g0(al), gg::lebowitz_g0_single(al));
}

TEST(GranularRdf, DiluteLimitAndFiniteWhenPacked) {
  const double a0[2] = {0.0, 0.0}, d[2] = {1e-4, 1e-5};
  EXPECT_DOUBLE_EQ(gg::lebowitz_g0(a0, d, 2, 0, 1), 1.0);
  EXPECT_DOUBLE_EQ(gg::carnahan_starling_g0(a0, d, 2, 0, 1), 1.0);
  const double abad[2] = {0.6, 0.5};  // alpha_t > 1: corrupted state
  EXPECT_TRUE(std::isfinite(gg::lebowitz_g0(abad, d, 2, 0, 1)));
  EXPECT_TRUE(std::isfinite(gg::carnahan_starling_g0(abad, d, 2, 0, 1)));
  EXPECT_TRUE(std::isfinite(gg::lebowitz_g0_single(1.0)));
}

// ------------------------------------------------------ solids pressure ----

// Eq. 3.12, alpha = 0.3, rho = 2500, Theta = 0.01, e = 0.9, g0 = 2.3469388:
// 0.3*2500*0.01 * (1 + 2*1.9*0.3*2.3469388) = 7.5 * 3.6755102 = 27.566327 Pa.
TEST(GranularSolidsPressure, MonodisperseHandValue) {
  const double g0 = gg::lebowitz_g0_single(0.3);
  expect_rel(gg::solids_pressure_mono(0.3, 2500.0, 0.01, 0.9, g0),
             27.566326530612244, 1e-13);
  const double a[1] = {0.3}, r[1] = {2500.0}, d[1] = {1e-4}, t[1] = {0.01};
  expect_rel(gg::solids_pressure_poly(0, a, r, d, t, 1, 0.9), 27.566326530612244,
             1e-13);
}

// PHYSICS.md: 3.13 must reduce to 3.12 for identical bins. One bin of
// alpha = 0.3 split into halves of 0.15: each half carries half the pressure
// and the sum is 27.566327 Pa. Also with the Carnahan-Starling option.
TEST(GranularSolidsPressure, PolydisperseReducesToMonoForIdenticalBins) {
  const double a[2] = {0.15, 0.15}, r[2] = {2500.0, 2500.0}, d[2] = {1e-4, 1e-4},
               t[2] = {0.01, 0.01};
  const double p0 = gg::solids_pressure_poly(0, a, r, d, t, 2, 0.9);
  const double p1 = gg::solids_pressure_poly(1, a, r, d, t, 2, 0.9);
  expect_rel(p0, 0.5 * 27.566326530612244, 1e-13);
  expect_rel(p1, 0.5 * 27.566326530612244, 1e-13);
  expect_rel(gg::solids_pressure_poly_total(a, r, d, t, 2, 0.9), 27.566326530612244,
             1e-13);
  // unequal split (0.1 + 0.2) of the same size: total unchanged
  const double a2[2] = {0.1, 0.2};
  expect_rel(gg::solids_pressure_poly_total(a2, r, d, t, 2, 0.9), 27.566326530612244,
             1e-13);
  const double cs = gg::carnahan_starling_g0(0.3);
  const double a1[1] = {0.3};
  expect_rel(gg::solids_pressure_poly_total(a, r, d, t, 2, 0.9,
                                            gg::RdfModel::CarnahanStarling),
             gg::solids_pressure_mono(0.3, 2500.0, 0.01, 0.9, cs), 1e-13);
  expect_rel(gg::solids_pressure_poly(0, a1, r, d, t, 1, 0.9,
                                      gg::RdfModel::CarnahanStarling),
             gg::solids_pressure_mono(0.3, 2500.0, 0.01, 0.9, cs), 1e-13);
}

// Two different bins against eq. 3.14 written out literally with particle
// masses (3.16-3.20) -- an independent evaluation of the scaled formula.
// alpha = {0.2, 0.1}, rho = {2500, 1500}, d = {100, 50} um,
// Theta = {0.02, 0.05}, e = 0.9, g0 as in LebowitzTwoSizesHandValues.
// Hand (double precision, literal 3.14):
//   P_c,11 = 2(1+e) g0_11 a1^2 rho1 Theta1 = 3.8*2.6530612*0.04*2500*0.02
//          = 20.163265;  P_c,22 = 3.8*2.0408163*0.01*1500*0.05 = 5.8163265;
//   Delta_12 = 0.43127768 (m1 = 8x m2 by d^3 and 5/3 by rho: m1/m2 = 13.33),
//   P_c,12 = 0.08401835, P_c,21 = 17.702111 (Delta_21 = -Delta_12);
//   P_s,1 = 0.2*2500*0.02 + 20.163265 + 0.08401835 = 30.247284 Pa,
//   P_s,2 = 0.1*1500*0.05 + 17.702111 + 5.8163265  = 31.018438 Pa.
namespace {
double pc_literal(double al, double rl, double dl, double tl, double am,
                  double rm, double dm, double tm, double g0, double e) {
  const double ml = kPi / 6 * dl * dl * dl * rl, mm = kPi / 6 * dm * dm * dm * rm;
  const double m0 = ml + mm;
  const double nl = 6 * al / (kPi * dl * dl * dl), nm = 6 * am / (kPi * dm * dm * dm);
  const double dlm = 0.5 * (dl + dm);
  const double den = ml * ml * tl + mm * mm * tm;
  const double Delta =
      (ml * tl - mm * tm) /
      std::sqrt(ml * ml * tl * tl + mm * mm * tm * tm + tl * tm * (ml * ml + mm * mm));
  return kPi * (1 + e) * dlm * dlm * dlm * g0 * nl * nm * ml * mm * m0 * tl * tm /
         (3 * den) * std::pow(m0 * m0 * tl * tm / (den * (tl + tm)), 1.5) *
         (1 - 3 * Delta + 6 * Delta * Delta - 10 * Delta * Delta * Delta);
}
}  // namespace

TEST(GranularSolidsPressure, TwoSizesAgainstLiteralEq314) {
  const double a[2] = {0.2, 0.1}, r[2] = {2500.0, 1500.0}, d[2] = {1e-4, 5e-5},
               t[2] = {0.02, 0.05};
  const double g12 = gg::lebowitz_g0(a, d, 2, 0, 1);
  expect_rel(gg::collisional_pressure_pair(a[0], r[0], d[0], t[0], a[1], r[1], d[1],
                                           t[1], g12, 0.9),
             pc_literal(a[0], r[0], d[0], t[0], a[1], r[1], d[1], t[1], g12, 0.9),
             1e-11);
  expect_rel(gg::collisional_pressure_pair(a[1], r[1], d[1], t[1], a[0], r[0], d[0],
                                           t[0], g12, 0.9),
             17.702111091213233, 1e-10);
  expect_rel(gg::solids_pressure_poly(0, a, r, d, t, 2, 0.9), 30.24728365418004,
             1e-10);
  expect_rel(gg::solids_pressure_poly(1, a, r, d, t, 2, 0.9), 31.018437621825477,
             1e-10);
}

// 1 um grains (m ~ 1e-15 kg) with tiny Theta: the scaled evaluation must
// still match the literal one (which is fine in double here) and be finite.
TEST(GranularSolidsPressure, TinyGrainsAndTinyThetaStayAccurate) {
  const double pc = gg::collisional_pressure_pair(0.2, 2000, 1e-6, 1e-14, 0.05, 3000,
                                                  3e-6, 3e-14, 2.5, 0.5);
  expect_rel(pc, pc_literal(0.2, 2000, 1e-6, 1e-14, 0.05, 3000, 3e-6, 3e-14, 2.5, 0.5),
             1e-10);
  EXPECT_GT(std::fabs(pc), 0.0);
}

// Absent bins and Theta = 0 must give 0 (not NaN). A bin with Theta = 0
// next to a hot bin: P_c ~ Theta^{5/2} -> 0, so exactly 0.
TEST(GranularSolidsPressure, NoNaNForAbsentBinOrZeroTheta) {
  const double r[2] = {2500.0, 2500.0}, d[2] = {1e-4, 1e-5};
  const double a[2] = {0.3, 0.0}, t[2] = {0.01, 0.0};
  const double p0 = gg::solids_pressure_poly(0, a, r, d, t, 2, 0.9);
  const double p1 = gg::solids_pressure_poly(1, a, r, d, t, 2, 0.9);
  EXPECT_TRUE(std::isfinite(p0));
  expect_rel(p0, 27.566326530612244, 1e-13);  // bin 1 absent: pure 3.12
  EXPECT_EQ(p1, 0.0);
  const double az[2] = {0.2, 0.2}, tz[2] = {0.0, 0.0};
  EXPECT_EQ(gg::solids_pressure_poly(0, az, r, d, tz, 2, 0.9), 0.0);
  EXPECT_EQ(gg::solids_pressure_poly(1, az, r, d, tz, 2, 0.9), 0.0);
  const double th[2] = {0.0, 0.04};
  EXPECT_EQ(gg::collisional_pressure_pair(0.2, 2500, 1e-4, 0.0, 0.2, 2500, 1e-5, 0.04,
                                          2.0, 0.9),
            0.0);
  const double p = gg::solids_pressure_poly(1, az, r, d, th, 2, 0.9);
  EXPECT_TRUE(std::isfinite(p));
  EXPECT_GT(p, 0.0);
  const double aneg[2] = {-1e-17, 0.2}, tneg[2] = {-1e-9, 0.04};  // truncation noise
  EXPECT_TRUE(std::isfinite(gg::solids_pressure_poly(0, aneg, r, d, tneg, 2, 0.9)));
}

// Documents the model property noted in solids_pressure.hpp: for a large mass
// ratio at equal Theta the cubic in Delta is negative for the heavy bin's
// P_c,lm, but the pair sum is positive (cubic sum 2 + 12 Delta^2 > 0).
TEST(GranularSolidsPressure, PairSumPositiveForLargeMassRatio) {
  const double g0 = 3.0, th = 0.1;
  const double plm = gg::collisional_pressure_pair(0.25, 2500, 80e-6, th, 0.25, 2500,
                                                   10e-6, th, g0, 0.9);
  const double pml = gg::collisional_pressure_pair(0.25, 2500, 10e-6, th, 0.25, 2500,
                                                   80e-6, th, g0, 0.9);
  EXPECT_LT(plm, 0.0);  // Delta ~ 0.705: 1 - 2.12 + 2.98 - 3.50 < 0
  EXPECT_GT(plm + pml, 0.0);
}

// ------------------------------------------------------------ friction ----

TEST(GranularFriction, ZeroBelowCriticalFraction) {
  gg::FrictionParams fp;  // Fr = 0.1, alpha_c = 0.5
  EXPECT_EQ(gg::friction_pressure(0.3, 0.4999999, 0.65, fp), 0.0);
  EXPECT_EQ(gg::friction_pressure_mixture(0.0, 0.65, fp), 0.0);
  EXPECT_EQ(gg::friction_pressure_mixture_derivative(0.49, 0.65, fp), 0.0);
  EXPECT_EQ(gg::friction_pressure(0.3, 0.5, 0.65, fp), 0.0);  // (a_t - a_c)^2 = 0
  EXPECT_GT(gg::friction_pressure(0.3, 0.5001, 0.65, fp), 0.0);
}

// alpha_t = 0.6, alpha_max = 0.65, alpha_l = 0.2, Fr = 0.1:
// 0.1 * 0.1^2 / 0.05^5 * 0.2 = 0.1 * 0.01 / 3.125e-7 * 0.2 = 640 Pa.
TEST(GranularFriction, HandValueAndPartialPressureSplit) {
  gg::FrictionParams fp;
  expect_rel(gg::friction_pressure(0.2, 0.6, 0.65, fp), 640.0, 1e-12);
  expect_rel(gg::friction_pressure(0.4, 0.6, 0.65, fp) +
                 gg::friction_pressure(0.2, 0.6, 0.65, fp),
             gg::friction_pressure_mixture(0.6, 0.65, fp), 1e-14);
  fp.Fr = 0.05;
  expect_rel(gg::friction_pressure(0.2, 0.6, 0.65, fp), 320.0, 1e-12);
}

// Floor: for alpha_max - alpha_t < delta the denominator is delta^5.
// alpha_t = 0.6499999, delta = 1e-3: 0.1 * 0.1499999^2 / 1e-15 = 2.249997e12.
// At and beyond packing it stays finite, also with delta small (1e-8).
TEST(GranularFriction, FloorNearAndBeyondMaxPacking) {
  gg::FrictionParams fp;
  fp.delta = 1e-3;
  expect_rel(gg::friction_modulus(0.6499999, 0.65, fp), 2.249997e12, 1e-12);
  // just outside the floor the unfloored formula applies
  expect_rel(gg::friction_modulus(0.648, 0.65, fp), 0.1 * 0.148 * 0.148 / std::pow(0.002, 5),
             1e-10);
  fp.delta = 1e-8;
  for (double at : {0.65 - 1e-9, 0.65, 0.7, 1.0}) {
    EXPECT_TRUE(std::isfinite(gg::friction_pressure_mixture(at, 0.65, fp))) << at;
    EXPECT_TRUE(std::isfinite(gg::friction_pressure_mixture_derivative(at, 0.65, fp)))
        << at;
    EXPECT_GT(gg::friction_pressure_mixture(at, 0.65, fp), 0.0);
  }
}

// dP_fric,mix/dalpha against a central difference in the unfloored range,
// and continuity + monotonicity across the floor (see friction.hpp).
TEST(GranularFriction, DerivativeMatchesFiniteDifferenceAndIsContinuous) {
  gg::FrictionParams fp;
  fp.delta = 1e-3;
  for (double at : {0.52, 0.56, 0.6, 0.63, 0.645}) {
    const double h = 1e-7;
    const double fd = (gg::friction_pressure_mixture(at + h, 0.65, fp) -
                       gg::friction_pressure_mixture(at - h, 0.65, fp)) /
                      (2 * h);
    expect_rel(gg::friction_pressure_mixture_derivative(at, 0.65, fp), fd, 1e-6);
  }
  const double below = gg::friction_pressure_mixture_derivative(0.649 - 1e-12, 0.65, fp);
  const double above = gg::friction_pressure_mixture_derivative(0.649 + 1e-12, 0.65, fp);
  expect_rel(above, below, 1e-6);
  double prev = 0.0;
  for (double at = 0.5; at < 0.7; at += 1e-4) {
    const double v = gg::friction_pressure_mixture_derivative(at, 0.65, fp);
    EXPECT_GE(v, prev) << at;
    prev = v;
  }
}

// -------------------------------------------------------- Yu-Standish -----

TEST(GranularMaxPacking, EqualSizesGiveSingleSizeLimit) {
  const double a[3] = {0.1, 0.2, 0.15}, d[3] = {5e-5, 5e-5, 5e-5};
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a, d, 0.65, 3), 0.65);
  const double a1[1] = {0.4}, d1[1] = {1e-4};
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a1, d1, 0.65, 1), 0.65);
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a1, d1, 0.63, 1), 0.63);
  // sizes within r >= 0.741 pack like one size
  const double d2[2] = {80e-6, 70e-6};
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a, d2, 0.65, 2), 0.65);
}

// 80 and 10 um at 50/50, a^max = 0.65 (PHYSICS.md check: 0.755).
// r = 0.125; p = 0.65 + 0.65*0.35*(1 - 0.29375 + 0.021094) = 0.8154707;
// 1 - a/p = 0.2029153; (1 - r^2)/(2 - 0.65) = 0.7291667.
// coarse i: X = 1 - 0.7291667 = 0.2708333, sum = 0.2029153*0.5/0.2708333
//   = 0.3746128 -> a^T = 0.65/0.6253872 = 1.03935;
// fine i:   X = 0.7291667, sum = 0.1391419 -> a^T = 0.65/0.8608581 = 0.7550600.
// min = 0.7550600. PHYSICS.md quotes 0.755 to three digits, so the quoted
// check gets 2e-3 (half a unit in the last quoted digit plus margin) and the
// full hand value is checked tightly.
TEST(GranularMaxPacking, EightyTenMicronFiftyFifty) {
  const double a[2] = {0.25, 0.25}, d[2] = {80e-6, 10e-6};
  const double v = gg::yu_standish_max_packing(a, d, 0.65, 2);
  EXPECT_NEAR(v, 0.755, 2e-3);
  EXPECT_NEAR(v, 0.7550600039062217, 1e-12);
  // bin order must not matter (each pair is oriented by size)
  const double a2[2] = {0.25, 0.25}, d2[2] = {10e-6, 80e-6};
  EXPECT_NEAR(gg::yu_standish_max_packing(a2, d2, 0.65, 2), 0.7550600039062217, 1e-12);
  // only fractions matter, not alpha_t
  const double a3[2] = {0.05, 0.05};
  EXPECT_NEAR(gg::yu_standish_max_packing(a3, d, 0.65, 2), 0.7550600039062217, 1e-12);
}

// Same sizes at 70/30 (coarse/fine), which also distinguishes the two X_ij
// branches (50/50 is symmetric in them): x = 0.7/0.3,
// coarse i: sum = 0.2029153*0.3/0.2708333 = 0.2247677 -> 0.65/0.7752323
//   = 0.8384572; fine i: sum = 0.2029153*0.7/0.7291667 = 0.1947978
//   -> 0.65/0.8052022 = 0.8072506. min = 0.8072506.
// (With the X branches swapped it would be 0.709.)
TEST(GranularMaxPacking, EightyTenMicronSeventyThirty) {
  const double a[2] = {0.035, 0.015}, d[2] = {80e-6, 10e-6};
  EXPECT_NEAR(gg::yu_standish_max_packing(a, d, 0.65, 2), 0.807250621406707, 1e-12);
}

// 80/40/10 um at 0.5/0.25/0.25 (alpha = 0.2, 0.1, 0.1), same procedure:
// candidates 0.8307517 (80), 0.7827939 (40), 0.8049265 (10) -> 0.7827939.
TEST(GranularMaxPacking, ThreeSizesHandValue) {
  const double a[3] = {0.1, 0.2, 0.1}, d[3] = {40e-6, 80e-6, 10e-6};
  EXPECT_NEAR(gg::yu_standish_max_packing(a, d, 0.65, 3), 0.7827939177590388, 1e-12);
}

// The table a run builds once (coefficients of the sizes only) against the
// formula written out pair by pair for each cell, on random mixtures of
// five sizes from 5 to 400 um (pairs on both sides of r = 0.741), absent
// bins included, with per-bin single-size limits.
double yu_standish_pair_by_pair(const double* alpha, const double* d, const double* am, int n) {
  double at = 0;
  for (int l = 0; l < n; ++l) at += std::fmax(alpha[l], 0.0);
  double result = 1.0, fallback = 1.0;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    fallback = std::fmin(fallback, am[i]);
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      if (j == i || !(alpha[j] > 0.0)) continue;
      const double r = std::fmin(d[i], d[j]) / std::fmax(d[i], d[j]);
      if (r >= 0.741) continue;
      const double p = am[i] + am[i] * (1 - am[i]) * (1 - 2.35 * r + 1.35 * r * r);
      const double f = (1 - r * r) / (2 - am[i]);
      const double X = d[j] > d[i] ? f : 1 - f;
      sum += (1 - am[i] / p) * (alpha[j] / at) / X;
    }
    if (1 - sum <= 1e-12) continue;
    result = std::fmin(result, am[i] / (1 - sum));
    any = true;
  }
  return any ? result : fallback;
}

TEST(GranularMaxPacking, TableBuiltOnceServesEveryCell) {
  const double d[5] = {40e-6, 400e-6, 5e-6, 120e-6, 35e-6}, am[5] = {0.65, 0.63, 0.64, 0.65, 0.62};
  const auto table = gg::make_packing_table(d, am, 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int cell = 0; cell < 2000; ++cell) {
    double a[5];
    for (double& x : a) x = unit(rng) < 0.2 ? 0.0 : 0.12 * unit(rng);
    const double expected = yu_standish_pair_by_pair(a, d, am, 5);
    EXPECT_NEAR(gg::yu_standish_max_packing(table, a), expected, 1e-14 * expected) << cell;
  }
}

// Absent bins: only present sizes count; no solids at all -> single-size
// limit; never NaN/inf.
TEST(GranularMaxPacking, AbsentBinsAndEmptyCell) {
  const double d[2] = {80e-6, 10e-6};
  const double a_only_coarse[2] = {0.3, 0.0}, a_only_fine[2] = {0.0, 0.3};
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a_only_coarse, d, 0.65, 2), 0.65);
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a_only_fine, d, 0.65, 2), 0.65);
  const double a0[2] = {0.0, 0.0};
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(a0, d, 0.65, 2), 0.65);
  // trace of coarse in fine: continuous toward 0.65
  const double atrace[2] = {1e-12, 0.3};
  EXPECT_NEAR(gg::yu_standish_max_packing(atrace, d, 0.65, 2), 0.65, 1e-9);
  // absent coarse bin 1000x larger than the present (mutually r >= 0.741)
  // sizes: its alpha^T ~ 1e2 does not bind, so the result stays 0.65
  const double d3[3] = {1e-3, 1e-6, 1.1e-6}, a3[3] = {0.0, 0.2, 0.2};
  const double v = gg::yu_standish_max_packing(a3, d3, 0.65, 3);
  EXPECT_TRUE(std::isfinite(v));
  EXPECT_DOUBLE_EQ(v, 0.65);
  // per-bin limits: min over bins of a^max when all sizes equal
  const double am[2] = {0.63, 0.65}, dd[2] = {5e-5, 5e-5}, aa[2] = {0.2, 0.2};
  EXPECT_DOUBLE_EQ(gg::yu_standish_max_packing(aa, dd, am, 2), 0.63);
}

// ------------------------------------------------------ compaction speed --

// One bin, alpha = 0.3, alpha_max = 0.65, e = 0.9, Theta = 1, below alpha_c:
// (0.3/0.65)^{1/3} = 0.7728066; g0 = 1/(1 - 0.7728066) = 4.4014838;
// A = 1 + 3.8*0.3*4.4014838 = 6.0176915;
// alpha g0' = g0^2 * 0.7728066/3 = 4.9905253;
// alpha B = 3.8*(0.3*4.4014838 + 0.3*4.9905253) = 10.7068904;
// c^2 = 6.0176915 + (2/3)*36.212611 + 10.7068904 = 40.866323 m^2/s^2.
TEST(GranularCompactionSpeed, SingleBinHandValue) {
  gg::FrictionParams fp;
  const double a[1] = {0.3}, r[1] = {2500.0}, t[1] = {1.0};
  expect_rel(gg::mixture_compaction_speed_sq(a, r, t, 1, 0.9, 0.65, fp),
             40.866322889931105, 1e-12);
  expect_rel(gg::mixture_compaction_speed(a, r, t, 1, 0.9, 0.65, fp),
             std::sqrt(40.866322889931105), 1e-12);
}

// 3.29 must equal 3.28 for p = alpha rho Theta A(alpha) (g0 of 3.35):
// c^2 = (1/rho)[dp/dalpha|_Theta + (2/3) Theta (dp/dTheta|_alpha)^2/(rho alpha^2)],
// derivatives by central differences. Catches a wrong A, B or g0'.
TEST(GranularCompactionSpeed, Eq329EqualsEq328ByFiniteDifferences) {
  const double rho = 2500.0, e = 0.8, amax = 0.7;
  auto p = [&](double a, double th) {
    return gg::solids_pressure_mono(a, rho, th, e, gg::g0_mix_compaction(a, amax));
  };
  for (double a : {0.01, 0.2, 0.45, 0.6}) {
    for (double th : {1e-3, 2.0}) {
      const double ha = 1e-6 * a, ht = 1e-6 * th;
      const double dpda = (p(a + ha, th) - p(a - ha, th)) / (2 * ha);
      const double dpdt = (p(a, th + ht) - p(a, th - ht)) / (2 * ht);
      const double c2 = (dpda + (2.0 / 3.0) * th * dpdt * dpdt / (rho * a * a)) / rho;
      expect_rel(gg::collisional_compaction_speed_sq(a, th, e, amax), c2, 1e-6);
    }
  }
}

// Mixture averages 3.33-3.36: two bins (alpha 0.1/0.2, rho 1000/2500,
// Theta 2/0.5) equal one bin of alpha 0.3, rho_mix = (100+500)/0.3 = 2000,
// Theta_mix = (200+250)/600 = 0.75; above alpha_c friction adds
// c_fric^2 = dP_fric,mix/dalpha / rho_mix.
TEST(GranularCompactionSpeed, MixtureAveragesAndFriction) {
  gg::FrictionParams fp;
  const double a[2] = {0.1, 0.2}, r[2] = {1000.0, 2500.0}, t[2] = {2.0, 0.5};
  expect_rel(gg::mixture_compaction_speed_sq(a, r, t, 2, 0.9, 0.65, fp),
             gg::collisional_compaction_speed_sq(0.3, 0.75, 0.9, 0.65), 1e-13);
  const double ad[2] = {0.2, 0.4};  // alpha_mix = 0.6 > alpha_c
  const double rho_mix = (0.2 * 1000 + 0.4 * 2500) / 0.6;
  const double theta_mix = (0.2 * 1000 * 2 + 0.4 * 2500 * 0.5) / (0.2 * 1000 + 0.4 * 2500);
  const double h = 1e-7;
  const double fd = (gg::friction_pressure_mixture(0.6 + h, 0.65, fp) -
                     gg::friction_pressure_mixture(0.6 - h, 0.65, fp)) /
                    (2 * h);
  expect_rel(gg::mixture_compaction_speed_sq(ad, r, t, 2, 0.9, 0.65, fp),
             gg::collisional_compaction_speed_sq(0.6, theta_mix, 0.9, 0.65) + fd / rho_mix,
             1e-6);
}

TEST(GranularCompactionSpeed, NoNaNForEmptyColdOrPackedCells) {
  gg::FrictionParams fp;
  const double r[2] = {2500.0, 2500.0};
  const double a0[2] = {0.0, 0.0}, t[2] = {0.0, 0.0};
  EXPECT_EQ(gg::mixture_compaction_speed_sq(a0, r, t, 2, 0.9, 0.65, fp), 0.0);
  EXPECT_EQ(gg::mixture_compaction_speed(a0, r, t, 2, 0.9, 0.65, fp), 0.0);
  const double a1[2] = {0.2, 0.1};  // cold, below alpha_c
  EXPECT_EQ(gg::mixture_compaction_speed_sq(a1, r, t, 2, 0.9, 0.65, fp), 0.0);
  const double ap[2] = {0.35, 0.3};  // cold, at packing: friction only, finite
  fp.delta = 1e-6;
  const double c2 = gg::mixture_compaction_speed_sq(ap, r, t, 2, 0.9, 0.65, fp);
  EXPECT_TRUE(std::isfinite(c2));
  EXPECT_GT(c2, 0.0);
  const double tt[2] = {1.0, 1.0};  // hot at packing: g0_mix floored, finite
  EXPECT_TRUE(std::isfinite(gg::mixture_compaction_speed_sq(ap, r, tt, 2, 0.9, 0.65, fp)));
  EXPECT_EQ(gg::alpha_g0prime_mix(0.0, 0.65), 0.0);
}

// ----------------------------------------------------------------- drag ---

// Corrected 3.41: Cd = 0.44 for alpha_g Re >= 1000. Just below the switch
// 24/999.999 * (1 + 0.15 * 999.999^0.687) = 0.4382883, so the switch is
// nearly continuous (jump 0.0017, 0.4 %). The text's "<= 1000" would make
// Cd = 0.2551 at 5000 (24/5000 * (1 + 0.15*5000^0.687)); it must be 0.44.
TEST(GranularDrag, GidaspowCdSwitchCorrectedAndNearlyContinuous) {
  expect_rel(gg::gidaspow_drag_coefficient(999.999), 0.438288293692294, 1e-12);
  EXPECT_DOUBLE_EQ(gg::gidaspow_drag_coefficient(1000.0), 0.44);
  EXPECT_DOUBLE_EQ(gg::gidaspow_drag_coefficient(5000.0), 0.44);
  EXPECT_DOUBLE_EQ(gg::gidaspow_drag_coefficient(1e5), 0.44);
  EXPECT_NEAR(gg::gidaspow_drag_coefficient(1000.0 - 1e-9),
              gg::gidaspow_drag_coefficient(1000.0), 2e-3);
  // Stokes limit: Cd * Re -> 24
  expect_rel(gg::gidaspow_drag_coefficient(1e-6) * 1e-6, 24.0, 1e-4);
  EXPECT_TRUE(std::isfinite(gg::gidaspow_drag_coefficient(0.0)));
  expect_rel(gg::gidaspow_cd_times_re(0.0), 24.0, 1e-15);
  expect_rel(gg::gidaspow_cd_times_re(60.0), 60.0 * gg::gidaspow_drag_coefficient(60.0),
             1e-14);
}

// Wen-Yu branch: alpha_g = 0.9, alpha_m = 0.1, rho_g = 1.2, mu_g = 1.8e-5,
// d = 100 um, slip = 10 m/s: Re = 1.2*10*1e-4/1.8e-5 = 66.667, alpha_g Re = 60,
// Cd = 24/60 (1 + 0.15*60^0.687) = 0.4*(1 + 0.15*16.656736) = 1.3994042,
// K = 0.75*1.3994042*1.2*0.9*0.1*10 / (1e-4 * 0.9^2.65 = 0.75638455e-4)
//   = 14985.993 kg/m^3/s.
TEST(GranularDrag, GidaspowWenYuHandValue) {
  expect_rel(gg::gidaspow_exchange_coefficient(0.9, 0.1, 1.2, 1.8e-5, 1e-4, 10.0),
             14985.993301553393, 1e-10);
  expect_rel(gg::gidaspow_exchange_coefficient(0.9, 0.1, 1.2, 1.8e-5, 1e-4, -10.0),
             14985.993301553393, 1e-10);
  // zero slip: Stokes, K = 18 mu alpha_m / (d^2 alpha_g^2.65) = 4283.5354
  expect_rel(gg::gidaspow_exchange_coefficient(0.9, 0.1, 1.2, 1.8e-5, 1e-4, 0.0),
             4283.5353984570365, 1e-10);
}

// Ergun branch, one bin alpha = 0.5 (alpha_g = 0.5):
// 150*0.5*0.5*1.8e-5/(0.5*1e-8) + 1.75*1.2*0.5*10/1e-4 = 135000 + 105000
// = 240000 kg/m^3/s (identical to the text's alpha_m^2 for one bin).
// Two identical bins of 0.25 each must give half each (see drag.hpp).
TEST(GranularDrag, GidaspowErgunHandValueAndBinSplit) {
  expect_rel(gg::gidaspow_exchange_coefficient(0.5, 0.5, 1.2, 1.8e-5, 1e-4, 10.0),
             240000.0, 1e-12);
  expect_rel(gg::gidaspow_exchange_coefficient(0.5, 0.25, 1.2, 1.8e-5, 1e-4, 10.0),
             120000.0, 1e-12);
  EXPECT_EQ(gg::gidaspow_exchange_coefficient(0.5, 0.0, 1.2, 1.8e-5, 1e-4, 10.0), 0.0);
  EXPECT_EQ(gg::gidaspow_exchange_coefficient(1.0, 0.0, 1.2, 1.8e-5, 1e-4, 0.0), 0.0);
  EXPECT_TRUE(std::isfinite(gg::gidaspow_exchange_coefficient(0.0, 1.0, 1.2, 1.8e-5,
                                                              1e-4, 10.0)));
}

// Syamlal 5.3: alpha = 0.2/0.1, rho = 2500/1500, d = 100/50 um, g0 = 2.2449,
// e = 0.9, |dv| = 2:
// 3*1.9*(pi/2)*0.2*2500*0.1*1500*(1.5e-4)^2*2.2449*2
//   / (2 pi (2500e-12 + 1500*1.25e-13)) = 4017326.9 kg/m^3/s.
// The factor 3 is checked against 3.46 (which lacks it) by ratio.
TEST(GranularDrag, SyamlalFactorThreeAndGeraTerm) {
  const double K = gg::syamlal_drag_coefficient(0.2, 2500, 1e-4, 0.1, 1500, 5e-5,
                                                2.2449, 0.9, 2.0);
  expect_rel(K, 4017326.8604651154, 1e-12);
  const double k346 = (kPi / 2) * 0.2 * 2500 * 0.1 * 1500 * (1.5e-4 * 1.5e-4) * 2.2449 /
                      (2 * kPi * (2500 * 1e-12 + 1500 * 1.25e-13)) * 1.9 * 2.0;
  expect_rel(K / k346, 3.0, 1e-13);
  // symmetric in (l, m)
  expect_rel(gg::syamlal_drag_coefficient(0.1, 1500, 5e-5, 0.2, 2500, 1e-4, 2.2449, 0.9,
                                          -2.0),
             K, 1e-14);
  // Gera: + S_coef P_c; C_fr adds C_fr pi^2/8 to pi/2
  expect_rel(gg::syamlal_drag_coefficient(0.2, 2500, 1e-4, 0.1, 1500, 5e-5, 2.2449, 0.9,
                                          2.0, 0.0, 0.3, 100.0),
             K + 30.0, 1e-13);
  expect_rel(gg::syamlal_drag_coefficient(0.2, 2500, 1e-4, 0.1, 1500, 5e-5, 2.2449, 0.9,
                                          2.0, 0.1),
             K * (kPi / 2 + 0.1 * kPi * kPi / 8) / (kPi / 2), 1e-13);
  EXPECT_EQ(gg::syamlal_drag_coefficient(0.0, 2500, 1e-4, 0.1, 1500, 5e-5, 2.2, 0.9, 2.0),
            0.0);
}

// ---------------------------------------------------------- heat transfer --

// alpha_g = 1, Re = 0: Nu = (7 - 10 + 5) * 1 + 0 = 2 (isolated sphere).
// alpha_g = 0.9, Re = 50, Pr = 0.7: 7 - 9 + 4.05 = 2.05,
// 1.33 - 2.16 + 0.972 = 0.142, 50^0.2 = 2.1867241, 50^0.7 = 15.462475,
// 0.7^{1/3} = 0.8879040:
// Nu = 2.05*(1 + 0.7*2.1867241*0.8879040) + 0.142*15.462475*0.8879040
//    = 6.7857430;  h = 6*0.1*0.026*Nu/(1e-4)^2 = 1.0585759e7 W/m^3/K.
TEST(GranularHeatTransfer, GunnHandValues) {
  EXPECT_DOUBLE_EQ(gg::gunn_nusselt(1.0, 0.0, 0.7), 2.0);
  expect_rel(gg::gunn_nusselt(0.9, 50.0, 0.7), 6.7857430431429036, 1e-12);
  expect_rel(gg::gunn_heat_transfer_coefficient(0.9, 0.1, 0.026, 1e-4, 50.0, 0.7),
             10585759.14730293, 1e-12);
  EXPECT_EQ(gg::gunn_heat_transfer_coefficient(0.9, 0.0, 0.026, 1e-4, 50.0, 0.7), 0.0);
  EXPECT_TRUE(std::isfinite(gg::gunn_nusselt(0.35, 0.0, 0.7)));
}

// ---------------------------------------------------------------- PTE -----

// phi_visc = 3 K Theta: K = 240000, Theta = 0.01 -> 7200 W/m^3.
// phi_slip: alpha = 0.1, mu_g = 1.8e-5, |dv| = 10, g0 = 2, d = 100 um,
// rho = 2500: xi = 81*0.1*(1.8e-5)^2*100 / (2*1e-12*2500*sqrt(pi))
// = 29.613183; Theta = 0.01 -> phi = xi/sqrt(0.01) = 296.13183 W/m^3
// (= 81 a mu^2 dv^2 / (g0 d^3 rho sqrt(pi Theta)), corrected 3.55).
// gamma: 12*(1-0.81)*2*0.01*2500/(1e-4*sqrt(pi)) = 643176.13;
// * 0.01^1.5 = 643.17613 W/m^3 (corrected 3.56).
TEST(GranularPte, HandValues) {
  expect_rel(gg::pte_viscous_damping(240000.0, 0.01), 7200.0, 1e-14);
  expect_rel(gg::pte_slip_coefficient(0.1, 1.8e-5, 10.0, 2.0, 1e-4, 2500.0),
             29.613182861254632, 1e-12);
  expect_rel(gg::pte_slip_production(0.1, 1.8e-5, 10.0, 2.0, 1e-4, 2500.0, 0.01),
             296.1318286125463, 1e-12);
  expect_rel(gg::pte_collisional_dissipation(0.1, 2500.0, 1e-4, 2.0, 0.9, 0.01),
             643.1761252444421, 1e-12);
  // the literal corrected 3.55 form
  const double lit = 81 * 0.1 * 1.8e-5 * 1.8e-5 * 100 /
                     (2.0 * 1e-12 * 2500 * std::sqrt(kPi * 0.01));
  expect_rel(gg::pte_slip_production(0.1, 1.8e-5, 10.0, 2.0, 1e-4, 2500.0, 0.01), lit,
             1e-13);
}

TEST(GranularPte, LimitsAndNoNaN) {
  EXPECT_EQ(gg::pte_collisional_dissipation(0.1, 2500.0, 1e-4, 2.0, 1.0, 0.5), 0.0);  // elastic
  EXPECT_EQ(gg::pte_collisional_dissipation(0.1, 2500.0, 1e-4, 2.0, 0.9, 0.0), 0.0);
  EXPECT_EQ(gg::pte_collisional_dissipation(0.1, 2500.0, 1e-4, 2.0, 0.9, -1e-12), 0.0);
  EXPECT_EQ(gg::pte_viscous_damping(1e5, 0.0), 0.0);
  EXPECT_EQ(gg::pte_slip_production(0.0, 1.8e-5, 10.0, 2.0, 1e-4, 2500.0, 0.0), 0.0);
  const double s = gg::pte_slip_production(0.1, 1.8e-5, 10.0, 2.0, 1e-4, 2500.0, 0.0);
  EXPECT_TRUE(std::isfinite(s));
  EXPECT_GT(s, 0.0);
  // coefficient forms are consistent with the full terms
  const double th = 0.37;
  expect_rel(gg::pte_slip_production(0.2, 2e-5, 3.0, 3.0, 5e-5, 1500.0, th) * std::sqrt(th),
             gg::pte_slip_coefficient(0.2, 2e-5, 3.0, 3.0, 5e-5, 1500.0), 1e-14);
  expect_rel(gg::pte_collisional_dissipation(0.2, 1500.0, 5e-5, 3.0, 0.5, th),
             gg::pte_collisional_dissipation_coefficient(0.2, 1500.0, 5e-5, 3.0, 0.5) *
                 std::pow(th, 1.5),
             1e-14);
}

// ------------------------------------------------------- device callable --

// The closures are called from a named functor in a parallel_reduce on the
// default execution space (a named functor, not a lambda, so this also
// compiles under CUDA where TEST bodies are private members) and must give
// the host results.
namespace {
struct ClosureKernel {
  KOKKOS_INLINE_FUNCTION void operator()(const int i, double& sum) const {
    const double s = 1.0 + 1e-3 * i;
    double a[3] = {0.1 * s, 0.2, 0.0};
    const double d[3] = {80e-6, 10e-6, 40e-6};
    const double r[3] = {2500.0, 2500.0, 1500.0};
    const double t[3] = {0.1, 0.0, 0.0};
    gg::FrictionParams fp;
    const double amax = gg::yu_standish_max_packing(a, d, 0.65, 3);
    double v = amax;
    for (int l = 0; l < 3; ++l) v += gg::solids_pressure_poly(l, a, r, d, t, 3, 0.9);
    v += gg::mixture_compaction_speed_sq(a, r, t, 3, 0.9, amax, fp);
    v += 1e-6 * gg::gidaspow_exchange_coefficient(0.7, a[0], 1.2, 1.8e-5, d[0], 3.0);
    v += gg::pte_slip_production(a[1], 1.8e-5, 3.0, 2.0, d[1], r[1], t[1]) * 1e-9;
    sum += v;
  }
};
}  // namespace

TEST(GranularDevice, ClosuresRunInsideKernel) {
  const int n = 64;
  double dev = 0.0;
  Kokkos::parallel_reduce("granular_closure_test", Kokkos::RangePolicy<>(0, n),
                          ClosureKernel(), dev);
  double host = 0.0;
  ClosureKernel k;
  for (int i = 0; i < n; ++i) k(i, host);
  EXPECT_TRUE(std::isfinite(dev));
  EXPECT_GT(host, 0.0);
  expect_rel(dev, host, 1e-12);
}

// One pair restitution e_lm = (e_l + e_m)/2 in every pair term: bins of
// e = 0.9 and 0.5 collide as a pair of e = 0.7 in the collisional pressure of
// either bin (each bin's own e used to enter all its pairs), and the mixture
// mean of the compaction speed is that rule averaged over pairs.
TEST(PairRestitution, EveryPairTermUsesTheSameRule) {
  const double a[2] = {0.2, 0.15}, r[2] = {2500, 1300}, d[2] = {80e-6, 10e-6}, t[2] = {1.5, 0.7};
  const double mixed[2] = {0.9, 0.5}, mean[2] = {0.7, 0.7};
  for (int l = 0; l < 2; ++l) {
    // The self pair keeps its own e; the cross pair is the mean: compare the
    // cross terms by removing the self terms.
    const double g0_self = gg::lebowitz_g0(1 - a[0] - a[1], a[0] / d[0] + a[1] / d[1], d[l], d[l]);
    const double self_mixed = gg::collisional_pressure_pair(a[l], r[l], d[l], t[l], a[l], r[l], d[l], t[l], g0_self,
                                                            mixed[l]);
    const double self_mean = gg::collisional_pressure_pair(a[l], r[l], d[l], t[l], a[l], r[l], d[l], t[l], g0_self,
                                                           mean[l]);
    const double cross_mixed = gg::solids_pressure_poly(l, a, r, d, t, 2, mixed) - self_mixed;
    const double cross_mean = gg::solids_pressure_poly(l, a, r, d, t, 2, mean) - self_mean;
    expect_rel(cross_mixed, cross_mean, 1e-12);
  }
  EXPECT_DOUBLE_EQ(gg::pair_restitution(0.9, 0.5), 0.7);
  // sum_lm w_l w_m e_lm over all pairs = the alpha rho-weighted mean.
  const double w0 = a[0] * r[0] / (a[0] * r[0] + a[1] * r[1]), w1 = 1 - w0;
  const double pair_mean = w0 * w0 * 0.9 + 2 * w0 * w1 * 0.7 + w1 * w1 * 0.5;
  EXPECT_NEAR(gg::mixture_restitution(a, r, mixed, 2, 0.0), pair_mean, 1e-15);
  const double none[2] = {0, 0};
  EXPECT_EQ(gg::mixture_restitution(none, r, mixed, 2, 0.42), 0.42);
}

// A bin carried down to a denormal trace (alpha 2.7e-322, met at the dilute
// edge of dust lifted off a layer) next to an absent one: every closure of
// the cell is finite.
TEST(GranularClosuresTrace, DenormalTraceGivesFiniteClosures) {
  const double alpha[2] = {0.0, 2.71736e-322}, rho[2] = {1300.0, 1300.0}, d[2] = {80e-6, 10e-6},
               theta[2] = {0.0, 0.0}, e[2] = {0.9, 0.9};
  const double alpha_max = gg::yu_standish_max_packing(alpha, d, 0.65, 2);
  EXPECT_TRUE(std::isfinite(alpha_max)) << alpha_max;
  gg::FrictionParams fp;
  const double c = gg::mixture_compaction_speed(alpha, rho, theta, 2, 0.9, alpha_max, fp);
  EXPECT_TRUE(std::isfinite(c)) << c;
  for (int l = 0; l < 2; ++l) {
    const double p = gg::solids_pressure_poly(l, alpha, rho, d, theta, 2, e, gg::RdfModel::Lebowitz);
    EXPECT_TRUE(std::isfinite(p)) << l << " " << p;
  }
}
