// Unit tests for the Strang-split source integrators (dissertation 4.3,
// PHYSICS.md "Sources (Ch. 4.3)"): each sub-integrator against a fine-step
// RK4 solution (1e5 substeps) of the same ODE, conservation for 1, 2 and 8
// bins with absent bins, Theta = 0 / alpha = 0 robustness, huge-dt stability,
// the zero-granular-temperature option, and a device-kernel run.
// "[measured]" lines print the errors the assertions bound.

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "grainshock/physics/coupling/source_terms.hpp"

namespace gc = grainshock::coupling;
namespace gg = grainshock::granular;
using grainshock::BinCell;
using grainshock::BinMaterial;
using grainshock::GasCell;
using grainshock::MixtureCell;
using grainshock::gas::IdealGas;

namespace {

constexpr int kRk4Steps = 100000;

BinMaterial make_mat(double d, double rho, double e, double cv) {
  BinMaterial m;
  m.diameter = d;
  m.density = rho;
  m.restitution = e;
  m.cv = cv;
  return m;
}

void set_bin(BinCell& b, const BinMaterial& mat, double alpha, const double* v,
             double theta, double T) {
  b.alpha_rho = alpha * mat.density;
  for (int k = 0; k < 3; ++k) b.momentum[k] = b.alpha_rho * v[k];
  b.pte = 1.5 * b.alpha_rho * theta;
  b.internal = b.alpha_rho * mat.cv * T;
}

// Gas with material density rho_g filling alpha_g = 1 - sum alpha (bins must
// be set first).
void set_gas(MixtureCell& c, const BinMaterial* mat, const IdealGas& eos,
             double rho_g, const double* v, double T) {
  double at = 0.0;
  for (int l = 0; l < c.nbins; ++l) at += c.bin[l].alpha_rho / mat[l].density;
  const double m = (1.0 - at) * rho_g;
  c.gas.alpha_rho = m;
  double v2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    c.gas.momentum[k] = m * v[k];
    v2 += v[k] * v[k];
  }
  c.gas.energy = m * eos.R * T / (eos.gamma - 1.0) + 0.5 * m * v2;
}

struct Totals {
  double mass = 0, mom[3] = {0, 0, 0}, abs_mom[3] = {0, 0, 0}, energy = 0;
};

Totals totals(const MixtureCell& c, int dim) {
  Totals t;
  t.mass = c.gas.alpha_rho;
  t.energy = c.gas.energy;
  for (int k = 0; k < dim; ++k) {
    t.mom[k] = c.gas.momentum[k];
    t.abs_mom[k] = std::fabs(c.gas.momentum[k]);
  }
  for (int l = 0; l < c.nbins; ++l) {
    const BinCell& b = c.bin[l];
    t.mass += b.alpha_rho;
    double p2 = 0.0;
    for (int k = 0; k < dim; ++k) {
      t.mom[k] += b.momentum[k];
      t.abs_mom[k] += std::fabs(b.momentum[k]);
      p2 += b.momentum[k] * b.momentum[k];
    }
    t.energy += b.pte + b.internal + (b.alpha_rho > 0 ? 0.5 * p2 / b.alpha_rho : 0.0);
  }
  return t;
}

double vel(const BinCell& b, int k) { return b.momentum[k] / b.alpha_rho; }
double vel(const GasCell& g, int k) { return g.momentum[k] / g.alpha_rho; }
double gas_T(const MixtureCell& c, const IdealGas& eos, int dim) {
  return gc::gas_internal_energy(c.gas, dim) / (c.gas.alpha_rho * gc::gas_cv(eos));
}
double bin_T(const BinCell& b, const BinMaterial& m) { return b.internal / (b.alpha_rho * m.cv); }
double theta_of(const BinCell& b) { return b.pte / (1.5 * b.alpha_rho); }

// Both halves of the solver's Strang split with no transport between them.
void strang_source_step(MixtureCell& c, const BinMaterial* mat, const IdealGas& eos, const gc::GasTransport& tr,
                        const gc::SourceSwitches& sw, int dim, double dt) {
  gc::integrate_sources_half(c, mat, eos, tr, sw, dim, dt, true);
  gc::integrate_sources_half(c, mat, eos, tr, sw, dim, dt, false);
}

bool cell_finite(const MixtureCell& c) {
  bool ok = std::isfinite(c.gas.alpha_rho) && std::isfinite(c.gas.energy);
  for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(c.gas.momentum[k]);
  for (int l = 0; l < c.nbins; ++l) {
    const BinCell& b = c.bin[l];
    ok = ok && std::isfinite(b.alpha_rho) && std::isfinite(b.pte) && std::isfinite(b.internal);
    for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(b.momentum[k]);
  }
  return ok;
}

bool same_bits(const BinCell& a, const BinCell& b) {
  bool s = a.alpha_rho == b.alpha_rho && a.pte == b.pte && a.internal == b.internal;
  for (int k = 0; k < 3; ++k) s = s && a.momentum[k] == b.momentum[k];
  return s;
}

template <class F>
std::vector<double> rk4(std::vector<double> y, double T, int n, F&& rhs) {
  const double h = T / n;
  const size_t N = y.size();
  std::vector<double> k1(N), k2(N), k3(N), k4(N), t(N);
  for (int s = 0; s < n; ++s) {
    rhs(y, k1);
    for (size_t i = 0; i < N; ++i) t[i] = y[i] + 0.5 * h * k1[i];
    rhs(t, k2);
    for (size_t i = 0; i < N; ++i) t[i] = y[i] + 0.5 * h * k2[i];
    rhs(t, k3);
    for (size_t i = 0; i < N; ++i) t[i] = y[i] + h * k3[i];
    rhs(t, k4);
    for (size_t i = 0; i < N; ++i) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y;
}

// ------------------------------------------------ the S_qD reference ODE --
// State: gas p(3), gas E, then per bin p(3), internal. Masses constant.
// Forces f on bin l: K_gl (v_g - v_l) + sum_m K_lm (v_m - v_l); heat
// q_l = h_l (T_g - T_l); gas energy rate = -sum_l f_l . v_l - sum_l q_l
// (4.41: the kinetic energy the bins gain is taken from the gas).
enum class Coef { Frozen, Quadratic, Reeval };

struct QdOde {
  MixtureCell base;  // masses and the untouched fields
  const BinMaterial* mat;
  IdealGas eos;
  gc::GasTransport tr;
  gc::SourceSwitches sw;
  int dim;
  Coef mode;
  double Kg[gg::kMaxBins] = {}, Kb[gg::kMaxBins][gg::kMaxBins] = {}, h[gg::kMaxBins] = {};
  double s0g[gg::kMaxBins] = {}, s0b[gg::kMaxBins][gg::kMaxBins] = {};
};

std::vector<double> to_vec(const MixtureCell& c) {
  std::vector<double> y(4 + 4 * c.nbins);
  for (int k = 0; k < 3; ++k) y[k] = c.gas.momentum[k];
  y[3] = c.gas.energy;
  for (int l = 0; l < c.nbins; ++l) {
    for (int k = 0; k < 3; ++k) y[4 + 4 * l + k] = c.bin[l].momentum[k];
    y[4 + 4 * l + 3] = c.bin[l].internal;
  }
  return y;
}
MixtureCell from_vec(const MixtureCell& base, const std::vector<double>& y) {
  MixtureCell c = base;
  for (int k = 0; k < 3; ++k) c.gas.momentum[k] = y[k];
  c.gas.energy = y[3];
  for (int l = 0; l < c.nbins; ++l) {
    for (int k = 0; k < 3; ++k) c.bin[l].momentum[k] = y[4 + 4 * l + k];
    c.bin[l].internal = y[4 + 4 * l + 3];
  }
  return c;
}

void coefficients(const MixtureCell& c, const BinMaterial* mat, const IdealGas& eos,
                  const gc::GasTransport& tr, const gc::SourceSwitches& sw, int dim,
                  double* Kg, double (*Kb)[gg::kMaxBins], double* h) {
  gc::FrozenState f;
  gc::freeze_state(c, mat, dim, f);
  for (int l = 0; l < c.nbins; ++l) {
    Kg[l] = h[l] = 0.0;
    for (int m = 0; m < c.nbins; ++m) Kb[l][m] = 0.0;
    if (!f.present[l]) continue;
    if (sw.drag) Kg[l] = gc::gas_bin_drag_coefficient(f, mat, tr, l);
    if (sw.heat_transfer) h[l] = gc::gas_bin_heat_coefficient(f, mat, eos, tr, l);
    for (int m = 0; m < c.nbins; ++m)
      if (m != l && f.present[m] && sw.bin_drag) Kb[l][m] = gc::bin_bin_drag_coefficient(f, mat, sw, l, m);
  }
}

QdOde make_qd_ode(const MixtureCell& c, const BinMaterial* mat, const IdealGas& eos,
                  const gc::GasTransport& tr, const gc::SourceSwitches& sw, int dim, Coef mode) {
  QdOde o{c, mat, eos, tr, sw, dim, mode};
  coefficients(c, mat, eos, tr, sw, dim, o.Kg, o.Kb, o.h);
  gc::FrozenState f;
  gc::freeze_state(c, mat, dim, f);
  for (int l = 0; l < c.nbins; ++l) {
    o.s0g[l] = gc::slip_speed(f.v_g, f.v[l], dim);
    for (int m = 0; m < c.nbins; ++m) o.s0b[l][m] = gc::slip_speed(f.v[l], f.v[m], dim);
  }
  return o;
}

void qd_rhs(const QdOde& o, const std::vector<double>& y, std::vector<double>& dy) {
  const MixtureCell c = from_vec(o.base, y);
  const int nb = c.nbins, dim = o.dim;
  double Kg[gg::kMaxBins], Kb[gg::kMaxBins][gg::kMaxBins], h[gg::kMaxBins];
  if (o.mode == Coef::Reeval) {
    coefficients(c, o.mat, o.eos, o.tr, o.sw, dim, Kg, Kb, h);
  } else {
    for (int l = 0; l < nb; ++l) {
      Kg[l] = o.Kg[l];
      h[l] = o.h[l];
      for (int m = 0; m < nb; ++m) Kb[l][m] = o.Kb[l][m];
    }
  }
  double vg[3] = {0, 0, 0}, v[gg::kMaxBins][3] = {};
  bool on[gg::kMaxBins];
  for (int k = 0; k < dim; ++k) vg[k] = y[k] / c.gas.alpha_rho;
  for (int l = 0; l < nb; ++l) {
    on[l] = gc::bin_present(c.bin[l], o.mat[l]);
    for (int k = 0; k < dim; ++k) v[l][k] = on[l] ? y[4 + 4 * l + k] / c.bin[l].alpha_rho : 0.0;
  }
  if (o.mode == Coef::Quadratic) {  // K = K0 |dv|/|dv0|: the law 4.33 is exact for
    for (int l = 0; l < nb; ++l) {
      if (o.s0g[l] > 0) Kg[l] *= gc::slip_speed(vg, v[l], dim) / o.s0g[l];
      for (int m = 0; m < nb; ++m)
        if (o.s0b[l][m] > 0) Kb[l][m] *= gc::slip_speed(v[l], v[m], dim) / o.s0b[l][m];
    }
  }
  std::fill(dy.begin(), dy.end(), 0.0);
  const double Tg = gc::gas_internal_energy(c.gas, dim) / (c.gas.alpha_rho * gc::gas_cv(o.eos));
  for (int l = 0; l < nb; ++l) {
    if (!on[l]) continue;
    double F[3] = {0, 0, 0};
    for (int k = 0; k < dim; ++k) {
      F[k] = Kg[l] * (vg[k] - v[l][k]);
      for (int m = 0; m < nb; ++m)
        if (m != l && on[m]) F[k] += Kb[l][m] * (v[m][k] - v[l][k]);
      dy[4 + 4 * l + k] = F[k];
      dy[k] -= Kg[l] * (vg[k] - v[l][k]);
      dy[3] -= F[k] * v[l][k];
    }
    if (h[l] > 0) {
      const double q = h[l] * (Tg - bin_T(c.bin[l], o.mat[l]));
      dy[3] -= q;
      dy[4 + 4 * l + 3] += q;
    }
  }
}

MixtureCell solve_qd_ode(const QdOde& o, double dt, int steps = kRk4Steps) {
  auto y = rk4(to_vec(o.base), dt, steps,
               [&](const std::vector<double>& a, std::vector<double>& d) { qd_rhs(o, a, d); });
  return from_vec(o.base, y);
}

// max that propagates NaN (so a NaN error fails every "<" check).
double nmax(double a, double b) { return (std::isnan(a) || std::isnan(b)) ? NAN : std::max(a, b); }

// Largest velocity error over phases and components, relative to `scale`.
double vel_err(const MixtureCell& a, const MixtureCell& b, int dim, double scale) {
  double e = 0.0;
  for (int k = 0; k < dim; ++k) {
    e = nmax(e, std::fabs(vel(a.gas, k) - vel(b.gas, k)));
    for (int l = 0; l < a.nbins; ++l)
      if (a.bin[l].alpha_rho > 0) e = nmax(e, std::fabs(vel(a.bin[l], k) - vel(b.bin[l], k)));
  }
  return e / scale;
}

// A two-bin dilute cloud behind a shock (Wen-Yu branch): 120 and 10 um.
struct TwoBin {
  BinMaterial mat[gg::kMaxBins];
  MixtureCell c;
  IdealGas eos;
  gc::GasTransport tr;
  gc::SourceSwitches sw;
  TwoBin(double alpha0 = 2.6e-3, double alpha1 = 2.6e-3) {
    mat[0] = make_mat(120e-6, 2500, 0.9, 800);
    mat[1] = make_mat(10e-6, 1300, 0.8, 1200);
    c.nbins = 2;
    const double v0[3] = {30, -5, 2}, v1[3] = {80, 4, -1}, vg[3] = {160, 10, 0};
    set_bin(c.bin[0], mat[0], alpha0, v0, 2.0, 295);
    set_bin(c.bin[1], mat[1], alpha1, v1, 0.5, 310);
    set_gas(c, mat, eos, 1.1, vg, 420);
  }
};

// Eight bins, diameters 5-200 um, densities 1300-2700, one absent (alpha 0)
// and one below the presence floor (alpha 1e-14).
struct EightBin {
  BinMaterial mat[gg::kMaxBins];
  MixtureCell c;
  IdealGas eos;
  gc::GasTransport tr;
  gc::SourceSwitches sw;
  EightBin(double alpha_scale, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    c.nbins = 8;
    const double d[8] = {5e-6, 10e-6, 20e-6, 40e-6, 60e-6, 80e-6, 120e-6, 200e-6};
    for (int l = 0; l < 8; ++l) {
      mat[l] = make_mat(d[l], 1300 + 1400 * u(rng), 0.7 + 0.25 * u(rng), 700 + 800 * u(rng));
      double v[3];
      for (int k = 0; k < 3; ++k) v[k] = 200 * (u(rng) - 0.5);
      double alpha = alpha_scale * (0.5 + u(rng));
      if (l == 2) alpha = 0.0;
      if (l == 5) alpha = 1e-14;
      set_bin(c.bin[l], mat[l], alpha, v, 10 * u(rng), 250 + 150 * u(rng));
    }
    const double vg[3] = {150, -40, 25};
    set_gas(c, mat, eos, 1.3, vg, 500);
  }
};

}  // namespace

// ---------------------------------------------------------- coefficients --

// The frozen coefficients are the closures evaluated at the hand-computed
// primitive state: alpha_g = 1 - 0.1 - 0.05 = 0.85, rho_g = 1.2, slip over
// the first `dim` components only, Lebowitz g0, e_lm = (e_l+e_m)/2,
// Pr = cp mu/lambda with cp = gamma R/(gamma-1).
TEST(SourceCoefficients, FrozenCoefficientsAreTheClosuresAtState0) {
  BinMaterial mat[2] = {make_mat(1e-4, 2500, 0.9, 800), make_mat(2e-5, 1300, 0.7, 1000)};
  MixtureCell c;
  c.nbins = 2;
  IdealGas eos;
  const double v0[3] = {10, 0, 300}, v1[3] = {50, 5, -400}, vg[3] = {100, 20, 7};
  set_bin(c.bin[0], mat[0], 0.1, v0, 1.0, 300);
  set_bin(c.bin[1], mat[1], 0.05, v1, 1.0, 300);
  set_gas(c, mat, eos, 1.2, vg, 300);
  gc::GasTransport tr;
  gc::SourceSwitches sw;
  const int dim = 2;  // the z components must be ignored
  gc::FrozenState f;
  gc::freeze_state(c, mat, dim, f);
  EXPECT_NEAR(f.alpha_g, 0.85, 1e-15);
  EXPECT_NEAR(f.rho_g, 1.2, 1e-14);
  const double s0 = std::hypot(90.0, 20.0), s1 = std::hypot(50.0, 15.0), s01 = std::hypot(40.0, 5.0);
  const double K0 = gg::gidaspow_exchange_coefficient(0.85, 0.1, 1.2, 1.8e-5, 1e-4, s0);
  EXPECT_NEAR(gc::gas_bin_drag_coefficient(f, mat, tr, 0), K0, 1e-12 * K0);
  const double K1 = gg::gidaspow_exchange_coefficient(0.85, 0.05, 1.2, 1.8e-5, 2e-5, s1);
  EXPECT_NEAR(gc::gas_bin_drag_coefficient(f, mat, tr, 1), K1, 1e-12 * K1);
  const double g01 = gg::lebowitz_g0(0.85, 0.1 / 1e-4 + 0.05 / 2e-5, 1e-4, 2e-5);
  const double K01 = gg::syamlal_drag_coefficient(0.1, 2500, 1e-4, 0.05, 1300, 2e-5, g01, 0.8, s01);
  EXPECT_NEAR(gc::bin_bin_drag_coefficient(f, mat, sw, 0, 1), K01, 1e-12 * K01);
  EXPECT_NEAR(gc::bin_bin_drag_coefficient(f, mat, sw, 1, 0), K01, 1e-12 * K01);
  const double cp = 1.4 * eos.R / 0.4;
  const double h0 = gg::gunn_heat_transfer_coefficient(0.85, 0.1, 0.026, 1e-4, 1.2 * s0 * 1e-4 / 1.8e-5,
                                                       cp * 1.8e-5 / 0.026);
  EXPECT_NEAR(gc::gas_bin_heat_coefficient(f, mat, eos, tr, 0), h0, 1e-12 * h0);
  tr.cp = 2000.0;  // an explicit cp overrides the EOS one
  const double h0b = gg::gunn_heat_transfer_coefficient(0.85, 0.1, 0.026, 1e-4, 1.2 * s0 * 1e-4 / 1.8e-5,
                                                        2000.0 * 1.8e-5 / 0.026);
  EXPECT_NEAR(gc::gas_bin_heat_coefficient(f, mat, eos, tr, 0), h0b, 1e-12 * h0b);
}

// ------------------------------------------------------------------ drag --

// The corrected bracket of 4.33 is exact for the quadratic drag law
// K = K0 |dv|/|dv0| with the pair masses constant, for any dt (x = K xi_D dt
// from 1e-2 to 1e2), momentum and gas energy alike; both schemes agree for one pair.
TEST(DragPair, CorrectedBracketIsExactForQuadraticLaw) {
  for (auto scheme : {gc::DragScheme::Coupled, gc::DragScheme::PairwiseSequential}) {
    TwoBin s;
    s.c.nbins = 1;
    set_gas(s.c, s.mat, s.eos, 1.1, std::vector<double>{160, 10, 0}.data(), 420);
    s.sw.heat_transfer = false;
    s.sw.drag_scheme = scheme;
    const int dim = 3;
    const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Quadratic);
    const double rate = o.Kg[0] * (1.0 / s.c.gas.alpha_rho + 1.0 / s.c.bin[0].alpha_rho);
    const double dv0 = o.s0g[0];
    for (double x : {1e-2, 1.0, 100.0}) {
      const double dt = x / rate;
      MixtureCell a = s.c;
      gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, dt);
      const MixtureCell r = solve_qd_ode(o, dt);
      const double ev = vel_err(a, r, dim, dv0);
      const double dE = r.gas.energy - s.c.gas.energy;
      const double eE = std::fabs(a.gas.energy - r.gas.energy) / std::fabs(dE);
      std::printf("[measured] quadratic-law pair x=%g: velocity err %.2e |dv0|, gas dE err %.2e\n", x, ev, eE);
      EXPECT_LT(ev, 1e-11);
      EXPECT_LT(eE, 1e-9);
      // 1/(1+x) exactly:
      const double dvn = std::fabs(vel(a.gas, 0) - vel(a.bin[0], 0));
      EXPECT_NEAR(dvn, std::fabs(vel(s.c.gas, 0) - vel(s.c.bin[0], 0)) / (1 + x), 1e-12 * dv0);
    }
  }
}

// Against the linear law (K frozen at its state-0 value) the update is the
// backward-Euler step: the error in dv is |1/(1+x) - e^{-x}| = x^2/2 + O(x^3).
TEST(DragPair, FrozenLinearLawErrorIsSecondOrderLocal) {
  TwoBin s;
  s.c.nbins = 1;
  set_gas(s.c, s.mat, s.eos, 1.1, std::vector<double>{160, 10, 0}.data(), 420);
  s.sw.heat_transfer = false;
  const int dim = 3;
  const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Frozen);
  const double rate = o.Kg[0] * (1.0 / s.c.gas.alpha_rho + 1.0 / s.c.bin[0].alpha_rho);
  auto dv = [](const MixtureCell& c, int k) { return vel(c.gas, k) - vel(c.bin[0], k); };
  for (double x : {1e-3, 1e-2, 1e-1}) {
    MixtureCell a = s.c;
    gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, x / rate);
    const MixtureCell r = solve_qd_ode(o, x / rate);
    double e2 = 0;
    for (int k = 0; k < dim; ++k) e2 += (dv(a, k) - dv(r, k)) * (dv(a, k) - dv(r, k));
    const double e = std::sqrt(e2) / o.s0g[0];
    const double be = 1.0 / (1.0 + x) - std::exp(-x);
    std::printf("[measured] frozen-linear pair x=%g: err %.4e |dv0|, err/x^2 %.4f\n", x, e, e / (x * x));
    EXPECT_NEAR(e, be, 1e-6 * be);  // exactly the backward-Euler error, ~x^2/2
  }
}

// With K re-evaluated (Gidaspow, Wen-Yu branch with Re ~ 10-600) each RK4
// substep, the frozen-coefficient update converges: the local error falls
// ~4x per halving of dt and is < 1e-3 |dv0| at x = 0.05.
TEST(DragPair, GidaspowReevaluatedErrorIsSmallForSmallDt) {
  for (double alpha : {2.6e-3, 0.3}) {  // Wen-Yu and Ergun branches
    TwoBin s(alpha, 0.0);
    s.c.nbins = 1;
    set_gas(s.c, s.mat, s.eos, 1.1, std::vector<double>{160, 10, 0}.data(), 420);
    s.sw.heat_transfer = false;
    const int dim = 3;
    const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Reeval);
    const double rate = o.Kg[0] * (1.0 / s.c.gas.alpha_rho + 1.0 / s.c.bin[0].alpha_rho);
    double prev = 0.0;
    for (double x : {0.2, 0.1, 0.05}) {
      MixtureCell a = s.c;
      gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, x / rate);
      const MixtureCell r = solve_qd_ode(o, x / rate, 20000);
      const double e = vel_err(a, r, dim, o.s0g[0]);
      std::printf("[measured] Gidaspow re-evaluated alpha=%g x=%g: err %.3e |dv0|\n", alpha, x, e);
      if (prev > 0) {
        EXPECT_GT(prev / e, 3.0);
        EXPECT_LT(prev / e, 5.0);
      }
      prev = e;
    }
    EXPECT_LT(prev, 1e-3);
  }
}

// Syamlal's K_lm is exactly proportional to |v_l - v_m| (alpha, g0 constant
// over the source step), so the corrected 4.35 is exact even with K
// re-evaluated, for any dt; the dissipated kinetic energy goes to the gas (4.41).
TEST(BinBinDrag, SyamlalPairExactForAnyDt) {
  for (auto scheme : {gc::DragScheme::Coupled, gc::DragScheme::PairwiseSequential}) {
    TwoBin s(0.2, 0.15);
    s.sw.drag = false;
    s.sw.heat_transfer = false;
    s.sw.drag_scheme = scheme;
    const int dim = 3;
    const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Reeval);
    const double rate = o.Kb[0][1] * (1.0 / s.c.bin[0].alpha_rho + 1.0 / s.c.bin[1].alpha_rho);
    for (double x : {0.1, 10.0, 1000.0}) {
      MixtureCell a = s.c;
      gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, x / rate);
      const MixtureCell r = solve_qd_ode(o, x / rate);
      const double e = vel_err(a, r, dim, o.s0b[0][1]);
      std::printf("[measured] Syamlal pair x=%g: err %.2e |dv0|\n", x, e);
      EXPECT_LT(e, 1e-10);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(a.gas.momentum[k], s.c.gas.momentum[k]);
      const double dE = a.gas.energy - s.c.gas.energy;
      EXPECT_GT(dE, 0.0);
      EXPECT_NEAR(dE, r.gas.energy - s.c.gas.energy, 1e-9 * dE);
    }
  }
}

// The GTH elimination equals a dense partial-pivoting solve (long double) of
// (diag(m) + L) v = diag(m) v0 for masses over 9 decades and weights over 9.
TEST(CoupledDrag, MatchesDenseBackwardEulerSolve) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 9, dim = 3;
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    double m[gc::kMaxDragNodes], p[gc::kMaxDragNodes][3], w[gc::kMaxDragNodes][gc::kMaxDragNodes] = {};
    double v0[gc::kMaxDragNodes][3];
    for (int i = 0; i < n; ++i) {
      m[i] = std::pow(10.0, -6 + 9 * u(rng));
      for (int k = 0; k < 3; ++k) {
        v0[i][k] = 100 * (u(rng) - 0.5);
        p[i][k] = m[i] * v0[i][k];
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) w[i][j] = w[j][i] = (u(rng) < 0.2) ? 0.0 : std::pow(10.0, -3 + 9 * u(rng));
    std::vector<std::vector<long double>> A(n, std::vector<long double>(n + 3, 0.0L));
    for (int i = 0; i < n; ++i) {
      A[i][i] = m[i];
      for (int j = 0; j < n; ++j)
        if (j != i) {
          A[i][i] += w[i][j];
          A[i][j] = -w[i][j];
        }
      for (int k = 0; k < 3; ++k) A[i][n + k] = m[i] * v0[i][k];
    }
    for (int c = 0; c < n; ++c) {  // partial pivoting
      int piv = c;
      for (int r = c + 1; r < n; ++r)
        if (std::fabs(A[r][c]) > std::fabs(A[piv][c])) piv = r;
      std::swap(A[c], A[piv]);
      for (int r = c + 1; r < n; ++r) {
        const long double f = A[r][c] / A[c][c];
        for (int j = c; j < n + 3; ++j) A[r][j] -= f * A[c][j];
      }
    }
    long double vref[gc::kMaxDragNodes][3];
    for (int k = 0; k < 3; ++k)
      for (int i = n - 1; i >= 0; --i) {
        long double s = A[i][n + k];
        for (int j = i + 1; j < n; ++j) s -= A[i][j] * vref[j][k];
        vref[i][k] = s / A[i][i];
      }
    gc::coupled_drag_update(n, m, p, w, dim);
    double e = 0.0;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) e = nmax(e, std::fabs(p[i][k] / m[i] - (double)vref[i][k]) / 50.0);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-13) << "trial " << trial;
  }
  std::printf("[measured] GTH vs dense long-double solve: worst %.2e (of 50 m/s)\n", worst);
}

// Gas + 8 bins (one absent, one below the floor) with gas-bin and bin-bin
// drag, against the frozen-K linear system: both schemes are first order
// (local error ~dt^2, ratio ~4 per halving) and small for small dt.
TEST(CoupledDrag, EightBinsAgainstFrozenLinearODE) {
  for (auto scheme : {gc::DragScheme::Coupled, gc::DragScheme::PairwiseSequential}) {
    EightBin s(0.02);
    s.sw.heat_transfer = false;
    s.sw.drag_scheme = scheme;
    const int dim = 3;
    const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Frozen);
    double rate = 0.0;  // fastest pair rate K xi_D
    for (int l = 0; l < 8; ++l) {
      if (s.c.bin[l].alpha_rho < 1e-12 * s.mat[l].density) continue;
      rate = std::max(rate, o.Kg[l] * (1.0 / s.c.gas.alpha_rho + 1.0 / s.c.bin[l].alpha_rho));
      for (int m = 0; m < 8; ++m)
        if (o.Kb[l][m] > 0) rate = std::max(rate, o.Kb[l][m] * (1.0 / s.c.bin[m].alpha_rho + 1.0 / s.c.bin[l].alpha_rho));
    }
    double prev = 0.0;
    for (double x : {0.04, 0.02, 0.01}) {
      MixtureCell a = s.c;
      gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, x / rate);
      const MixtureCell r = solve_qd_ode(o, x / rate, 20000);
      const double e = vel_err(a, r, dim, 200.0);
      std::printf("[measured] 8 bins %s x_max=%g: err %.3e (of 200 m/s)\n",
                  scheme == gc::DragScheme::Coupled ? "coupled " : "pairwise", x, e);
      if (prev > 0) {
        EXPECT_GT(prev / e, 3.0);
        EXPECT_LT(prev / e, 5.0);
      }
      prev = e;
    }
    EXPECT_LT(prev, 1e-3);
    // The absent and sub-floor bins are untouched.
    MixtureCell a = s.c;
    gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, 0.01 / rate);
    EXPECT_TRUE(same_bits(a.bin[2], s.c.bin[2]));
    EXPECT_TRUE(same_bits(a.bin[5], s.c.bin[5]));
  }
}

// Drag balancing a constant forcing (a pressure gradient on the gas through
// an immobile bed of two bins, applied as an explicit kick per step as the
// transport step would): the coupled backward-Euler update keeps the exact
// steady slip m_g a/(K1 + K2) for every dt, as the single-pair 4.33 does for
// one bin. (The pairwise sequence does not: it is printed, not asserted.)
TEST(CoupledDrag, KeepsTheDragForcingBalanceForAnyDt) {
  const double mg = 0.6, mb = 1e12, K1 = 3e4, K2 = 1e4, a = 1e4;
  const double exact = mg * a / (K1 + K2);
  for (double dt : {1e-6, 1e-5, 1e-4, 1e-3}) {
    double vs[2];
    for (int scheme = 0; scheme < 2; ++scheme) {
      double pg = 0;
      for (int it = 0; it < 20000; ++it) {
        pg += mg * a * dt;
        double m[3] = {mg, mb, mb}, p[3][3] = {{pg, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        double w[gc::kMaxDragNodes][gc::kMaxDragNodes] = {};
        w[0][1] = w[1][0] = K1 * dt;
        w[0][2] = w[2][0] = K2 * dt;
        if (scheme == 0) {
          gc::coupled_drag_update(3, m, p, w, 1);
        } else {
          gc::drag_pair_update(m[0], p[0], m[1], p[1], w[0][1], 1);
          gc::drag_pair_update(m[0], p[0], m[2], p[2], w[0][2], 1);
        }
        pg = p[0][0];
      }
      vs[scheme] = pg / mg;
    }
    std::printf("[measured] forced steady slip, K dt/m_g = %g: coupled rel err %.1e, pairwise %.3f\n",
                (K1 + K2) * dt / mg, vs[0] / exact - 1, vs[1] / exact - 1);
    EXPECT_NEAR(vs[0], exact, 1e-10 * exact) << dt;
  }
}

// ------------------------------------------------------------------ heat --

// With the velocities fixed (drag off) h is constant and the exp form of
// 4.37 is exact for any dt: temperatures against the RK4 solution.
TEST(Heat, PairExpFormIsExactForFrozenH) {
  TwoBin s;
  s.c.nbins = 1;
  set_gas(s.c, s.mat, s.eos, 1.1, std::vector<double>{160, 10, 0}.data(), 420);
  s.sw.drag = s.sw.bin_drag = false;
  const int dim = 2;
  const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Reeval);
  const double Cg = s.c.gas.alpha_rho * gc::gas_cv(s.eos), Cb = s.c.bin[0].alpha_rho * s.mat[0].cv;
  const double rate = o.h[0] * (1 / Cg + 1 / Cb);
  const double dT0 = gas_T(s.c, s.eos, dim) - bin_T(s.c.bin[0], s.mat[0]);
  for (double y : {1e-2, 1.0, 50.0}) {
    MixtureCell a = s.c;
    gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, y / rate);
    const MixtureCell r = solve_qd_ode(o, y / rate);
    const double eg = std::fabs(gas_T(a, s.eos, dim) - gas_T(r, s.eos, dim)) / dT0;
    const double eb = std::fabs(bin_T(a.bin[0], s.mat[0]) - bin_T(r.bin[0], s.mat[0])) / dT0;
    std::printf("[measured] heat pair y=%g: T_g err %.2e dT0, T_s err %.2e dT0\n", y, eg, eb);
    EXPECT_LT(eg, 1e-10);
    EXPECT_LT(eb, 1e-10);
    const double dTn = gas_T(a, s.eos, dim) - bin_T(a.bin[0], s.mat[0]);
    EXPECT_NEAR(dTn, dT0 * std::exp(-y), 1e-10 * dT0);
  }
}

// Eight bins, drag off: the sequential pair updates against the RK4 star
// system converge (ratio ~4); for a huge dt every temperature stays inside
// the initial range (no overshoot) and the gas ends inside it too.
TEST(Heat, EightBinsSequentialPairsConvergeAndNeverOvershoot) {
  EightBin s(0.03);
  s.sw.drag = s.sw.bin_drag = false;
  s.sw.pte = false;
  const int dim = 3;
  const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Frozen);
  const double Cg = s.c.gas.alpha_rho * gc::gas_cv(s.eos);
  double rate = 0;
  double Tmin = gas_T(s.c, s.eos, dim), Tmax = Tmin;
  for (int l = 0; l < 8; ++l) {
    if (s.c.bin[l].alpha_rho < 1e-12 * s.mat[l].density) continue;
    rate = std::max(rate, o.h[l] * (1 / Cg + 1 / (s.c.bin[l].alpha_rho * s.mat[l].cv)));
    Tmin = std::min(Tmin, bin_T(s.c.bin[l], s.mat[l]));
    Tmax = std::max(Tmax, bin_T(s.c.bin[l], s.mat[l]));
  }
  auto terr = [&](const MixtureCell& a, const MixtureCell& r) {
    double e = std::fabs(gas_T(a, s.eos, dim) - gas_T(r, s.eos, dim));
    for (int l = 0; l < 8; ++l)
      if (l != 2 && l != 5) e = nmax(e, std::fabs(bin_T(a.bin[l], s.mat[l]) - bin_T(r.bin[l], s.mat[l])));
    return e / (Tmax - Tmin);
  };
  double prev = 0;
  for (double y : {0.04, 0.02, 0.01}) {
    MixtureCell a = s.c;
    gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, y / rate);
    const double e = terr(a, solve_qd_ode(o, y / rate, 20000));
    std::printf("[measured] heat 8 bins y_max=%g: err %.3e (of T range)\n", y, e);
    if (prev > 0) {
      EXPECT_GT(prev / e, 3.0);
      EXPECT_LT(prev / e, 5.0);
    }
    prev = e;
  }
  EXPECT_LT(prev, 1e-3);
  for (double dt : {1.0, 1e30}) {
    MixtureCell a = s.c;
    gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, dt);
    const double Tg = gas_T(a, s.eos, dim);
    EXPECT_GE(Tg, Tmin);
    EXPECT_LE(Tg, Tmax);
    for (int l = 0; l < 8; ++l) {
      if (l == 2 || l == 5) continue;
      EXPECT_GE(bin_T(a.bin[l], s.mat[l]), Tmin);
      EXPECT_LE(bin_T(a.bin[l], s.mat[l]), Tmax);
    }
  }
}

// Drag + bin-bin drag + heat with every coefficient re-evaluated each
// substep (the true ODE of 4.24-4.28 without the PTE terms): the S_qD step
// converges for small dt (ratio ~4) in velocities, temperatures and gas energy.
TEST(DragHeat, FullyReevaluatedODEConverges) {
  for (double alpha : {2.6e-3, 0.2}) {
    TwoBin s(alpha, alpha);
    const int dim = 3;
    const auto o = make_qd_ode(s.c, s.mat, s.eos, s.tr, s.sw, dim, Coef::Reeval);
    const double mg = s.c.gas.alpha_rho;
    double rate = 0;
    for (int l = 0; l < 2; ++l)
      rate = std::max(rate, o.Kg[l] * (1 / mg + 1 / s.c.bin[l].alpha_rho));
    rate = std::max(rate, o.Kb[0][1] * (1 / s.c.bin[0].alpha_rho + 1 / s.c.bin[1].alpha_rho));
    double prev_v = 0, prev_T = 0;
    for (double x : {0.1, 0.05, 0.025}) {
      MixtureCell a = s.c;
      gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, x / rate);
      const MixtureCell r = solve_qd_ode(o, x / rate, 20000);
      const double ev = vel_err(a, r, dim, 130.0);
      double eT = std::fabs(gas_T(a, s.eos, dim) - gas_T(r, s.eos, dim));
      for (int l = 0; l < 2; ++l) eT = nmax(eT, std::fabs(bin_T(a.bin[l], s.mat[l]) - bin_T(r.bin[l], s.mat[l])));
      eT /= 125.0;
      std::printf("[measured] drag+heat re-evaluated alpha=%g x=%g: v err %.3e, T err %.3e\n", alpha, x, ev, eT);
      if (prev_v > 0) {
        EXPECT_GT(prev_v / ev, 3.0);
        EXPECT_LT(prev_v / ev, 5.0);
      }
      prev_v = ev;
      prev_T = eT;
    }
    EXPECT_LT(prev_v, 2e-3);
    EXPECT_LT(prev_T, 2e-3);
  }
}

// ------------------------------------------------------------------- PTE --

// 4.43 corrected: (3/2) m dTheta/dt = -3 K Theta.
TEST(Pte, ViscousUpdateMatchesODE) {
  const double m = 3.0, K = 500.0, th0 = 4.0;
  for (double dt : {1e-4, 3e-3, 0.1}) {
    auto y = rk4({th0}, dt, kRk4Steps,
                 [&](const std::vector<double>& a, std::vector<double>& d) { d[0] = -2.0 * K * a[0] / m; });
    const double t = gc::pte_viscous_update(th0, K, m, dt);
    EXPECT_NEAR(t, y[0], 1e-12 * th0) << dt;
    EXPECT_NEAR(gc::pte_viscous_loss_fraction(K, m, dt), 1 - y[0] / th0, 1e-12);
  }
  EXPECT_EQ(gc::pte_viscous_update(0.0, K, m, 1.0), 0.0);
}

// 4.44 corrected: (3/2) m dTheta/dt = xi/sqrt(Theta), from Theta > 0 against
// RK4 and from Theta = 0 against the closed form (xi dt/m)^{2/3}.
TEST(Pte, SlipUpdateMatchesODE) {
  const double m = 2.0, xi = 0.8, th0 = 0.5;
  for (double dt : {1e-3, 0.1, 10.0}) {
    auto y = rk4({th0}, dt, kRk4Steps,
                 [&](const std::vector<double>& a, std::vector<double>& d) {
                   d[0] = 2.0 * xi / (3.0 * m * std::sqrt(a[0]));
                 });
    const double t = gc::pte_slip_update(th0, xi, m, dt);
    std::printf("[measured] slip dt=%g: rel err %.2e\n", dt, std::fabs(t - y[0]) / y[0]);
    EXPECT_NEAR(t, y[0], 1e-12 * y[0]);
    EXPECT_NEAR(gc::pte_slip_update(0.0, xi, m, dt), std::pow(xi * dt / m, 2.0 / 3.0), 1e-15);
  }
  EXPECT_EQ(gc::pte_slip_update(0.7, 0.0, m, 1.0), 0.7);
}

// 4.46-4.47: (3/2) m dTheta/dt = -c Theta^{3/2}.
TEST(Pte, CollisionUpdateMatchesODE) {
  const double m = 2.0, cg = 50.0, th0 = 9.0;
  for (double dt : {1e-4, 1e-2, 1.0}) {
    auto y = rk4({th0}, dt, kRk4Steps,
                 [&](const std::vector<double>& a, std::vector<double>& d) {
                   d[0] = -2.0 * cg * a[0] * std::sqrt(a[0]) / (3.0 * m);
                 });
    const double t = gc::pte_collision_update(th0, cg, m, dt);
    std::printf("[measured] collision dt=%g: rel err %.2e\n", dt, std::fabs(t - y[0]) / y[0]);
    EXPECT_NEAR(t, y[0], 1e-12 * y[0]);
  }
  EXPECT_EQ(gc::pte_collision_update(0.0, cg, m, 1.0), 0.0);
  EXPECT_EQ(gc::pte_collision_update(th0, cg, m, 1e300), 0.0);
}

// 4.45's factor 1/(K xi_D dt + 1) is the mean of |dv(t)|^2/|dv0|^2 over the
// drag sub-step under the corrected 4.33 (Simpson quadrature of the drag
// pair update itself).
TEST(Pte, SlipFactorIsMeanSquareSlipOverDragStep) {
  const double mg = 1.1, mb = 0.7, K = 900.0, p0g[3] = {160 * mg, 0, 0}, p0b[3] = {30 * mb, 0, 0};
  const double xiD = 1 / mg + 1 / mb;
  for (double T : {1e-4, 1e-3, 2e-2}) {
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      double pg[3] = {p0g[0], 0, 0}, pb[3] = {p0b[0], 0, 0};
      gc::drag_pair_update(mg, pg, mb, pb, K * T * i / n, 1);
      const double dv = pg[0] / mg - pb[0] / mb;
      sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * dv * dv;
    }
    const double mean = sum / (3.0 * n) / (130.0 * 130.0);
    EXPECT_NEAR(gc::slip_mean_square_factor(K, xiD, T), mean, 1e-9) << T;
  }
  EXPECT_EQ(gc::slip_mean_square_factor(K, xiD, 0.0), 1.0);
}

namespace {
// Frozen full PTE ODE for the bins of `c` (slip factor 1: drag_dt = 0).
// State: per bin Theta, then gas E, then per bin internal.
struct PteOde {
  int nb;
  double m[gg::kMaxBins], K[gg::kMaxBins], xi[gg::kMaxBins], cg[gg::kMaxBins];
  bool on[gg::kMaxBins];
};
PteOde make_pte_ode(const MixtureCell& c, const BinMaterial* mat, const gc::GasTransport& tr,
                    const gc::SourceSwitches& sw, int dim) {
  PteOde o{};
  gc::FrozenState f;
  gc::freeze_state(c, mat, dim, f);
  o.nb = c.nbins;
  for (int l = 0; l < c.nbins; ++l) {
    o.on[l] = f.present[l];
    if (!o.on[l]) continue;
    o.m[l] = c.bin[l].alpha_rho;
    o.K[l] = gc::gas_bin_drag_coefficient(f, mat, tr, l);
    const double g0 = gg::lebowitz_g0(f.alpha_g, f.sum_a_over_d, mat[l].diameter, mat[l].diameter);
    o.xi[l] = gg::pte_slip_coefficient(f.alpha[l], tr.viscosity, gc::slip_speed(f.v_g, f.v[l], dim), g0,
                                       mat[l].diameter, mat[l].density);
    o.cg[l] = gg::pte_collisional_dissipation_coefficient(f.alpha[l], mat[l].density, mat[l].diameter, g0,
                                                         mat[l].restitution);
  }
  (void)sw;
  return o;
}
void pte_rhs(const PteOde& o, const std::vector<double>& y, std::vector<double>& d) {
  std::fill(d.begin(), d.end(), 0.0);
  for (int l = 0; l < o.nb; ++l) {
    if (!o.on[l]) continue;
    const double th = std::max(y[l], 0.0), s = std::sqrt(th);
    const double visc = 3 * o.K[l] * th, slip = o.xi[l] / s, coll = o.cg[l] * th * s;
    d[l] = (-visc + slip - coll) / (1.5 * o.m[l]);
    d[o.nb] += visc - slip;
    d[o.nb + 1 + l] += coll;
  }
}
}  // namespace

// integrate_pte (three exact sub-steps in sequence) against the RK4 of the
// full frozen ODE; the coefficients depend only on alpha and the slip, which
// S_Theta does not change, so frozen = re-evaluated here. Lie splitting of
// the three terms: local error ~dt^2 (ratio ~4 per halving), in Theta and in
// the energy handed to the gas and to the internal energy.
TEST(Pte, CombinedStepAgainstFullODE) {
  TwoBin s(0.05, 0.02);
  const int dim = 3;
  const auto o = make_pte_ode(s.c, s.mat, s.tr, s.sw, dim);
  double rate = 0;  // fastest relative rate of Theta among the three terms
  for (int l = 0; l < 2; ++l) {
    const double th = theta_of(s.c.bin[l]);
    rate = std::max(rate, 2 * o.K[l] / o.m[l]);
    rate = std::max(rate, 2 * o.xi[l] / (3 * o.m[l] * th * std::sqrt(th)));
    rate = std::max(rate, 2 * o.cg[l] * std::sqrt(th) / (3 * o.m[l]));
  }
  double prev = 0;
  for (double x : {0.1, 0.05, 0.025}) {
    const double dt = x / rate;
    MixtureCell a = s.c;
    gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, dt, 0.0);
    std::vector<double> y0(2 + 1 + 2);
    for (int l = 0; l < 2; ++l) {
      y0[l] = theta_of(s.c.bin[l]);
      y0[3 + l] = s.c.bin[l].internal;
    }
    y0[2] = s.c.gas.energy;
    const auto y = rk4(y0, dt, kRk4Steps, [&](const std::vector<double>& q, std::vector<double>& d) { pte_rhs(o, q, d); });
    double e = 0;
    for (int l = 0; l < 2; ++l) {
      e = nmax(e, std::fabs(theta_of(a.bin[l]) - y[l]) / y0[l]);
      e = nmax(e, std::fabs((a.bin[l].internal - s.c.bin[l].internal) - (y[3 + l] - y0[3 + l])) / s.c.bin[l].pte);
    }
    e = nmax(e, std::fabs((a.gas.energy - s.c.gas.energy) - (y[2] - y0[2])) / (s.c.bin[0].pte + s.c.bin[1].pte));
    std::printf("[measured] PTE combined x=%g: err %.3e\n", x, e);
    if (prev > 0) {
      EXPECT_GT(prev / e, 3.0);
      EXPECT_LT(prev / e, 5.0);
    }
    prev = e;
  }
  EXPECT_LT(prev, 2e-3);
}

// Energy routing of S_Theta (4.48-4.50): with no slip the gas gains exactly
// phi_visc dt = PTE0 (1 - exp(-2K dt/(alpha rho))) and the internal energy
// exactly the collisional loss from Theta*; with slip, the gas change is
// phi_visc - phi_slip.
TEST(Pte, EnergyGoesWhereTheTextSays) {
  TwoBin s(0.05, 0.0);
  s.c.nbins = 1;
  const double v[3] = {50, 0, 0};
  set_bin(s.c.bin[0], s.mat[0], 0.05, v, 20.0, 300);
  set_gas(s.c, s.mat, s.eos, 1.2, v, 300);  // no slip
  const int dim = 1;
  gc::FrozenState f;
  gc::freeze_state(s.c, s.mat, dim, f);
  const double K = gc::gas_bin_drag_coefficient(f, s.mat, s.tr, 0);
  const double m = s.c.bin[0].alpha_rho, dt = 0.3 * m / K;
  const double g0 = gg::lebowitz_g0_single(0.05);
  const double cg = gg::pte_collisional_dissipation_coefficient(0.05, 2500, 120e-6, g0, 0.9);
  MixtureCell a = s.c;
  gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, dt, dt);
  const double pte0 = s.c.bin[0].pte;
  const double e_visc = pte0 * (1 - std::exp(-2 * K * dt / m));
  const double th_star = (pte0 - e_visc) / (1.5 * m);
  const double th_new = gc::pte_collision_update(th_star, cg, m, dt);
  EXPECT_NEAR(a.gas.energy - s.c.gas.energy, e_visc, 1e-9 * e_visc);
  EXPECT_NEAR(a.bin[0].internal - s.c.bin[0].internal, 1.5 * m * (th_star - th_new), 1e-9 * pte0);
  EXPECT_NEAR(a.bin[0].pte, 1.5 * m * th_new, 1e-12 * pte0);
  EXPECT_GT(1.5 * m * (th_star - th_new), 1e-3 * pte0);  // collisions did act
  // With slip (and a small Theta, so that slip production shows): gas change
  // = e_visc - e_slip, with the mean-square-slip factor of 4.45.
  const double vg[3] = {250, 0, 0};
  set_bin(s.c.bin[0], s.mat[0], 0.05, v, 1e-4, 300);
  set_gas(s.c, s.mat, s.eos, 1.2, vg, 300);
  gc::freeze_state(s.c, s.mat, dim, f);
  const double K2 = gc::gas_bin_drag_coefficient(f, s.mat, s.tr, 0);
  const double dt2 = 0.3 * m / K2;
  const double xiD = 1 / s.c.gas.alpha_rho + 1 / m;
  const double xi = gg::pte_slip_coefficient(0.05, 1.8e-5, 200.0, g0, 120e-6, 2500) *
                    gc::slip_mean_square_factor(K2, xiD, dt2);
  a = s.c;
  gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, dt2, dt2);
  const double p0 = s.c.bin[0].pte;
  const double ev2 = p0 * (1 - std::exp(-2 * K2 * dt2 / m));
  const double th1 = (p0 - ev2) / (1.5 * m);
  const double th2 = gc::pte_slip_update(th1, xi, m, dt2);
  const double es2 = 1.5 * m * (th2 - th1);
  EXPECT_GT(es2, 10 * p0);
  EXPECT_NEAR(a.gas.energy - s.c.gas.energy, ev2 - es2, 1e-9 * es2);
  EXPECT_NEAR(a.bin[0].pte, 1.5 * m * gc::pte_collision_update(th2, cg, m, dt2), 1e-12 * es2);
}

// Zero granular temperature (5.3.4.4): with sw.pte off the PTE is zero after
// every S_Theta, whatever the slip; the PTE present on entry went to the
// bin's internal energy, the gas energy is untouched by S_Theta, and the
// total energy is conserved.
TEST(Pte, ZeroGranularTemperatureOption) {
  EightBin s(0.02);
  s.sw.pte = false;
  const int dim = 3;
  const Totals t0 = totals(s.c, dim);
  MixtureCell a = s.c;
  gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, 1e-4, 1e-4);
  EXPECT_EQ(a.gas.energy, s.c.gas.energy);
  for (int l = 0; l < 8; ++l) {
    EXPECT_EQ(a.bin[l].pte, 0.0);
    EXPECT_NEAR(a.bin[l].internal, s.c.bin[l].internal + s.c.bin[l].pte, 1e-15 * s.c.bin[l].internal + 1e-300);
  }
  for (int step = 0; step < 5; ++step) {
    strang_source_step(a, s.mat, s.eos, s.tr, s.sw, dim, 1e-4);
    for (int l = 0; l < 8; ++l) EXPECT_EQ(a.bin[l].pte, 0.0);
  }
  EXPECT_NEAR(totals(a, dim).energy, t0.energy, 1e-13 * t0.energy);
  // With PTE on, the same steps do produce PTE (the test above can fail).
  MixtureCell b = s.c;
  for (int l = 0; l < 8; ++l) b.bin[l].pte = 0.0;
  s.sw.pte = true;
  strang_source_step(b, s.mat, s.eos, s.tr, s.sw, dim, 1e-4);
  EXPECT_GT(b.bin[0].pte, 0.0);
}

// A negative PTE on entry is treated as Theta = 0; the deficit comes from the
// bin's internal energy (total exact) and nothing turns NaN.
TEST(Pte, NegativePteIsClippedConservatively) {
  TwoBin s;
  s.c.bin[0].pte = -1e-3 * s.c.bin[0].alpha_rho;
  const int dim = 3;
  const Totals t0 = totals(s.c, dim);
  MixtureCell a = s.c;
  gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, 1e-5, 1e-5);
  EXPECT_TRUE(cell_finite(a));
  EXPECT_GE(a.bin[0].pte, 0.0);
  EXPECT_NEAR(totals(a, dim).energy, t0.energy, 1e-14 * t0.energy);
}

// Slip production for an absurd dt with no drag decay (drag_dt_for_slip = 0)
// would grow ~dt^{2/3} without bound; the guard keeps the gas internal
// energy positive (>= half of what it had plus the viscous gain).
TEST(Pte, SlipDrawCannotEmptyTheGas) {
  TwoBin s(0.3, 0.2);
  const int dim = 3;
  const double e0 = gc::gas_internal_energy(s.c.gas, dim);
  const Totals t0 = totals(s.c, dim);
  for (double dt : {1e6, 1e30}) {
    MixtureCell a = s.c;
    gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, dt, 0.0);
    EXPECT_TRUE(cell_finite(a));
    EXPECT_GE(gc::gas_internal_energy(a.gas, dim), 0.5 * e0 * (1 - 1e-12));
    EXPECT_NEAR(totals(a, dim).energy, t0.energy, 1e-14 * t0.energy);
  }
  // Without the guard the draw would exceed the gas internal energy:
  gc::FrozenState f;
  gc::freeze_state(s.c, s.mat, dim, f);
  const double g0 = gg::lebowitz_g0(f.alpha_g, f.sum_a_over_d, 10e-6, 10e-6);
  const double xi = gg::pte_slip_coefficient(0.2, 1.8e-5, gc::slip_speed(f.v_g, f.v[1], dim), g0, 10e-6, 1300);
  const double m = s.c.bin[1].alpha_rho;
  EXPECT_GT(1.5 * m * gc::pte_slip_update(0.0, xi, m, 1e30), e0);
}

// ------------------------------------------------------------ conservation --

// The solver's source halves (S_Theta S_qD, then S_qD S_Theta) with everything on, for 1, 2
// and 8 bins with absent bins, dims 1-3, both drag schemes, dt = 2e-5 s
// (stiff for the 5 um bin): mass unchanged bit for bit, momentum (each
// component, relative to sum |p|) and total energy (gas total + PTE +
// internal + granular kinetic) to 1e-13. The states carry kinetic energy
// ~1 % and PTE ~1e-5 of the total, so a dropped term would show.
TEST(Conservation, MassMomentumEnergyToRoundOff) {
  double worst_p = 0, worst_e = 0;
  for (auto scheme : {gc::DragScheme::Coupled, gc::DragScheme::PairwiseSequential}) {
    for (int dim = 1; dim <= 3; ++dim) {
      for (int variant = 0; variant < 5; ++variant) {
        EightBin s(variant < 4 ? 0.05 : 0.02, 11 + variant);
        s.sw.drag_scheme = scheme;
        MixtureCell& c = s.c;
        const double vg[3] = {150, -40, 25};
        if (variant == 0) c.nbins = 1;                                   // 1 bin
        if (variant == 1) { c.nbins = 1; c.bin[0].alpha_rho = 0; for (double& p : c.bin[0].momentum) p = 0; }  // 1 absent
        if (variant == 2) c.nbins = 2;                                   // 2 bins
        if (variant == 3) { c.nbins = 3; }                               // 2 present + absent (bin 2)
        set_gas(c, s.mat, s.eos, 1.3, vg, 500);
        const Totals t0 = totals(c, dim);
        MixtureCell a = c;
        for (int step = 0; step < 5; ++step) strang_source_step(a, s.mat, s.eos, s.tr, s.sw, dim, 2e-5);
        const Totals t1 = totals(a, dim);
        ASSERT_TRUE(cell_finite(a));
        EXPECT_EQ(t1.mass, t0.mass);
        EXPECT_EQ(a.gas.alpha_rho, c.gas.alpha_rho);
        for (int l = 0; l < c.nbins; ++l) EXPECT_EQ(a.bin[l].alpha_rho, c.bin[l].alpha_rho);
        for (int k = 0; k < dim; ++k) {
          const double e = std::fabs(t1.mom[k] - t0.mom[k]) / t0.abs_mom[k];
          worst_p = std::max(worst_p, e);
          EXPECT_LT(e, 1e-13) << "dim " << dim << " variant " << variant << " k " << k;
        }
        const double e = std::fabs(t1.energy - t0.energy) / t0.energy;
        worst_e = std::max(worst_e, e);
        EXPECT_LT(e, 1e-13) << "dim " << dim << " variant " << variant;
        // Something happened (the test can fail): the slip fell.
        if (variant != 1) {
          EXPECT_LT(std::fabs(vel(a.gas, 0) - vel(a.bin[0], 0)), 0.5 * std::fabs(vel(c.gas, 0) - vel(c.bin[0], 0)));
        }
      }
    }
  }
  std::printf("[measured] conservation: worst momentum %.2e, worst energy %.2e\n", worst_p, worst_e);
}

// ------------------------------------------------------------- robustness --

// Theta = 0 everywhere, bins with alpha = 0 and alpha = 1e-14 (below the
// floor), and a zero-slip state: everything stays finite, absent bins are
// untouched bit for bit, and Theta stays exactly 0 without slip.
TEST(Robustness, ThetaZeroAndAbsentBinsGiveNoNaN) {
  for (bool slip : {false, true}) {
    EightBin s(0.05);
    for (int l = 0; l < 8; ++l) {
      s.c.bin[l].pte = 0.0;
      if (!slip && l != 5)
        for (int k = 0; k < 3; ++k) s.c.bin[l].momentum[k] = 0.0;  // slip exactly 0
    }
    if (!slip) set_gas(s.c, s.mat, s.eos, 1.3, std::vector<double>{0, 0, 0}.data(), 500);
    for (int dim = 1; dim <= 3; ++dim) {
      MixtureCell a = s.c;
      for (int step = 0; step < 3; ++step) strang_source_step(a, s.mat, s.eos, s.tr, s.sw, dim, 1e-5);
      EXPECT_TRUE(cell_finite(a));
      EXPECT_TRUE(same_bits(a.bin[2], s.c.bin[2]));
      EXPECT_TRUE(same_bits(a.bin[5], s.c.bin[5]));
      for (int l = 0; l < 8; ++l) {
        EXPECT_GE(a.bin[l].pte, 0.0);
        if (!slip) {
          EXPECT_EQ(a.bin[l].pte, 0.0);
        }
      }
      if (slip) {
        EXPECT_GT(a.bin[0].pte, 0.0);
      }
    }
  }
  // All bins absent, and a cell with no bins at all.
  EightBin s(0.0);
  for (int l = 0; l < 8; ++l) s.c.bin[l] = BinCell{};
  MixtureCell a = s.c;
  strang_source_step(a, s.mat, s.eos, s.tr, s.sw, 3, 1e-3);
  EXPECT_TRUE(cell_finite(a));
  EXPECT_EQ(a.gas.energy, s.c.gas.energy);
  a.nbins = 0;
  strang_source_step(a, s.mat, s.eos, s.tr, s.sw, 3, 1e-3);
  EXPECT_TRUE(cell_finite(a));
}

// Huge dt on a dense 8-bin bed (alpha_t ~ 0.4, K xi_D dt ~ 1e35): the
// coupled scheme puts every phase at the common (mass-weighted) velocity, each
// component inside the initial range; the gas internal energy only grows
// (dissipation); temperatures and Theta stay finite and positive. The
// pairwise scheme stays inside the range too.
TEST(Robustness, HugeDtRelaxesToCommonVelocityWithoutOvershoot) {
  for (auto scheme : {gc::DragScheme::Coupled, gc::DragScheme::PairwiseSequential}) {
    EightBin s(0.06);
    s.sw.drag_scheme = scheme;
    const int dim = 3;
    double vmin[3], vmax[3], pc[3] = {0, 0, 0}, mt = 0;
    for (int k = 0; k < 3; ++k) vmin[k] = vmax[k] = vel(s.c.gas, k);
    mt = s.c.gas.alpha_rho;
    for (int k = 0; k < 3; ++k) pc[k] = s.c.gas.momentum[k];
    for (int l = 0; l < 8; ++l) {
      if (l == 2 || l == 5) continue;
      mt += s.c.bin[l].alpha_rho;
      for (int k = 0; k < 3; ++k) {
        vmin[k] = std::min(vmin[k], vel(s.c.bin[l], k));
        vmax[k] = std::max(vmax[k], vel(s.c.bin[l], k));
        pc[k] += s.c.bin[l].momentum[k];
      }
    }
    for (double dt : {1e-2, 1e30}) {
      MixtureCell a = s.c;
      gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, dt);
      ASSERT_TRUE(cell_finite(a));
      EXPECT_GT(gc::gas_internal_energy(a.gas, dim), 0.0);
      for (int k = 0; k < 3; ++k) {
        const double tol = 1e-12 * (vmax[k] - vmin[k]);
        EXPECT_GE(vel(a.gas, k), vmin[k] - tol);
        EXPECT_LE(vel(a.gas, k), vmax[k] + tol);
        for (int l = 0; l < 8; ++l) {
          if (l == 2 || l == 5) continue;
          EXPECT_GE(vel(a.bin[l], k), vmin[k] - tol);
          EXPECT_LE(vel(a.bin[l], k), vmax[k] + tol);
          if (scheme == gc::DragScheme::Coupled && dt > 1) {
            EXPECT_NEAR(vel(a.bin[l], k), pc[k] / mt, 1e-12 * (vmax[k] - vmin[k])) << l << " " << k;
          }
        }
        if (scheme == gc::DragScheme::Coupled && dt > 1) {
          EXPECT_NEAR(vel(a.gas, k), pc[k] / mt, 1e-12 * (vmax[k] - vmin[k]));
        }
      }
      EXPECT_GT(gas_T(a, s.eos, dim), 0.0);
      for (int l = 0; l < 8; ++l)
        if (l != 2 && l != 5) {
          EXPECT_GT(bin_T(a.bin[l], s.mat[l]), 0.0);
        }
      gc::integrate_pte(a, s.mat, s.eos, s.tr, s.sw, dim, dt, dt);
      ASSERT_TRUE(cell_finite(a));
      for (int l = 0; l < 8; ++l) EXPECT_GE(a.bin[l].pte, 0.0);
    }
  }
}

// One pair over dt from 1e-12 to 1e12 s: the velocity difference keeps its
// direction and its magnitude falls monotonically with dt (never reversed).
TEST(Robustness, NoReversalForAnyDt) {
  TwoBin s;
  s.c.nbins = 1;
  set_gas(s.c, s.mat, s.eos, 1.1, std::vector<double>{160, 10, 0}.data(), 420);
  s.sw.heat_transfer = false;
  const int dim = 2;
  double prev = 1e300;
  const double d0x = vel(s.c.gas, 0) - vel(s.c.bin[0], 0), d0y = vel(s.c.gas, 1) - vel(s.c.bin[0], 1);
  for (double lg = -12; lg <= 12; lg += 0.5) {
    MixtureCell a = s.c;
    gc::integrate_drag_heat(a, s.mat, s.eos, s.tr, s.sw, dim, std::pow(10.0, lg));
    const double dx = vel(a.gas, 0) - vel(a.bin[0], 0), dy = vel(a.gas, 1) - vel(a.bin[0], 1);
    EXPECT_GE(dx * d0x + dy * d0y, 0.0) << lg;
    const double mag = std::hypot(dx, dy);
    EXPECT_LE(mag, prev + 1e-12 * std::hypot(d0x, d0y)) << lg;
    prev = mag;
  }
  EXPECT_LT(prev, 1e-9 * std::hypot(d0x, d0y));
}

// ----------------------------------------------------------------- device --

namespace {

// Both halves of the Strang source step on each cell, in a kernel (a
// functor, not a lambda in the test body, so that the CUDA build compiles it).
struct SourceStepOnDevice {
  Kokkos::View<MixtureCell*> cells;
  Kokkos::View<BinMaterial*> mats;
  IdealGas eos;
  gc::GasTransport tr;
  gc::SourceSwitches sw;
  int dim;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    gc::integrate_sources_half(cells(i), mats.data(), eos, tr, sw, dim, 1e-5, true);
    gc::integrate_sources_half(cells(i), mats.data(), eos, tr, sw, dim, 1e-5, false);
  }
};

}  // namespace

// The integrators run inside a Kokkos kernel (device-callable) and give the
// host result.
TEST(Device, KernelMatchesHost) {
  EightBin s(0.05);
  const int n = 16, dim = 2;
  Kokkos::View<MixtureCell*> cells("cells", n);
  Kokkos::View<BinMaterial*> mats("mats", gg::kMaxBins);
  auto hc = Kokkos::create_mirror_view(cells);
  auto hm = Kokkos::create_mirror_view(mats);
  for (int i = 0; i < n; ++i) {
    hc(i) = s.c;
    hc(i).gas.momentum[0] *= 1.0 + 0.01 * i;
  }
  for (int l = 0; l < gg::kMaxBins; ++l) hm(l) = s.mat[l];
  Kokkos::deep_copy(cells, hc);
  Kokkos::deep_copy(mats, hm);
  Kokkos::parallel_for("sources", n, SourceStepOnDevice{cells, mats, s.eos, s.tr, s.sw, dim});
  Kokkos::fence();
  Kokkos::deep_copy(hc, cells);
  for (int i = 0; i < n; ++i) {
    MixtureCell h = s.c;
    h.gas.momentum[0] *= 1.0 + 0.01 * i;
    strang_source_step(h, s.mat, s.eos, s.tr, s.sw, dim, 1e-5);
    EXPECT_NEAR(hc(i).gas.energy, h.gas.energy, 1e-12 * std::fabs(h.gas.energy));
    for (int l = 0; l < 8; ++l) {
      EXPECT_NEAR(hc(i).bin[l].pte, h.bin[l].pte, 1e-12 * std::fabs(h.bin[l].pte) + 1e-300);
      EXPECT_NEAR(hc(i).bin[l].momentum[0], h.bin[l].momentum[0], 1e-12 * std::fabs(h.bin[l].momentum[0]) + 1e-300);
    }
    EXPECT_NE(hc(i).gas.energy, s.c.gas.energy);
  }
}
