#pragma once
// The Sedov-Taylor point blast, computed here from the self-similar form of
// the Euler equations (independent of the solver): for nu = 1, 2, 3 (planar,
// cylindrical, spherical), r = xi R(t), R = beta (E t^2 / rho0)^(1/(nu+2)),
// u = D U(xi), rho = rho0 G(xi), p = rho0 D^2 P(xi), D = dR/dt. With
// delta = 2/(nu+2) and w = U - xi, mass, momentum and entropy give
//   w G' + G U' = -(nu-1) G U / xi
//   w U' + P'/G = (nu/2) U
//   w P'/P - gamma w G'/G = nu,
// integrated (RK4) from the strong-shock state at xi = 1 towards the centre;
// beta follows from E = a_nu rho0 delta^2 R^(nu+2) t^-2 I with
// I = int_0^1 (G U^2/2 + P/(gamma-1)) xi^(nu-1) dxi and a_nu = 2, 2 pi, 4 pi
// (the planar energy counts both sides of the plane).
#include <cmath>
#include <vector>

namespace grainshock::testing {

class SedovExact {
 public:
  SedovExact(int nu, double gamma, int steps = 20000) : nu_(nu), gamma_(gamma) {
    const double g = gamma;
    double y[3] = {2.0 / (g + 1.0), (g + 1.0) / (g - 1.0), 2.0 / (g + 1.0)};  // U, G, P at xi = 1
    const double xi_end = 1e-4, h = -(1.0 - xi_end) / steps;
    double xi = 1.0;
    store(xi, y);
    for (int s = 0; s < steps; ++s) {
      double k1[3], k2[3], k3[3], k4[3], t[3];
      rhs(xi, y, k1);
      for (int c = 0; c < 3; ++c) t[c] = y[c] + 0.5 * h * k1[c];
      rhs(xi + 0.5 * h, t, k2);
      for (int c = 0; c < 3; ++c) t[c] = y[c] + 0.5 * h * k2[c];
      rhs(xi + 0.5 * h, t, k3);
      for (int c = 0; c < 3; ++c) t[c] = y[c] + h * k3[c];
      rhs(xi + h, t, k4);
      for (int c = 0; c < 3; ++c) y[c] += h / 6.0 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
      xi += h;
      store(xi, y);
    }
    // Energy integral by the trapezoid rule on the (fine, uniform) table.
    double I = 0;
    for (size_t n = 1; n < xi_.size(); ++n) {
      auto f = [&](size_t m) {
        return (G_[m] * U_[m] * U_[m] / 2.0 + P_[m] / (gamma_ - 1.0)) * std::pow(xi_[m], nu_ - 1);
      };
      I += 0.5 * (f(n) + f(n - 1)) * (xi_[n - 1] - xi_[n]);
    }
    const double pi = 3.14159265358979323846;
    const double a = nu_ == 1 ? 2.0 : nu_ == 2 ? 2.0 * pi : 4.0 * pi;
    const double delta = 2.0 / (nu_ + 2.0);
    beta_ = std::pow(1.0 / (a * delta * delta * I), 1.0 / (nu_ + 2.0));
  }

  double beta() const { return beta_; }
  // Shock radius at time t for energy E into density rho0.
  double radius(double E, double rho0, double t) const { return beta_ * std::pow(E * t * t / rho0, 1.0 / (nu_ + 2.0)); }
  // Density at radius r when the shock is at R (rho0 outside).
  double density(double rho0, double r, double R) const { return rho0 * (r >= R ? 1.0 : interp(G_, r / R)); }

 private:
  void rhs(double xi, const double y[3], double dy[3]) const {
    const double U = y[0], G = y[1], P = y[2], w = U - xi, g = gamma_, nu = nu_;
    const double dP = (0.5 * nu * U + (nu - 1.0) * w * U / xi - nu * w / g) / (1.0 / G - w * w / (g * P));
    const double dG = G / g * (dP / P - nu / w);
    const double dU = -(nu - 1.0) * U / xi - w * dG / G;
    dy[0] = dU;
    dy[1] = dG;
    dy[2] = dP;
  }
  void store(double xi, const double y[3]) {
    xi_.push_back(xi);
    U_.push_back(y[0]);
    G_.push_back(y[1]);
    P_.push_back(y[2]);
  }
  // Linear interpolation in the table (xi decreasing from 1).
  double interp(const std::vector<double>& f, double xi) const {
    if (xi <= xi_.back()) return f.back();
    const double h = (xi_[0] - xi_.back()) / (xi_.size() - 1);
    const size_t n = static_cast<size_t>((xi_[0] - xi) / h);
    const size_t m = n + 1 < xi_.size() ? n : xi_.size() - 2;
    const double s = (xi_[m] - xi) / (xi_[m] - xi_[m + 1]);
    return f[m] + s * (f[m + 1] - f[m]);
  }

  int nu_;
  double gamma_, beta_ = 0;
  std::vector<double> xi_, U_, G_, P_;
};

}  // namespace grainshock::testing
