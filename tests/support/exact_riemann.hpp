// Exact Riemann solver for the 1D Euler equations of an ideal (calorically
// perfect) gas, following the method of Toro, "Riemann Solvers and Numerical
// Methods for Fluid Dynamics", chapter 4: the star-region pressure is the root
// of the pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L), found here by
// a safeguarded Newton iteration; the full solution is then sampled along
// rays xi = (x - x0) / t. Each side may hold its own gas (gamma_L, gamma_R:
// two gases meeting at the contact); f_K then takes that side's gamma.
//
// Host-only, header-only test utility. Not for use inside Kokkos kernels.
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grainshock::testing {

struct PrimState {
  double rho, u, p;
};

struct StarState {
  double p, u;
};

namespace exact_riemann_detail {

inline double sound_speed(const PrimState& s, double gamma) {
  return std::sqrt(gamma * s.p / s.rho);
}

inline void check_state(const PrimState& s, const char* side) {
  if (!(s.rho > 0.0) || !(s.p > 0.0) || !std::isfinite(s.rho) ||
      !std::isfinite(s.u) || !std::isfinite(s.p)) {
    std::ostringstream os;
    os << "exact_riemann: invalid " << side << " state (rho=" << s.rho
       << ", u=" << s.u << ", p=" << s.p
       << "); density and pressure must be positive and finite";
    throw std::runtime_error(os.str());
  }
}

// One side's contribution f_K(p) to the pressure function and its derivative.
// p > p_K: the wave is a shock (Rankine-Hugoniot); p <= p_K: a rarefaction
// (isentropic, generalised Riemann invariant).
inline void pressure_function(double p, const PrimState& s, double a,
                              double gamma, double& f, double& df) {
  if (p > s.p) {
    const double A = 2.0 / ((gamma + 1.0) * s.rho);
    const double B = (gamma - 1.0) / (gamma + 1.0) * s.p;
    const double q = std::sqrt(A / (p + B));
    f = (p - s.p) * q;
    df = q * (1.0 - 0.5 * (p - s.p) / (p + B));
  } else {
    const double e = 0.5 * (gamma - 1.0) / gamma;  // (gamma-1)/(2 gamma)
    const double r = std::pow(p / s.p, e);
    f = 2.0 * a / (gamma - 1.0) * (r - 1.0);
    // d/dp of the above = (1 / (rho a)) (p/p_K)^(-(gamma+1)/(2 gamma))
    df = r / (s.rho * a) * (s.p / p);
  }
}

}  // namespace exact_riemann_detail

// Pressure and velocity in the star region between the left and right waves.
// Throws std::runtime_error if the data generate vacuum (the pressure
// positivity condition of Toro eq. 4.40 fails) or a state is invalid.
inline StarState exact_riemann_star(PrimState L, PrimState R, double gammaL, double gammaR) {
  using namespace exact_riemann_detail;
  if (!(gammaL > 1.0) || !(gammaR > 1.0)) throw std::runtime_error("exact_riemann: gamma must be > 1");
  check_state(L, "left");
  check_state(R, "right");

  const double aL = sound_speed(L, gammaL);
  const double aR = sound_speed(R, gammaR);
  const double du = R.u - L.u;

  // f(0) = -2 aL/(gammaL-1) - 2 aR/(gammaR-1) + du. If f(0) >= 0 there is no
  // positive root: the two rarefactions separate the gas and a vacuum forms.
  const double du_crit = 2.0 * aL / (gammaL - 1.0) + 2.0 * aR / (gammaR - 1.0);
  if (du_crit <= du) {
    std::ostringstream os;
    os << "exact_riemann: initial data generate vacuum (u_R - u_L = " << du
       << " >= 2 a_L/(gamma_L-1) + 2 a_R/(gamma_R-1) = " << du_crit << ")";
    throw std::runtime_error(os.str());
  }

  auto eval = [&](double p, double& fL, double& fR, double& dfsum) {
    double dfL, dfR;
    pressure_function(p, L, aL, gammaL, fL, dfL);
    pressure_function(p, R, aR, gammaR, fR, dfR);
    dfsum = dfL + dfR;
    return fL + fR + du;
  };

  // Initial guess: two-rarefaction approximation (exact when both waves are
  // rarefactions), which is always positive, capped by the primitive-variable
  // guess when that is larger and the waves are shocks. With two gammas the
  // mean pressure: the bracketing below makes any positive guess safe.
  const double gamma = gammaL;
  const double e = 0.5 * (gamma - 1.0) / gamma;
  const double p_trrs =
      std::pow((aL + aR - 0.5 * (gamma - 1.0) * du) /
                   (aL / std::pow(L.p, e) + aR / std::pow(R.p, e)),
               1.0 / e);
  const double p_pvrs = 0.5 * (L.p + R.p) -
                        0.125 * du * (L.rho + R.rho) * (aL + aR);
  double p = gammaL == gammaR ? p_trrs : 0.5 * (L.p + R.p);
  if (gammaL == gammaR && p_pvrs > std::fmax(L.p, R.p)) p = p_pvrs;  // two-shock-like data
  if (!(p > 0.0) || !std::isfinite(p)) p = 0.5 * (L.p + R.p);

  // Bracket the root: f is monotone increasing in p, f(0) < 0.
  double lo = 0.0, hi = p;
  double fL, fR, df;
  double f = eval(hi, fL, fR, df);
  while (f < 0.0) {
    lo = hi;
    hi *= 2.0;
    f = eval(hi, fL, fR, df);
    if (!std::isfinite(hi)) throw std::runtime_error("exact_riemann: cannot bracket p*");
  }
  if (f == 0.0) return {hi, 0.5 * (L.u + R.u) + 0.5 * (fR - fL)};

  // Safeguarded Newton iteration: keep [lo, hi] with f(lo) < 0 < f(hi); fall
  // back to bisection whenever a Newton step leaves the bracket.
  p = hi;
  const double tol = 1e-14;
  for (int it = 0; it < 200; ++it) {
    f = eval(p, fL, fR, df);
    if (f == 0.0) break;
    if (f < 0.0) lo = p; else hi = p;
    double p_new = p - f / df;
    if (!(p_new > lo && p_new < hi)) p_new = 0.5 * (lo + hi);
    const double change = std::fabs(p_new - p) / (0.5 * (p_new + p));
    p = p_new;
    if (change < tol || hi - lo <= tol * hi) break;
  }
  f = eval(p, fL, fR, df);
  const double u = 0.5 * (L.u + R.u) + 0.5 * (fR - fL);
  return {p, u};
}

// Exact solution at similarity coordinate xi = (x - x0)/t (Toro section 4.5).
// On the contact itself (xi == u*) the left star state is returned.
inline PrimState exact_riemann_sample(PrimState L, PrimState R, double gammaL, double gammaR,
                                      double xi) {
  using namespace exact_riemann_detail;
  const StarState star = exact_riemann_star(L, R, gammaL, gammaR);
  const double ps = star.p, us = star.u;
  const double gamma = xi <= us ? gammaL : gammaR;  // the gas on this side of the contact
  const double gm = (gamma - 1.0) / (gamma + 1.0);
  const double g1 = (gamma - 1.0) / (2.0 * gamma);
  const double g2 = (gamma + 1.0) / (2.0 * gamma);

  if (xi <= us) {  // left of the contact
    const double a = sound_speed(L, gamma);
    const double pr = ps / L.p;
    if (ps > L.p) {  // left shock
      const double S = L.u - a * std::sqrt(g2 * pr + g1);
      if (xi <= S) return L;
      return {L.rho * (pr + gm) / (gm * pr + 1.0), us, ps};
    }
    // left rarefaction
    const double head = L.u - a;
    if (xi <= head) return L;
    const double a_star = a * std::pow(pr, g1);
    const double tail = us - a_star;
    if (xi >= tail) return {L.rho * std::pow(pr, 1.0 / gamma), us, ps};
    const double c = 2.0 / (gamma + 1.0) +
                     (gamma - 1.0) / ((gamma + 1.0) * a) * (L.u - xi);
    return {L.rho * std::pow(c, 2.0 / (gamma - 1.0)),
            2.0 / (gamma + 1.0) * (a + 0.5 * (gamma - 1.0) * L.u + xi),
            L.p * std::pow(c, 2.0 * gamma / (gamma - 1.0))};
  }

  // right of the contact
  const double a = sound_speed(R, gamma);
  const double pr = ps / R.p;
  if (ps > R.p) {  // right shock
    const double S = R.u + a * std::sqrt(g2 * pr + g1);
    if (xi >= S) return R;
    return {R.rho * (pr + gm) / (gm * pr + 1.0), us, ps};
  }
  // right rarefaction
  const double head = R.u + a;
  if (xi >= head) return R;
  const double a_star = a * std::pow(pr, g1);
  const double tail = us + a_star;
  if (xi <= tail) return {R.rho * std::pow(pr, 1.0 / gamma), us, ps};
  const double c = 2.0 / (gamma + 1.0) -
                   (gamma - 1.0) / ((gamma + 1.0) * a) * (R.u - xi);
  return {R.rho * std::pow(c, 2.0 / (gamma - 1.0)),
          2.0 / (gamma + 1.0) * (-a + 0.5 * (gamma - 1.0) * R.u + xi),
          R.p * std::pow(c, 2.0 * gamma / (gamma - 1.0))};
}

// One gas on both sides.
inline StarState exact_riemann_star(PrimState L, PrimState R, double gamma) {
  return exact_riemann_star(L, R, gamma, gamma);
}
inline PrimState exact_riemann_sample(PrimState L, PrimState R, double gamma, double xi) {
  return exact_riemann_sample(L, R, gamma, gamma, xi);
}

struct RiemannCase {
  const char* name;
  PrimState L, R;
  double x0, t_end;
};

// Toro's five standard shock-tube tests on x in [0, 1], gamma = 1.4
// (initial data as in Toro Table 4.1; diaphragm positions and output times as
// in Toro Table 6.2). NOTE: Toro's Table 6.2 test 1 is the *modified* Sod
// problem with u_L = 0.75; here test 1 keeps u_L = 0 (the chapter-4 Sod data,
// whose star state is p* = 0.30313, u* = 0.92745) with x0 = 0.3, t = 0.2.
inline std::array<RiemannCase, 5> toro_cases() {
  return {{
      {"toro1_sod", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.3, 0.2},
      {"toro2_123", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.5, 0.15},
      {"toro3_blast_left", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 0.5, 0.012},
      {"toro4_blast_right", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 0.4, 0.035},
      {"toro5_shock_collision",
       {5.99924, 19.5975, 460.894},
       {5.99242, -6.19633, 46.0950},
       0.8,
       0.012},
  }};
}

}  // namespace grainshock::testing
