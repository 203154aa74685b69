// The ghost state of a non-reflecting face (physics/gas/characteristic_boundary.hpp):
// leaving waves keep the interior's values, entering ones take the target's.
#include <gtest/gtest.h>

#include <cmath>

#include "grainshock/physics/gas/characteristic_boundary.hpp"

namespace gas = grainshock::gas;

namespace {

gas::GasPrimitive state(double rho, double u, double v, double p) {
  gas::GasPrimitive w;
  w.rho = rho, w.u[0] = u, w.u[1] = v, w.p = p;
  return w;
}

// Characteristic variables of `w` linearised at `at` along x (outward +x).
struct Waves {
  double entering, entropy, leaving;
};
Waves waves(const gas::GasPrimitive& w, const gas::GasPrimitive& at, double gamma) {
  const double c = std::sqrt(gamma * at.p / at.rho);
  return {w.p - at.rho * c * w.u[0], w.p - c * c * w.rho, w.p + at.rho * c * w.u[0]};
}

}  // namespace

TEST(CharacteristicBoundary, SupersonicOutflowKeepsTheInteriorAndSupersonicInflowTakesTheTarget) {
  const auto in = state(1.0, 3.0, 0.2, 1.0), target = state(0.5, 0.0, 0.0, 0.7);
  const auto out = gas::characteristic_ghost_state(in, target, 1.4, 0, 1.0, 0.5);
  EXPECT_EQ(out.rho, in.rho);
  EXPECT_EQ(out.u[0], in.u[0]);
  EXPECT_EQ(out.p, in.p);
  // The same flow seen at the lower face enters supersonically.
  const auto enter = gas::characteristic_ghost_state(in, target, 1.4, 0, -1.0, 0.5);
  EXPECT_NEAR(enter.rho, target.rho, 1e-14);
  EXPECT_NEAR(enter.u[0], target.u[0], 1e-14);
  EXPECT_NEAR(enter.u[1], target.u[1], 1e-14);
  EXPECT_NEAR(enter.p, target.p, 1e-14);
}

TEST(CharacteristicBoundary, SubsonicOutflowTakesOnlyTheRelaxedEnteringAcousticWave) {
  const auto in = state(1.0, 0.3, 0.1, 1.0), target = state(0.9, 0.0, 0.0, 0.8);
  const auto zero = gas::characteristic_ghost_state(in, target, 1.4, 0, 1.0, 0.0);
  EXPECT_EQ(zero.p, in.p);  // relaxation 0: zero gradient
  EXPECT_EQ(zero.rho, in.rho);
  for (const double sigma : {1.0, 0.25}) {
    const auto g = gas::characteristic_ghost_state(in, target, 1.4, 0, 1.0, sigma);
    const Waves wg = waves(g, in, 1.4), wi = waves(in, in, 1.4), wt = waves(target, in, 1.4);
    EXPECT_NEAR(wg.entering, wi.entering + sigma * (wt.entering - wi.entering), 1e-12) << sigma;
    EXPECT_NEAR(wg.leaving, wi.leaving, 1e-12);  // leaving and entropy waves untouched
    EXPECT_NEAR(wg.entropy, wi.entropy, 1e-12);
    EXPECT_EQ(g.u[1], in.u[1]);                  // shear leaves too
  }
}

TEST(CharacteristicBoundary, SubsonicInflowTakesEntropyShearAndTheRelaxedAcousticWave) {
  const auto in = state(1.0, -0.3, 0.1, 1.0), target = state(1.2, -0.2, 0.05, 1.1);
  const auto g = gas::characteristic_ghost_state(in, target, 1.4, 0, 1.0, 0.5);
  const Waves wg = waves(g, in, 1.4), wi = waves(in, in, 1.4), wt = waves(target, in, 1.4);
  EXPECT_NEAR(wg.entering, wi.entering + 0.5 * (wt.entering - wi.entering), 1e-12);
  EXPECT_NEAR(wg.leaving, wi.leaving, 1e-12);
  EXPECT_NEAR(wg.entropy, wt.entropy, 1e-12);
  EXPECT_EQ(g.u[1], target.u[1]);
  // A target far from the state never gives a non-physical ghost.
  const auto wild = gas::characteristic_ghost_state(in, state(1.0, 0.0, 0.0, 100.0), 1.4, 0, -1.0, 1.0);
  EXPECT_GT(wild.p, 0.0);
  EXPECT_GT(wild.rho, 0.0);
}

// Leaving waves continue past the face with the slope of the last interior
// cells (limited): a linear leaving acoustic wave is continued exactly, n
// cells out by n slopes; the entering wave is not continued (extrapolating
// it would let the interior drive the state from outside); a crest in the
// last cells is not continued (minmod: no new extremum in the ghosts).
TEST(CharacteristicBoundary, LeavingWavesContinueWithTheLastCellsLimitedSlope) {
  const double gamma = 1.4, c = std::sqrt(gamma);
  // A right-going acoustic wave, linear in x: p = 1 + a x, u = a x/(rho c),
  // cells at x = 0 (the face cell), -1, -2; outward +x.
  const double a = 1e-4;
  auto acoustic = [&](double x, double entering) {
    return state(1.0 + a * x / (c * c) + 0.5 * entering / (c * c), a * x / c - 0.5 * entering / c, 0.0,
                 1.0 + a * x + 0.5 * entering);
  };
  const auto in = acoustic(0, 0), in1 = acoustic(-1, 0), in2 = acoustic(-2, 0);
  const auto slope = gas::leaving_wave_slope(in, in1, in2, gamma, 0, 1.0);
  for (const double n : {1.0, 2.0}) {
    const auto g = gas::characteristic_ghost_state(in, in, gamma, 0, 1.0, 0.0, slope, n);
    const auto exact = acoustic(n, 0);
    EXPECT_NEAR(g.p, exact.p, 1e-14) << n;
    EXPECT_NEAR(g.u[0], exact.u[0], 1e-14) << n;
    EXPECT_NEAR(g.rho, exact.rho, 1e-14) << n;
  }
  // A linear entering wave: the ghost keeps the face cell's entering value.
  {
    auto entering = [&](double x) { return acoustic(0, a * x); };
    const auto e0 = entering(0), e1 = entering(-1), e2 = entering(-2);
    const auto s = gas::leaving_wave_slope(e0, e1, e2, gamma, 0, 1.0);
    const auto g = gas::characteristic_ghost_state(e0, e0, gamma, 0, 1.0, 0.0, s, 2.0);
    EXPECT_NEAR(waves(g, e0, gamma).entering, waves(e0, e0, gamma).entering, 1e-12);
    EXPECT_NEAR(waves(g, e0, gamma).leaving, waves(e0, e0, gamma).leaving, 1e-12);
  }
  // A crest at the face cell (the wave rises, then falls): zero slope.
  {
    const auto s = gas::leaving_wave_slope(acoustic(-1, 0), acoustic(0, 0), acoustic(-2, 0), gamma, 0, 1.0);
    EXPECT_EQ(s.w4, 0.0);
  }
  // The lower face (outward -x) mirrors it: the same wave moving left.
  {
    auto left = [&](double x) { return state(1.0 - a * x / (c * c), a * x / c, 0.0, 1.0 - a * x); };
    const auto s = gas::leaving_wave_slope(left(0), left(1), left(2), gamma, 0, -1.0);
    const auto g = gas::characteristic_ghost_state(left(0), left(0), gamma, 0, -1.0, 0.0, s, 1.0);
    EXPECT_NEAR(g.p, left(-1).p, 1e-14);
    EXPECT_NEAR(g.u[0], left(-1).u[0], 1e-14);
  }
}
