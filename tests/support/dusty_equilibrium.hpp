#pragma once
// The fully relaxed state behind a piston-driven wave in a dusty gas, from
// the conservation laws alone (independent of the solver): the reference of
// the dusty-shock verification test and of perf/work_precision.
#include <vector>

namespace grainshock::testing {

struct DustyBin {
  double alpha, density, cv, diameter;
};

// Fully relaxed state behind a steady wave (frozen shock + relaxation zone)
// driven by a piston, in the piston (wall) frame: the mixture arrives at
// u1 = -U (gas and every bin, T1 common, Theta = 0) and is brought to rest,
// u2 = 0, with T_g2 = T_p2 = T2 and Theta2 = 0. In the frame of the wave
// (speed W > 0) the fluxes of gas mass, each bin's mass, mixture momentum
// and mixture energy are equal on both sides. The model's mixture energy
// flux is sum_k m_k w (e_k + w^2/2) + p_g w (alpha_g + sum alpha_l) (the
// -p_g div(sum alpha u) of the gas energy and the -alpha_l grad p_g of the
// bins add up to the divergence of p_g sum alpha_l u_l), with
// incompressible grains, e_l = cv_l T, ideal gas h_g = cp T:
//   bins:   alpha_l2 = alpha_l1 (W + U)/W
//   gas:    j_g = alpha_g1 rho_1 (W + U) = alpha_g2 rho_2 W
//   mom.:   p2 - p1 = (j_g + sum_l j_l) U
//   energy: j_g [cp T1 + (W+U)^2/2] + sum_l j_l [cv_l T1 + p1/rho_l + (W+U)^2/2]
//         = j_g [cp T2 + W^2/2]     + sum_l j_l [cv_l T2 + p2/rho_l + W^2/2]
// For a trial W the first three give p2, rho_2 and T2 = p2/(rho_2 R); the
// energy residual is solved for W by bisection.
struct DustyEquilibrium {
  double W = 0, p = 0, rho = 0, T = 0;
  std::vector<double> alpha;
  bool bracketed = false;  // false: no wave speed in [0.05 U, 20 U] balances the energy flux
};

inline DustyEquilibrium dusty_equilibrium(double p1, double T1, double U, double R, double gamma,
                                   const std::vector<DustyBin>& bins) {
  const double cp = gamma * R / (gamma - 1.0), rho1 = p1 / (R * T1);
  double ap1 = 0;
  for (const auto& b : bins) ap1 += b.alpha;
  auto evaluate = [&](double W, DustyEquilibrium& s) {
    const double jg = (1.0 - ap1) * rho1 * (W + U);
    double jp = 0;
    for (const auto& b : bins) jp += b.alpha * b.density * (W + U);
    s.W = W;
    s.p = p1 + (jg + jp) * U;
    const double ap2 = ap1 * (W + U) / W;
    s.rho = jg / (W * (1.0 - ap2));
    s.T = s.p / (s.rho * R);
    s.alpha.clear();
    double in = jg * (cp * T1 + 0.5 * (W + U) * (W + U)), out = jg * (cp * s.T + 0.5 * W * W);
    for (const auto& b : bins) {
      const double j = b.alpha * b.density * (W + U);
      s.alpha.push_back(b.alpha * (W + U) / W);
      in += j * (b.cv * T1 + p1 / b.density + 0.5 * (W + U) * (W + U));
      out += j * (b.cv * s.T + s.p / b.density + 0.5 * W * W);
    }
    return in - out;
  };
  DustyEquilibrium s;
  double lo = 0.05 * U, hi = 20 * U;
  const double f_lo = evaluate(lo, s);
  const bool bracketed = f_lo * evaluate(hi, s) < 0.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((evaluate(mid, s) < 0) == (f_lo < 0)) lo = mid;
    else hi = mid;
  }
  evaluate(0.5 * (lo + hi), s);
  s.bracketed = bracketed;
  return s;
}

}  // namespace grainshock::testing
