// Tests of the exact Riemann solver test utility (tests/support/exact_riemann.hpp)
// against Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics",
// Table 4.2 (star pressure/velocity) and Table 4.3 (star densities), plus
// independent physical checks (Rankine-Hugoniot jumps, Riemann invariants,
// continuity across the contact).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/support/exact_riemann.hpp"

namespace {

using grainshock::testing::exact_riemann_sample;
using grainshock::testing::exact_riemann_star;
using grainshock::testing::PrimState;
using grainshock::testing::RiemannCase;
using grainshock::testing::StarState;
using grainshock::testing::toro_cases;

constexpr double kGamma = 1.4;

// Toro's tables quote 4-6 significant digits; each value is compared with a
// tolerance of one unit in its last quoted digit.
struct ToroStar {
  double p, u, rhoL, rhoR;
  double tol_p, tol_u, tol_rhoL, tol_rhoR;
};

// Toro Tables 4.2 / 4.3 (gamma = 1.4). Test 5 (two strong shocks colliding):
// u* = 8.68977 lies between u_R = -6.19633 and u_L = 19.5975, as it must for a
// two-shock solution.
const ToroStar kToroStar[5] = {
    {0.30313, 0.92745, 0.42632, 0.26557, 1e-5, 1e-5, 1e-5, 1e-5},
    {0.00189, 0.00000, 0.02185, 0.02185, 1e-5, 1e-12, 1e-5, 1e-5},
    {460.894, 19.5975, 0.57506, 5.99924, 1e-3, 1e-4, 1e-5, 1e-5},
    {46.0950, -6.19633, 5.99242, 0.57511, 1e-4, 1e-5, 1e-5, 1e-5},
    {1691.64, 8.68977, 14.2823, 31.0426, 1e-2, 1e-5, 1e-4, 1e-4},
};

TEST(ExactRiemann, ToroStarStates) {
  const auto cases = toro_cases();
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(cases[i].name);
    const StarState s = exact_riemann_star(cases[i].L, cases[i].R, kGamma);
    EXPECT_NEAR(s.p, kToroStar[i].p, kToroStar[i].tol_p);
    EXPECT_NEAR(s.u, kToroStar[i].u, kToroStar[i].tol_u);
  }
}

TEST(ExactRiemann, ToroStarDensities) {
  const auto cases = toro_cases();
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(cases[i].name);
    const StarState s = exact_riemann_star(cases[i].L, cases[i].R, kGamma);
    // Just either side of the contact.
    const double eps = 1e-9 * (1.0 + std::fabs(s.u));
    const PrimState l = exact_riemann_sample(cases[i].L, cases[i].R, kGamma, s.u - eps);
    const PrimState r = exact_riemann_sample(cases[i].L, cases[i].R, kGamma, s.u + eps);
    EXPECT_NEAR(l.rho, kToroStar[i].rhoL, kToroStar[i].tol_rhoL) << "rho*L";
    EXPECT_NEAR(r.rho, kToroStar[i].rhoR, kToroStar[i].tol_rhoR) << "rho*R";
  }
}

TEST(ExactRiemann, PressureFunctionRootIsTight) {
  // The star state must make the two one-sided wave curves meet: sampling
  // both sides of the contact gives equal p and u to round-off.
  for (const RiemannCase& c : toro_cases()) {
    SCOPED_TRACE(c.name);
    const StarState s = exact_riemann_star(c.L, c.R, kGamma);
    const double eps = 1e-10 * (1.0 + std::fabs(s.u));
    const PrimState l = exact_riemann_sample(c.L, c.R, kGamma, s.u - eps);
    const PrimState r = exact_riemann_sample(c.L, c.R, kGamma, s.u + eps);
    EXPECT_NEAR(l.p, s.p, 1e-12 * s.p);
    EXPECT_NEAR(r.p, s.p, 1e-12 * s.p);
    EXPECT_DOUBLE_EQ(l.u, s.u);
    EXPECT_DOUBLE_EQ(r.u, s.u);
  }
}

TEST(ExactRiemann, SodSampledAtDiaphragm) {
  // Sod: the left rarefaction tail moves left (u* - a*L < 0), so xi = 0 lies in
  // the left star region.
  const PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  const PrimState s = exact_riemann_sample(L, R, kGamma, 0.0);
  EXPECT_NEAR(s.rho, 0.42632, 1e-5);
  EXPECT_NEAR(s.u, 0.92745, 1e-5);
  EXPECT_NEAR(s.p, 0.30313, 1e-5);
}

TEST(ExactRiemann, FarFieldIsInitialData) {
  for (const RiemannCase& c : toro_cases()) {
    SCOPED_TRACE(c.name);
    const PrimState l = exact_riemann_sample(c.L, c.R, kGamma, -1e6);
    const PrimState r = exact_riemann_sample(c.L, c.R, kGamma, 1e6);
    EXPECT_EQ(l.rho, c.L.rho);
    EXPECT_EQ(l.u, c.L.u);
    EXPECT_EQ(l.p, c.L.p);
    EXPECT_EQ(r.rho, c.R.rho);
    EXPECT_EQ(r.u, c.R.u);
    EXPECT_EQ(r.p, c.R.p);
  }
}

TEST(ExactRiemann, SodRightShockSatisfiesRankineHugoniot) {
  const PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  // Star-right region (behind the shock, ahead of the contact at 0.927) and
  // the undisturbed right state (shock speed is ~1.752).
  const PrimState a = exact_riemann_sample(L, R, kGamma, 1.5);
  const PrimState b = exact_riemann_sample(L, R, kGamma, 2.0);
  EXPECT_NEAR(a.rho, 0.26557, 1e-5);
  auto E = [](const PrimState& s) {
    return s.p / (kGamma - 1.0) + 0.5 * s.rho * s.u * s.u;
  };
  // Shock speed from mass conservation, then check momentum and energy.
  const double S = (a.rho * a.u - b.rho * b.u) / (a.rho - b.rho);
  EXPECT_NEAR(S, 1.75216, 1e-5);
  const double mom_jump = (a.rho * a.u * a.u + a.p) - (b.rho * b.u * b.u + b.p);
  const double ene_jump = a.u * (E(a) + a.p) - b.u * (E(b) + b.p);
  EXPECT_NEAR(mom_jump, S * (a.rho * a.u - b.rho * b.u), 1e-12);
  EXPECT_NEAR(ene_jump, S * (E(a) - E(b)), 1e-12);
  // Shock position just past the computed speed is undisturbed, just before
  // is shocked.
  EXPECT_EQ(exact_riemann_sample(L, R, kGamma, S + 1e-9).rho, R.rho);
  EXPECT_NEAR(exact_riemann_sample(L, R, kGamma, S - 1e-9).rho, a.rho, 1e-12);
}

TEST(ExactRiemann, RarefactionFanIsSimpleWave) {
  // Inside a left fan: u + 2a/(gamma-1) = const (Riemann invariant), u - a = xi
  // (characteristic through the origin) and p/rho^gamma = const (isentropic).
  const PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  const double aL = std::sqrt(kGamma * L.p / L.rho);
  for (double xi : {-1.1, -0.8, -0.5, -0.2, -0.08}) {
    SCOPED_TRACE(xi);
    const PrimState s = exact_riemann_sample(L, R, kGamma, xi);
    const double a = std::sqrt(kGamma * s.p / s.rho);
    EXPECT_NEAR(s.u + 2.0 * a / (kGamma - 1.0), L.u + 2.0 * aL / (kGamma - 1.0), 1e-12);
    EXPECT_NEAR(s.u - a, xi, 1e-12);
    EXPECT_NEAR(s.p / std::pow(s.rho, kGamma), L.p / std::pow(L.rho, kGamma), 1e-12);
  }
  // 123 problem: right fan, u - 2a/(gamma-1) = const and u + a = xi.
  const PrimState L2{1.0, -2.0, 0.4}, R2{1.0, 2.0, 0.4};
  const double aR = std::sqrt(kGamma * R2.p / R2.rho);
  for (double xi : {0.5, 1.0, 2.0, 2.7}) {
    SCOPED_TRACE(xi);
    const PrimState s = exact_riemann_sample(L2, R2, kGamma, xi);
    const double a = std::sqrt(kGamma * s.p / s.rho);
    EXPECT_NEAR(s.u - 2.0 * a / (kGamma - 1.0), R2.u - 2.0 * aR / (kGamma - 1.0), 1e-12);
    EXPECT_NEAR(s.u + a, xi, 1e-12);
  }
  // 123 problem at the diaphragm: symmetric, u = 0, star state.
  const PrimState c = exact_riemann_sample(L2, R2, kGamma, 0.0);
  EXPECT_NEAR(c.u, 0.0, 1e-12);
  EXPECT_NEAR(c.p, 0.00189, 1e-5);
  EXPECT_NEAR(c.rho, 0.02185, 1e-5);
}

TEST(ExactRiemann, SolutionIsContinuousAcrossRarefactionEdges) {
  const PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  const double aL = std::sqrt(kGamma * L.p / L.rho);
  const double head = L.u - aL;
  const PrimState in = exact_riemann_sample(L, R, kGamma, head + 1e-10);
  EXPECT_NEAR(in.rho, L.rho, 1e-9);
  EXPECT_NEAR(in.p, L.p, 1e-9);
  const StarState st = exact_riemann_star(L, R, kGamma);
  const double rho_star = L.rho * std::pow(st.p / L.p, 1.0 / kGamma);
  const double tail = st.u - std::sqrt(kGamma * st.p / rho_star);
  const PrimState t = exact_riemann_sample(L, R, kGamma, tail - 1e-10);
  EXPECT_NEAR(t.rho, rho_star, 1e-9);
  EXPECT_NEAR(t.u, st.u, 1e-9);
  EXPECT_NEAR(t.p, st.p, 1e-9);
}

TEST(ExactRiemann, MirrorSymmetry) {
  // Reflecting x -> -x swaps the states and negates velocities.
  for (const RiemannCase& c : toro_cases()) {
    SCOPED_TRACE(c.name);
    const PrimState Lm{c.R.rho, -c.R.u, c.R.p}, Rm{c.L.rho, -c.L.u, c.L.p};
    const StarState a = exact_riemann_star(c.L, c.R, kGamma);
    const StarState b = exact_riemann_star(Lm, Rm, kGamma);
    EXPECT_NEAR(b.p, a.p, 1e-12 * a.p);
    EXPECT_NEAR(b.u, -a.u, 1e-12 * (1.0 + std::fabs(a.u)));
    for (double xi : {-3.0, -1.0, -0.3, 0.4, 1.2, 2.5}) {
      const PrimState s = exact_riemann_sample(c.L, c.R, kGamma, xi * (1.0 + std::fabs(a.u)));
      const PrimState m = exact_riemann_sample(Lm, Rm, kGamma, -xi * (1.0 + std::fabs(a.u)));
      EXPECT_NEAR(m.rho, s.rho, 1e-10 * s.rho);
      EXPECT_NEAR(m.u, -s.u, 1e-10 * (1.0 + std::fabs(s.u)));
      EXPECT_NEAR(m.p, s.p, 1e-10 * s.p);
    }
  }
}

TEST(ExactRiemann, TrivialProblems) {
  // Identical states: no waves.
  const PrimState S{1.3, 0.7, 2.1};
  const StarState s = exact_riemann_star(S, S, kGamma);
  EXPECT_NEAR(s.p, S.p, 1e-13);
  EXPECT_NEAR(s.u, S.u, 1e-13);
  // Pure contact (equal p, u; different rho) moves with u.
  const PrimState A{1.0, 0.5, 1.0}, B{0.1, 0.5, 1.0};
  EXPECT_NEAR(exact_riemann_star(A, B, kGamma).p, 1.0, 1e-13);
  EXPECT_EQ(exact_riemann_sample(A, B, kGamma, 0.49).rho, 1.0);
  EXPECT_EQ(exact_riemann_sample(A, B, kGamma, 0.51).rho, 0.1);
}

TEST(ExactRiemann, VacuumGenerationThrows) {
  const PrimState L{1.0, -10.0, 0.4}, R{1.0, 10.0, 0.4};
  EXPECT_THROW(exact_riemann_star(L, R, kGamma), std::runtime_error);
  EXPECT_THROW(exact_riemann_sample(L, R, kGamma, 0.0), std::runtime_error);
  // Message names the problem.
  try {
    exact_riemann_star(L, R, kGamma);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vacuum"), std::string::npos);
  }
  // Invalid states are rejected too.
  EXPECT_THROW(exact_riemann_star({0.0, 0.0, 1.0}, R, kGamma), std::runtime_error);
  EXPECT_THROW(exact_riemann_star(L, {1.0, 0.0, -1.0}, kGamma), std::runtime_error);
}

TEST(ExactRiemann, ToroCaseTable) {
  const auto c = toro_cases();
  const double x0[5] = {0.3, 0.5, 0.5, 0.4, 0.8};
  const double t[5] = {0.2, 0.15, 0.012, 0.035, 0.012};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(c[i].x0, x0[i]);
    EXPECT_EQ(c[i].t_end, t[i]);
  }
  EXPECT_EQ(c[1].L.u, -2.0);
  EXPECT_EQ(c[1].R.u, 2.0);
  EXPECT_EQ(c[2].L.p, 1000.0);
  EXPECT_EQ(c[3].R.p, 100.0);
  EXPECT_EQ(c[4].L.rho, 5.99924);
}

}  // namespace

// Two gases (each side its own gamma): the star state must satisfy, with
// each side's gamma, the Rankine-Hugoniot conditions across the right
// shock and the isentrope and Riemann invariant across the left
// rarefaction (He 10 atm | N2 1 atm at 300 K); one gamma on both sides
// gives the one-gas solution.
TEST(ExactRiemann, TwoGammaStarStateSatisfiesEachSidesJumpConditions) {
  using grainshock::testing::PrimState;
  const double gL = 1.6667, gR = 1.4;
  const PrimState L{1.6259, 0.0, 1013250.0}, R{1.1379, 0.0, 101325.0};
  const auto star = grainshock::testing::exact_riemann_star(L, R, gL, gR);
  // Right shock: the post-shock state sampled just behind it, the shock speed
  // from mass conservation; momentum and energy then must balance.
  const auto behind = grainshock::testing::exact_riemann_sample(L, R, gL, gR, star.u + 1e-9);
  const double S = (behind.rho * behind.u - R.rho * R.u) / (behind.rho - R.rho);
  const double mass = R.rho * (R.u - S);
  EXPECT_NEAR(mass * (behind.u - R.u), R.p - behind.p, 1e-9 * R.p * 10);
  const double eR = R.p / ((gR - 1) * R.rho), eB = behind.p / ((gR - 1) * behind.rho);
  // Hugoniot: e_B - e_R = (p_B + p_R)/2 (1/rho_R - 1/rho_B)
  EXPECT_NEAR(eB - eR, 0.5 * (behind.p + R.p) * (1.0 / R.rho - 1.0 / behind.rho), 1e-9 * eB);
  // Left rarefaction: isentropic p/rho^gL and u + 2a/(gL-1) constant.
  const auto tail = grainshock::testing::exact_riemann_sample(L, R, gL, gR, star.u - 1e-9);
  EXPECT_NEAR(tail.p / std::pow(tail.rho, gL), L.p / std::pow(L.rho, gL), 1e-9 * L.p / std::pow(L.rho, gL));
  const double aL = std::sqrt(gL * L.p / L.rho), aT = std::sqrt(gL * tail.p / tail.rho);
  EXPECT_NEAR(tail.u + 2 * aT / (gL - 1), L.u + 2 * aL / (gL - 1), 1e-9 * aL);
  EXPECT_NEAR(tail.p, star.p, 1e-9 * star.p);
  EXPECT_NEAR(behind.p, star.p, 1e-9 * star.p);
  const auto one = grainshock::testing::exact_riemann_star(L, R, 1.4, 1.4);
  const auto same = grainshock::testing::exact_riemann_star(L, R, 1.4);
  EXPECT_DOUBLE_EQ(one.p, same.p);
  EXPECT_DOUBLE_EQ(one.u, same.u);
}
