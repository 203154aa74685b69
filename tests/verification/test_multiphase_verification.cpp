// Verification of the coupled gas + granular solver (bins present):
//   MultiphasePressureEquilibrium  uniform p, u across volume-fraction jumps
//   MultiphaseConservation         mass, momentum to round-off; energy drift
//   MultiphaseDustyShockRelaxation far-behind state of a piston-driven shock
//                                  in a dusty gas vs the equilibrium jump
//   MultiphaseGranularRiemann      granular shock speed vs Rankine-Hugoniot
//   MultiphaseNoNaNStress          admissibility of every cell at every step
//   MultiphaseSmoothConvergence    order of accuracy on an advected alpha wave
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "grainshock/diagnostics/run_diagnostics.hpp"
#include "grainshock/physics/granular/friction.hpp"
#include "grainshock/physics/granular/solids_pressure.hpp"
#include "tests/support/dusty_equilibrium.hpp"
#include "tests/support/equilibrium_decks.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Advances exactly n steps at the CFL time step; `each` sees every step.
template <class Callback>
void run_steps(gs::Simulation& sim, int n, Callback each) {
  for (int s = 0; s < n; ++s) {
    sim.advance(sim.stable_dt());
    each(sim);
  }
}

double history_value(const gs::HistoryRow& row, const std::string& name) {
  for (size_t i = 0; i < row.names.size(); ++i)
    if (row.names[i] == name) return row.values[i];
  ADD_FAILURE() << "no history column " << name;
  return 0;
}

using gs::testing::field_values;

std::string bin_name(int l) { return "bin" + std::to_string(l + 1); }

// ---------------------------------------------------------------------------
// 1. Pressure equilibrium across volume-fraction jumps.
// ---------------------------------------------------------------------------

// Largest relative deviations of gas p, gas velocity and each present bin's
// velocity from the uniform initial values, over all cells.
struct EquilibriumDeviation {
  double p = 0, u_gas = 0, u_bin = 0, u_bin_trace = 0, T_gas = 0;
};

EquilibriumDeviation equilibrium_deviation(gs::Simulation& sim, double p0, const double* u0, double T0) {
  const auto s = gs::take_snapshot(sim);
  const int dim = s.grid.dim;
  const char* gv[3] = {"gas.u", "gas.v", "gas.w"};
  const char* bv[3] = {".u", ".v", ".w"};
  double speed = 0;
  for (int d = 0; d < dim; ++d) speed = std::max(speed, std::fabs(u0[d]));
  EquilibriumDeviation e;
  const auto& p = field_values(s, "gas.p");
  const auto& T = field_values(s, "gas.T");
  for (size_t o = 0; o < p.size(); ++o) {
    e.p = std::max(e.p, std::fabs(p[o] - p0) / p0);
    e.T_gas = std::max(e.T_gas, std::fabs(T[o] - T0) / T0);
  }
  for (int d = 0; d < dim; ++d) {
    const auto& u = field_values(s, gv[d]);
    for (size_t o = 0; o < u.size(); ++o) e.u_gas = std::max(e.u_gas, std::fabs(u[o] - u0[d]) / speed);
  }
  // Bins: alpha-weighted, alpha |u - u0| / (alpha_peak |u0|), i.e. the
  // momentum error against the bin's peak momentum density; the plain
  // relative velocity error where alpha > 1e-6 is kept for the printout.
  const int nbins = sim.layout().nbins;
  for (int l = 0; l < nbins; ++l) {
    const auto& a = field_values(s, bin_name(l) + ".alpha");
    const double a_peak = *std::max_element(a.begin(), a.end());
    for (int d = 0; d < dim; ++d) {
      const auto& u = field_values(s, bin_name(l) + bv[d]);
      for (size_t o = 0; o < u.size(); ++o) {
        if (!(a[o] > 1e-12)) continue;
        const double dev = std::fabs(u[o] - u0[d]) / speed;
        e.u_bin = std::max(e.u_bin, a[o] / a_peak * dev);
        if (a[o] > 1e-6) e.u_bin_trace = std::max(e.u_bin_trace, dev);
      }
    }
  }
  return e;
}

const char* const kTwoBins = gs::testing::kEquilibriumBins;

// Runs `steps` steps, sampling the deviations every `every` steps.
EquilibriumDeviation run_equilibrium(const std::string& deck, const std::vector<std::string>& overrides, int steps,
                                     int every, const double* u0, double& t_reached) {
  auto sim = gs::testing::make_simulation(deck, overrides);
  EquilibriumDeviation worst;
  run_steps(sim, steps, [&](gs::Simulation& s) {
    if (s.step() % every != 0) return;
    const auto e = equilibrium_deviation(s, 1e5, u0, 300.0);
    worst.p = std::max(worst.p, e.p);
    worst.u_gas = std::max(worst.u_gas, e.u_gas);
    worst.u_bin = std::max(worst.u_bin, e.u_bin);
    worst.u_bin_trace = std::max(worst.u_bin_trace, e.u_bin_trace);
    worst.T_gas = std::max(worst.T_gas, e.T_gas);
  });
  t_reached = sim.time();
  return worst;
}

// One configuration of the equilibrium test and the bounds it must meet.
struct EquilibriumCase {
  const char* label;
  std::vector<std::string> overrides;
  double tol_p, tol_u;  // relative to p0 and to the speed
};

// The configurations: the defaults (all sources on), another integrator and
// limiter, and two that isolate the one round-off amplifier found (see the
// test comment): the zero-granular-temperature model (terms.pte false) and
// PTE on with the dense-packing dissipation F off; and no sources at all.
std::vector<EquilibriumCase> equilibrium_cases() {
  return {
      {"defaults (MUSCL minmod, SSP-RK3, drag/heat/PTE on)", {}, 1e-11, 1e-10},
      {"RK4 + van Albada, sources on", {"numerics.integrator=rk4", "numerics.limiter=van_albada"}, 1e-11, 1e-10},
      {"terms.pte false", {"granular.terms.pte=false"}, 1e-12, 1e-12},
      {"dense_packing.dissipation false", {"granular.dense_packing.dissipation=false"}, 1e-12, 1e-12},
      {"all sources off",
       {"granular.terms.drag=false", "granular.terms.bin_drag=false", "granular.terms.heat_transfer=false",
        "granular.terms.pte=false"},
       1e-12,
       1e-12},
  };
}

void check_equilibrium_case(const EquilibriumCase& c, const EquilibriumDeviation& w, const char* what, int steps,
                            double t) {
  std::printf("pressure equilibrium %s, %s, %d steps (t = %.3e s): max rel dev p %.2e u_gas %.2e u_bins %.2e "
              "(alpha-weighted; unweighted where alpha > 1e-6: %.2e) T_gas %.2e\n",
              what, c.label, steps, t, w.p, w.u_gas, w.u_bin, w.u_bin_trace, w.T_gas);
  EXPECT_LT(w.p, c.tol_p) << what << ", " << c.label;
  EXPECT_LT(w.u_gas, c.tol_u) << what << ", " << c.label;
  EXPECT_LT(w.u_bin, c.tol_u) << what << ", " << c.label;
  // The gas temperature (i.e. rho_g) is uniform too: alpha_g rho_g is
  // advected with the same face alpha_g the solids use.
  EXPECT_LT(w.T_gas, c.tol_p) << what << ", " << c.label;
}

}  // namespace

// A uniform gas pressure and velocity with every bin at the same velocity,
// Theta = 0 and the gas temperature is an exact steady (translating) state of
// the model; the discretisation of eq. 4.2-4.7 (alpha_g on the face from the
// particle side, the non-conservative terms with the same interface pressure)
// keeps it to round-off across arbitrary volume-fraction jumps (PHYSICS.md,
// "Fluxes"). The sources see zero slip and equal temperatures, so drag, heat
// transfer and the PTE terms must not disturb it. Hundreds of steps on a
// periodic domain, jumps of alpha up to 0.35 (both bins, one bin, none).
//
// Measured (OpenMP build): all sources off, or PTE off, or F off: p, u
// within ~3e-14. With the defaults p 4e-13 and u_gas 1e-11: the PTE slip
// production turns the round-off slip (|dv| ~ 1e-15 |v|) into Theta ~
// |dv|^{4/3} (corrected 4.44 integrates d Theta^{3/2}/dt = xi ~ |dv|^2), so
// the compaction speed c ~ |dv|^{2/3} is no longer exactly 0 and the
// dense-packing dissipation F ~ c (arL - arR) acts at the jumps: a round-off
// amplifier (|dv|^{2/3}), not an O(1) error, bounded here at 1e-11 (p) and
// 1e-10 (u). Tolerances: 1e-12 where exact to round-off, those where the
// amplifier is on; an inconsistency between the gas's face alpha_g and the
// solids' volume flux would show at the first step as a pressure error of
// the order of the jump times the Mach number, orders of magnitude above.
// Bin velocities are checked alpha-weighted (alpha |u - u0| / alpha_peak,
// the momentum error against the bin's peak momentum): in the diffused tails
// (alpha -> 1e-12) u = (alpha rho u)/(alpha rho) is the round-off of fluxes
// of the size of the neighbours' (~1e-16 alpha_neighbour) divided by a
// vanishing alpha; the plain relative velocity error where alpha > 1e-6 is
// printed (1e-14 .. 1e-9), not asserted.
TEST(MultiphasePressureEquilibrium, OneDimensionalAlphaJumps) {
  const std::string deck = gs::testing::translating_jumps_1d_deck(
      "mesh: {dim: 1, cells: [200], block_cells: [50], lower: [0.0], upper: [1.0]}\n"
      "boundary: {x_lower: periodic, x_upper: periodic}\n");
  const double u0[3] = {10.0, 0, 0};
  for (const auto& c : equilibrium_cases()) {
    double t = 0;
    const auto w = run_equilibrium(deck, c.overrides, 400, 20, u0, t);
    check_equilibrium_case(c, w, "1D", 400, t);
    // The jumps really moved: 400 steps at 10 m/s (CFL 0.5) is > 5 cells.
    EXPECT_GT(t * 10.0, 5 * 1.0 / 200);
  }
}

// 2D: circular regions of two bins carried diagonally (u = v = 10 m/s) across
// a periodic box, so the alpha jumps cut the grid at every angle and both
// directions' non-conservative terms act. Same bounds and reasons as in 1D.
TEST(MultiphasePressureEquilibrium, TwoDimensionalCircularRegionDiagonalVelocity) {
  const std::string deck = gs::testing::translating_discs_2d_deck(
      "mesh: {dim: 2, cells: [48, 48], block_cells: [16, 24], lower: [0.0, 0.0], upper: [1.0, 1.0]}\n"
      "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n");
  const double u0[3] = {10.0, 10.0, 0};
  const auto cases = equilibrium_cases();
  for (const auto& c : {cases[0], cases[2]}) {
    double t = 0;
    const auto w = run_equilibrium(deck, c.overrides, 250, 25, u0, t);
    check_equilibrium_case(c, w, "2D", 250, t);
  }
}

// Dense-packing flux F and the gas (docs/model.md, "Dense-packing flux and
// the gas"). One bin at rest in a periodic bed of alpha 0.30 | 0.38 | 0.45
// (below the friction onset) under a uniform gas at rest, with Theta chosen
// per region so the solids pressure is the same everywhere: no force on
// anything, and c_s > 0, so F = c_raw (alpha_M/alpha_max)(arL - arR)/2 is
// the only flux, here at any alpha (dissipation_onset: none; by default F
// starts at alpha_c, where friction would add forces). The solids
// volume F moves must displace as much gas;
// otherwise alpha_g changes with no matching gas mass and energy and the gas
// pressure jumps by O(dt) in the first step. With the displacement, the gas
// can only respond to the bin's motion: F mixes alpha and Theta at the jumps,
// p_s (non-linear in alpha) is no longer uniform there, the bin accelerates
// (O(dt)) and moves gas (O(dt^2)). Measured (one step at the CFL dt, 5 mm
// cells; CFL 0.8): |d alpha| 3.2e-3; |dp|/p 1.2e-5 and |u_g| 7.9e-4 m/s,
// falling 2.5x and 8x when dt halves (at CFL 0.5, when this was written:
// 2.1e-3; 6.8e-6 and 1.9e-4, 3.1x and 8x; with the displacement flux
// removed 3.6e-3 (the estimate gamma |d alpha|/alpha_g = 5e-3) and
// 0.12 m/s, falling 1.6x and 3.2x). Bounds: |dp|/p < 1e-2 |d alpha| (3x the physical response,
// 180x below the inconsistency), |u_g| < 1e-3 m/s, ratio > 2.5.
TEST(MultiphasePressureEquilibrium, DensePackingFluxKeepsPressureUniform) {
  const double rho_s = 2500, d = 1e-3, e = 1.0;
  const double alphas[3] = {0.30, 0.38, 0.45};
  double theta[3];
  // p_s is linear in Theta for one bin: p_s(alpha, Theta) = Theta p_s(alpha, 1).
  const double theta_dense = 4.0;
  auto ps_unit = [&](double a) {
    const double one = 1.0;
    return gs::granular::solids_pressure_poly(0, &a, &rho_s, &d, &one, 1, e);
  };
  for (int r = 0; r < 3; ++r) theta[r] = theta_dense * ps_unit(alphas[2]) / ps_unit(alphas[r]);
  char deck[2048];
  std::snprintf(deck, sizeof deck,
                "problem: {t_end: 1.0}\n"
                "mesh: {dim: 1, cells: [120], block_cells: [40], lower: [0.0], upper: [0.6]}\n"
                "boundary: {x_lower: periodic, x_upper: periodic}\n"
                "granular:\n"
                "  bins: [{diameter: %g, density: %g, cv: 800.0, restitution: %g}]\n"
                "  dense_packing: {dissipation_onset: none}\n"
                "initial:\n"
                "  state: {T: 300.0, p: 1.0e5, bins: [{alpha: %.17g, theta: %.17g}]}\n"
                "  regions:\n"
                "    - {shape: box, lower: [0.2], upper: [0.4], state: {T: 300.0, p: 1.0e5,"
                " bins: [{alpha: %.17g, theta: %.17g}]}}\n"
                "    - {shape: box, lower: [0.4], upper: [0.6], state: {T: 300.0, p: 1.0e5,"
                " bins: [{alpha: %.17g, theta: %.17g}]}}\n",
                d, rho_s, e, alphas[0], theta[0], alphas[1], theta[1], alphas[2], theta[2]);
  // Largest |p - p0|/p0 and |u_gas| [m/s] after one step of dt.
  auto first_step = [&](double dt_fraction, double& dp, double& du, double& dalpha) {
    auto sim = gs::testing::make_simulation(deck, {});
    sim.advance(dt_fraction * sim.stable_dt());
    const auto s = gs::take_snapshot(sim);
    dp = du = dalpha = 0;
    for (double p : field_values(s, "gas.p")) dp = std::max(dp, std::fabs(p - 1e5) / 1e5);
    for (double u : field_values(s, "gas.u")) du = std::max(du, std::fabs(u));
    const auto& a = field_values(s, "bin1.alpha");
    for (size_t o = 0; o < a.size(); ++o) {
      const double x = (o + 0.5) * 0.6 / a.size();
      const double a0 = x < 0.2 ? alphas[0] : x < 0.4 ? alphas[1] : alphas[2];
      dalpha = std::max(dalpha, std::fabs(a[o] - a0));
    }
  };
  double dp1, du1, da1, dp2, du2, da2;
  first_step(1.0, dp1, du1, da1);
  first_step(0.5, dp2, du2, da2);
  std::printf("dense-packing flux at a bed at rest, one step: dt: |dp|/p %.3e, |u_g| %.3e m/s, |d alpha| %.3e; dt/2: "
              "%.3e, %.3e m/s, %.3e; pressure ratio %.2f\n",
              dp1, du1, da1, dp2, du2, da2, dp1 / dp2);
  // F really moved solids volume: the first-order size of |d alpha|
  // (c dt/dx (arL - arR)/(2 rho_s) ~ 1e-3 here) halves with dt.
  EXPECT_GT(da1, 1e-4);
  EXPECT_GT(da1 / da2, 1.8);
  EXPECT_LT(dp1, 1e-2 * da1);
  EXPECT_LT(du1, 1e-3);
  EXPECT_GT(dp1 / dp2, 2.5);
}

// ---------------------------------------------------------------------------
// 2. Conservation on periodic domains.
// ---------------------------------------------------------------------------

namespace {

// A granular section with n bins of different sizes (50 um .. 400 um),
// densities (1000 .. 3000 kg/m^3), heat capacities and restitutions.
std::string bins_section(int n) {
  std::string s = "granular:\n  bins:\n";
  for (int l = 0; l < n; ++l) {
    const double f = n > 1 ? static_cast<double>(l) / (n - 1) : 0.0;
    char line[200];
    std::snprintf(line, sizeof line, "    - {diameter: %.6e, density: %.1f, cv: %.1f, restitution: %.2f}\n",
                  50e-6 * std::pow(8.0, f), 1000.0 + 2000.0 * std::fmod(0.37 * l + f, 1.0), 700.0 + 900.0 * f,
                  0.95 - 0.3 * f);
    s += line;
  }
  return s;
}

// Bin states of a region: alpha, velocity, Theta, T per bin, varied by bin.
std::string bin_states(int n, int dim, double alpha_total, double u, double v, double theta, double T) {
  std::string s = "[";
  for (int l = 0; l < n; ++l) {
    const double w = (1.0 + l) / (0.5 * n * (n + 1));  // weights sum to 1
    char b[200];
    if (dim == 1)
      std::snprintf(b, sizeof b, "{alpha: %.6e, u: %.4f, theta: %.4f, T: %.2f}", alpha_total * w, u * (1 - 0.1 * l),
                    theta * (1 + 0.2 * l), T + 5 * l);
    else
      std::snprintf(b, sizeof b, "{alpha: %.6e, u: %.4f, v: %.4f, theta: %.4f, T: %.2f}", alpha_total * w,
                    u * (1 - 0.1 * l), v * (1 + 0.05 * l), theta * (1 + 0.2 * l), T + 5 * l);
    s += std::string(l ? ", " : "") + b;
  }
  return s + "]";
}

// Sum over cells and bins of alpha rho |u|^2 / 2 times the cell volume.
double granular_kinetic_energy(gs::Simulation& sim) {
  const auto s = gs::take_snapshot(sim);
  const auto& g = s.grid;
  double vol = 1;  // Cartesian decks only
  for (int d = 0; d < g.dim; ++d) vol *= g.dx[d];
  const char* bv[3] = {".u", ".v", ".w"};
  double ke = 0;
  for (int l = 0; l < sim.layout().nbins; ++l) {
    const double rho = sim.config().granular.bins.mat[l].density;
    const auto& a = field_values(s, bin_name(l) + ".alpha");
    for (int d = 0; d < g.dim; ++d) {
      const auto& u = field_values(s, bin_name(l) + bv[d]);
      for (size_t o = 0; o < a.size(); ++o) ke += 0.5 * a[o] * rho * u[o] * u[o] * vol;
    }
  }
  return ke;
}

std::string conservation_deck(int dim, int nbins) {
  const bool two = dim == 2;
  std::string d = "problem: {t_end: 1.0}\n";
  d += two ? "mesh: {dim: 2, cells: [40, 40], block_cells: [20, 20], lower: [0.0, 0.0], upper: [0.2, 0.2]}\n"
             "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n"
           : "mesh: {dim: 1, cells: [200], block_cells: [50], lower: [0.0], upper: [0.2]}\n"
             "boundary: {x_lower: periodic, x_upper: periodic}\n";
  d += bins_section(nbins);
  d += "initial:\n";
  d += "  state: {T: 300.0, p: 1.0e5, u: 5.0, v: " + std::string(two ? "-3.0" : "0.0") +
       ", bins: " + bin_states(nbins, dim, 0.01, -10.0, 4.0, 2.0, 310.0) + "}\n";
  d += "  regions:\n";
  d += "    - {shape: box, lower: " + std::string(two ? "[0.03, 0.05]" : "[0.03]") + ", upper: " +
       (two ? "[0.1, 0.12]" : "[0.1]") + ", state: {T: 450.0, p: 3.0e5, u: 40.0, v: " + (two ? "20.0" : "0.0") +
       ", bins: " + bin_states(nbins, dim, 0.3, -30.0, 10.0, 10.0, 350.0) + "}}\n";
  d += "    - {shape: sphere, center: " + std::string(two ? "[0.14, 0.13]" : "[0.15]") +
       ", radius: 0.03, state: {T: 280.0, p: 0.6e5, u: -20.0, v: " + (two ? "-15.0" : "0.0") +
       ", bins: " + bin_states(nbins, dim, 0.45, 25.0, -20.0, 0.5, 260.0) + "}}\n";
  return d;
}

}  // namespace

// Every conserved quantity's flux is a face flux (mass of gas and of each
// bin) or telescopes: the non-conservative momentum terms -alpha_g grad p
// and -alpha_l grad p add up to -(1) grad p with the same interface pressure,
// a flux difference. The source step exchanges momentum and energy between
// phases conservatively. So on a periodic domain the gas mass, each bin's
// mass and the mixture momentum are conserved to round-off with every source
// on, through strong slip (up to 70 m/s), Theta > 0 and alpha_t up to 0.45
// initially (colliding fronts compact it past the friction onset 0.5).
// Tolerance 1e-13 relative (measured 2e-15 .. 3.4e-14 after up to 400
// steps; the sums are of 200 .. 1600 cells).
// The mixture energy (gas total + PTE + internal + granular kinetic) is not
// conserved by the hyperbolic step: granular kinetic energy has no equation
// of its own and -p_g div(sum alpha u), -p_s div u are non-conservative, so
// its drift is truncation error (the source step alone conserves it to
// round-off, checked separately below). Measured (relative to the total,
// which the gas internal energy dominates; the granular kinetic energy is
// 3e-4 .. 1e-3 of it): 1D 2 bins 3.6e-6, 1D 8 bins 1.1e-6, 2D 2 bins 1.6e-5,
// 2D 8 bins 7.2e-6 (coarser 2D cells). Bounds: ~3x those.
TEST(MultiphaseConservation, PeriodicMassMomentumToRoundOffEnergyDriftBounded) {
  struct Case {
    int dim, nbins, steps;
    double energy_bound;
  };
  for (const Case c : {Case{1, 2, 400, 1e-5}, Case{1, 8, 400, 4e-6}, Case{2, 2, 150, 5e-5}, Case{2, 8, 60, 2e-5}}) {
    auto sim = gs::testing::make_simulation(conservation_deck(c.dim, c.nbins));
    const auto& v = sim.layout();
    const auto t0 = sim.totals();
    const auto h0 = gs::history_row(sim, 5e-5);
    const double mass0 = history_value(h0, "mass"), energy0 = history_value(h0, "energy");
    const double ke0 = granular_kinetic_energy(sim);
    double max_mass = 0, max_mom = 0, max_energy = 0, energy_end = 0;
    double max_bin_mass[16] = {0};
    const double speed = 70.0;  // momentum scale: total mass times the largest speed
    run_steps(sim, c.steps, [&](gs::Simulation& s) {
      if (s.step() % 10 != 0) return;
      const auto t = s.totals();
      const auto h = gs::history_row(s, 5e-5);
      max_mass = std::max(max_mass, std::fabs(t[v.gas_density()] - t0[v.gas_density()]) / t0[v.gas_density()]);
      for (int l = 0; l < v.nbins; ++l)
        max_bin_mass[l] = std::max(max_bin_mass[l], std::fabs(t[v.bin_density(l)] - t0[v.bin_density(l)]) /
                                                        t0[v.bin_density(l)]);
      for (const char* m : {"momentum_x", "momentum_y"}) {
        if (c.dim == 1 && m[9] == 'y') continue;
        max_mom = std::max(max_mom, std::fabs(history_value(h, m) - history_value(h0, m)) / (mass0 * speed));
      }
      energy_end = (history_value(h, "energy") - energy0) / energy0;
      max_energy = std::max(max_energy, std::fabs(energy_end));
    });
    double worst_bin = 0;
    for (int l = 0; l < v.nbins; ++l) worst_bin = std::max(worst_bin, max_bin_mass[l]);
    std::printf("conservation %dD, %d bins, %d steps (t = %.3e s): max rel drift gas mass %.2e, bin mass %.2e, "
                "mixture momentum %.2e, mixture energy max |drift| %.3e (at the end %+.3e; granular kinetic energy "
                "is %.2e of the total)\n",
                c.dim, c.nbins, c.steps, sim.time(), max_mass, worst_bin, max_mom, max_energy, energy_end,
                ke0 / energy0);
    EXPECT_LT(max_mass, 1e-13);
    EXPECT_LT(worst_bin, 1e-13);
    EXPECT_LT(max_mom, 1e-13);
    EXPECT_LT(max_energy, c.energy_bound);
  }
}

// The energy error of the hyperbolic step is truncation error at the alpha
// and velocity jumps of the initial state: it must stay bounded (not grow)
// as the grid is refined. 1D, 2 bins, t = 0.5 ms at 200, 400, 800 cells:
// measured -2.9e-6, -2.5e-6, -2.3e-6 (it converges to a small non-zero
// value: a non-conservative product at a discontinuity need not vanish).
// Asserted: each below 1e-5 and the finest not above 1.5x the coarsest. A
// grid-scale instability (the large-size-ratio test below) fails this.
TEST(MultiphaseConservation, EnergyDriftBoundedUnderRefinement) {
  double drift[3];
  const int n[3] = {200, 400, 800};
  for (int r = 0; r < 3; ++r) {
    auto sim = gs::testing::make_simulation(conservation_deck(1, 2), {"mesh.cells=[" + std::to_string(n[r]) + "]",
                                                                      "mesh.block_cells=[" + std::to_string(n[r] / 4) + "]"});
    const double e0 = history_value(gs::history_row(sim, 5e-5), "energy");
    gs::testing::run_to(sim, 5e-4);
    drift[r] = (history_value(gs::history_row(sim, 5e-5), "energy") - e0) / e0;
  }
  std::printf("energy drift at t = 0.5 ms, 1D 2 bins: N=200 %+.3e, N=400 %+.3e, N=800 %+.3e\n", drift[0], drift[1],
              drift[2]);
  for (double d : drift) EXPECT_LT(std::fabs(d), 1e-5);
  EXPECT_LE(std::fabs(drift[2]), 1.5 * std::fabs(drift[0]));
}

// Found by this test (disabled so the suite stays green; run with
// --gtest_also_run_disabled_tests). Same deck as above (conservation_deck(1,
// 2)) but with the bins 5 um (1000 kg/m^3) and 400 um (1740 kg/m^3), a size
// ratio of 80: at 800 cells a grid-scale (odd-even) oscillation grows in the
// 400 um bin where the dense sphere (alpha_t 0.45) meets the dilute
// background (x ~ 0.18 m): alpha_2, Theta_2 and p_s,2 alternate cell to cell
// (Theta_2 1e-8 / 30 m^2/s^2, p_s,2 4e4 / 1e6 Pa), Theta_2 reaches 1.2e4
// m^2/s^2 and the mixture energy drifts by +7e-3 by t = 0.5 ms (one bin, or
// sizes 50/400 um: -1e-6 .. -7e-6, bounded); at 1600 cells the run dies at t = 7.8e-5
// s (gas p = -3e34 Pa). CFL 0.3 does not help; pte false (Theta = 0) removes
// it; F/G off do not. Ratios 20 (20/400 um) are stable at 800 cells but
// not at 1600 (drift 1.5e-3, Theta 800).
// Found by this test and fixed in GranularClosures. Cause: the flux and the CFL used the mixture compaction
// speed c_s,mix of 3.29 with g0_mix of 3.35 (~7.8 m/s here), while the bin's
// pressure (3.13 with Lebowitz g0_ll ~ 1/ag + 1.5 d_l S/ag^2, S dominated by
// the 5 um bin: g0_22 ~ 110) has dP_2/d(alpha_2 rho_2) ~ 180 m^2/s^2 and an
// adiabatic (PTE) speed ~ 67 m/s: the 400 um bin at ~20 m/s is "supersonic"
// for the flux (M = u/c_mix > 1: p12 and mdot fully upwinded, no pressure
// diffusion) while its pressure waves run both ways - the downwinded
// left-running wave is unstable. The fix, now in the solver:
// with the closure kernel's compaction speed raised to c = max(c_mix,
// max_l c_l), c_l^2 = Theta_l (A_l + 2/3 A_l^2), A_l = p_s,l/(alpha_l rho_l
// Theta_l) (the monodisperse 3.29 form for each bin's own pressure), this
// test passes (drift -9e-7, max Theta_2 50), 1600 cells run through (drift
// +7e-6) and every other Multiphase test is unchanged.
TEST(MultiphaseConservation, LargeSizeRatioEnergyDriftStaysBounded) {
  std::string deck = conservation_deck(1, 2);
  const std::string d1 = "diameter: 5.000000e-05", d2 = "diameter: 4.000000e-04";
  deck.replace(deck.find(d1), d1.size(), "diameter: 5.000000e-06");
  auto sim = gs::testing::make_simulation(deck, {"mesh.cells=[800]", "mesh.block_cells=[200]"});
  ASSERT_NE(deck.find(d2), std::string::npos);
  const double e0 = history_value(gs::history_row(sim, 5e-5), "energy");
  double theta_max = 0;
  gs::testing::run_to(sim, 5e-4, [&](gs::Simulation& s) {
    if (s.step() % 20) return;
    const auto snap = gs::take_snapshot(s);
    for (double x : field_values(snap, "bin2.theta")) theta_max = std::max(theta_max, x);
  });
  const double drift = (history_value(gs::history_row(sim, 5e-5), "energy") - e0) / e0;
  std::printf("5 um + 400 um bins, 800 cells, t = 0.5 ms: energy drift %+.3e, max Theta_2 %.3e m^2/s^2\n", drift,
              theta_max);
  EXPECT_LT(std::fabs(drift), 1e-5);
  EXPECT_LT(theta_max, 200.0);
}

// A spatially uniform periodic state makes every face flux of a component
// the same number and every interface difference exactly zero, so the
// hyperbolic step leaves U untouched bit for bit and only the source step
// acts. With 8 bins slipping against the gas and each other, at different
// temperatures, with Theta > 0, the drag / heat / PTE exchanges change the
// state strongly (checked: the slip decays) while the mixture energy, like
// momentum, must stay constant to round-off (the gas pays for the kinetic
// energy the bins gain, 4.41; PTE losses go to gas or bin internal energy).
// Tolerance 1e-13 relative.
TEST(MultiphaseConservation, SourceStepConservesEnergyToRoundOff) {
  const std::string deck = std::string("problem: {t_end: 1.0}\n") +
                           "mesh: {dim: 2, cells: [8, 8], block_cells: [4, 8], lower: [0.0, 0.0], upper: [0.01, 0.01]}\n"
                           "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n" +
                           bins_section(8) + "initial:\n  state: {T: 300.0, p: 1.0e5, u: 5.0, v: -3.0, bins: " +
                           bin_states(8, 2, 0.35, -60.0, 25.0, 20.0, 400.0) + "}\n";
  auto sim = gs::testing::make_simulation(deck);
  const auto h0 = gs::history_row(sim, 5e-5);
  const double e0 = history_value(h0, "energy"), mass = history_value(h0, "mass");
  const double u_bin0 = history_value(h0, "bin1.u_mean");
  double max_e = 0, max_m = 0;
  run_steps(sim, 200, [&](gs::Simulation& s) {
    const auto h = gs::history_row(s, 5e-5);
    max_e = std::max(max_e, std::fabs(history_value(h, "energy") - e0) / e0);
    for (const char* m : {"momentum_x", "momentum_y"})
      max_m = std::max(max_m, std::fabs(history_value(h, m) - history_value(h0, m)) / (mass * 60.0));
  });
  const auto h1 = gs::history_row(sim, 5e-5);
  const double u_gas = [&] {
    const auto snap = gs::take_snapshot(sim);
    return field_values(snap, "gas.u")[0];
  }();
  std::printf("uniform state, sources only, 200 steps (t = %.3e s): bin1 slip %.3f -> %.3f m/s, max rel drift "
              "energy %.2e, momentum %.2e\n",
              sim.time(), u_bin0 - 5.0, history_value(h1, "bin1.u_mean") - u_gas, max_e, max_m);
  EXPECT_LT(std::fabs(history_value(h1, "bin1.u_mean") - u_gas), 0.5 * std::fabs(u_bin0 - 5.0));
  EXPECT_LT(max_e, 1e-13);
  EXPECT_LT(max_m, 1e-13);
}




// ---------------------------------------------------------------------------
// 3. Dusty-gas shock: the equilibrium state far behind the relaxation zone.
// ---------------------------------------------------------------------------

namespace {

// Largest x where field > level (the front of a right-running wave).
double front_position(const gs::Snapshot& s, const std::string& name, double level) {
  const auto& v = field_values(s, name);
  double x_front = -1e300;
  for (size_t o = 0; o < v.size(); ++o)
    if (v[o] > level) x_front = std::max(x_front, gs::testing::snapshot_center(s, o, 0));
  return x_front;
}

}  // namespace

// A Mach 1.4 shock in air (67 kPa, 295 K ahead) entering a uniform dilute
// cloud of two bins of small grains (5 um, 1300 kg/m^3, alpha 2.6e-4, and
// 3 um, 2500 kg/m^3, alpha 1.3e-4) that fills the whole domain, posed as a
// piston problem in the piston frame so that the equilibrium state follows
// from the driving velocity alone: the cloud and the gas arrive from the
// right at U = 196.75 m/s (the gas velocity behind a Mach 1.4 shock at rest
// in the lab, so the first, frozen shock is Mach 1.4) and meet a reflecting
// wall at x = 0. A frozen gas shock runs into the cloud; behind it drag and
// heat transfer bring the grains to the gas velocity and temperature; the
// wave becomes steady (speed W) and leaves the mixture at rest at the
// equilibrium state (tests/support/dusty_equilibrium.hpp, derived independently of the
// solver from the conservation laws). All sources on (drag, bin drag, heat,
// PTE). The plateau [0.06, 0.16] m at t = 1.5 ms lies behind the relaxation
// zone (the p = (p1+p2)/2 point is at ~0.26 m; velocity and temperature
// slips are < 0.2 m/s and < 0.05 K by 0.16 m) and in front of the wall layer
// (the mixture processed first, by the stronger initial frozen shock, is
// hotter: an entropy layer with the same p and u; plus the grains that hit
// the wall before relaxing, piled in the first cell).
// Mismatch measured at 0.5 mm cells (see the printout): p -6.3e-4, rho_g
// -1.2e-3, T_g +5.6e-4, T_p +5.3e-4, alpha -5.8e-4, u_g/U -4.8e-4, u_p/U
// -1.0e-3 / -7.1e-4, wave speed +2.4e-3. What is left is the slow tail of
// the relaxation (the last fraction of a m/s of slip, Stokes-regime drag)
// and the entropy layer's gradient, not the resolution (600 and 2400 cells
// give the same figures to 2e-5). Asserted: 0.5% on
// p, rho_g, T_g, T_p, alpha and 0.5% of U on u, 2% on W. That separates
// the solver from plausible errors: the frozen (no-relaxation) reflected
// state has p = 142 kPa against the equilibrium 172 kPa, and the
// equilibrium T exceeds T1 by 55 K, so losing ~10% of the drag work or the
// grains' heat capacity moves T by >1%. The wave speed is measured from the
// motion of the p = (p1 + p2)/2 point between 1.0 and 1.5 ms.
TEST(MultiphaseDustyShockRelaxation, PistonDrivenShockReachesEquilibriumState) {
  const double p1 = 67000.0, T1 = 295.0, gamma = 1.4, R = gs::gas::kUniversalGasConstant / 0.0289647;
  const double a1 = std::sqrt(gamma * R * T1), M = 1.4;
  const double U = 2.0 * a1 / (gamma + 1.0) * (M - 1.0 / M);
  const std::vector<gs::testing::DustyBin> bins = {{2.6e-4, 1300.0, 1000.0, 5e-6}, {1.3e-4, 2500.0, 800.0, 3e-6}};
  const auto eq = gs::testing::dusty_equilibrium(p1, T1, U, R, gamma, bins);
  ASSERT_TRUE(eq.bracketed) << "no bracket for the equilibrium wave speed";
  std::string bin_decl, bin_state;
  for (size_t l = 0; l < bins.size(); ++l) {
    char b[200];
    std::snprintf(b, sizeof b, "    - {diameter: %.6e, density: %.1f, cv: %.1f}\n", bins[l].diameter, bins[l].density,
                  bins[l].cv);
    bin_decl += b;
    std::snprintf(b, sizeof b, "%s{alpha: %.6e, u: %.10f}", l ? ", " : "", bins[l].alpha, -U);
    bin_state += b;
  }
  char state[600];
  std::snprintf(state, sizeof state, "{T: %.1f, p: %.1f, u: %.10f, bins: [%s]}", T1, p1, -U, bin_state.c_str());
  const std::string deck = std::string("problem: {t_end: 1.5e-3}\n") +
                           "mesh: {dim: 1, cells: [1200], block_cells: [100], lower: [0.0], upper: [0.6]}\n"
                           "boundary: {x_lower: reflecting, x_upper: inflow, x_upper_inflow: " + state + "}\n" +
                           "gas: {gamma: 1.4, molecular_weight: 0.0289647}\n"
                           "granular:\n  bins:\n" + bin_decl + "initial:\n  state: " + state + "\n";
  auto sim = gs::testing::make_simulation(deck);
  const double p_mid = 0.5 * (p1 + eq.p);
  gs::testing::run_to(sim, 1.0e-3);
  const double x_a = front_position(gs::take_snapshot(sim), "gas.p", p_mid);
  gs::testing::run_to(sim, 1.5e-3);
  const auto s = gs::take_snapshot(sim);
  const double x_b = front_position(s, "gas.p", p_mid);
  const double W_run = (x_b - x_a) / 0.5e-3;
  const double x0 = 0.06, x1 = 0.16;
  const double p = gs::testing::window_mean(s, "gas.p", x0, x1), rho = gs::testing::window_mean(s, "gas.rho", x0, x1),
               T = gs::testing::window_mean(s, "gas.T", x0, x1), u = gs::testing::window_mean(s, "gas.u", x0, x1);
  std::printf("dusty shock, U = %.3f m/s: equilibrium W = %.3f m/s, p2 = %.1f Pa, rho2 = %.5f kg/m^3, T2 = %.3f K\n", U,
              eq.W, eq.p, eq.rho, eq.T);
  std::printf("  run (plateau [%.2f, %.2f] m at t = %.2e s): p %.1f (%+.2e) rho %.5f (%+.2e) T_g %.3f (%+.2e) "
              "u_g/U %+.2e; wave speed %.2f m/s (%+.2e; p = (p1+p2)/2 at x = %.3f m)\n",
              x0, x1, sim.time(), p, p / eq.p - 1, rho, rho / eq.rho - 1, T, T / eq.T - 1, u / U, W_run,
              W_run / eq.W - 1, x_b);
  EXPECT_LT(std::fabs(p / eq.p - 1), 0.005);
  EXPECT_LT(std::fabs(rho / eq.rho - 1), 0.005);
  EXPECT_LT(std::fabs(T / eq.T - 1), 0.005);
  EXPECT_LT(std::fabs(u / U), 0.005);
  EXPECT_LT(std::fabs(W_run / eq.W - 1), 0.02);
  for (size_t l = 0; l < bins.size(); ++l) {
    const std::string b = bin_name(static_cast<int>(l));
    const double a = gs::testing::window_mean(s, b + ".alpha", x0, x1), ub = gs::testing::window_mean(s, b + ".u", x0, x1),
                 Tb = gs::testing::window_mean(s, b + ".T", x0, x1);
    std::printf("  %s: alpha %.5e (eq %.5e, %+.2e) u/U %+.2e T %.3f (%+.2e)\n", b.c_str(), a, eq.alpha[l],
                a / eq.alpha[l] - 1, ub / U, Tb, Tb / eq.T - 1);
    EXPECT_LT(std::fabs(a / eq.alpha[l] - 1), 0.005) << b;
    EXPECT_LT(std::fabs(ub / U), 0.005) << b;
    EXPECT_LT(std::fabs(Tb / eq.T - 1), 0.005) << b;
  }
}

// ---------------------------------------------------------------------------
// 4. Granular Riemann problem: a frictional compaction shock.
// ---------------------------------------------------------------------------

namespace {

// x where field first drops below `level` scanning from x_lower (linear
// interpolation between the two cells): the front of a compacted region.
double crossing_from_left(const gs::Snapshot& s, const std::string& name, double level) {
  const auto& v = field_values(s, name);
  std::vector<std::pair<double, double>> xv;
  for (size_t o = 0; o < v.size(); ++o) xv.push_back({gs::testing::snapshot_center(s, o, 0), v[o]});
  std::sort(xv.begin(), xv.end());
  for (size_t i = 1; i < xv.size(); ++i)
    if (xv[i - 1].second >= level && xv[i].second < level)
      return xv[i - 1].first +
             (xv[i].first - xv[i - 1].first) * (xv[i - 1].second - level) / (xv[i - 1].second - xv[i].second);
  return std::nan("");
}

// The compaction-shock run and what is measured from it.
struct GranularShockResult {
  double alpha2, pf, pf_mean, u2, noise, theta_max, xa, xb, S, S_mom, S_mass;
};

GranularShockResult granular_shock_run(const std::vector<std::string>& overrides) {
  const double V = 0.5, alpha1 = 0.5, rho_s = 2500.0;
  const std::string deck =
      "problem: {t_end: 2.0e-2}\n"
      "mesh: {dim: 1, cells: [1000], block_cells: [100], lower: [0.0], upper: [0.1]}\n"
      "boundary: {x_lower: reflecting, x_upper: outflow}\n"
      "gas: {molecular_weight: 100.0}\n"
      "granular:\n"
      "  bins:\n"
      "    - {diameter: 1.0e-4, density: 2500.0}\n"
      "  terms: {drag: false, bin_drag: false, heat_transfer: false, pte: false}\n"
      "initial:\n"
      "  state: {T: 300.0, p: 1.0, u: -0.5, bins: [{alpha: 0.5, u: -0.5}]}\n";
  auto sim = gs::testing::make_simulation(deck, overrides);
  const auto& cfg = sim.config().granular;
  const gs::granular::FrictionParams fp = cfg.friction;
  const double alpha_max = cfg.alpha_max_single;  // one bin: Yu-Standish gives the single-size limit
  GranularShockResult r{};
  auto watch = [&](gs::Simulation& s) {
    if (s.step() % 50) return;
    const auto snap = gs::take_snapshot(s);  // named: field_values() returns a reference into it
    for (double t : field_values(snap, "bin1.theta")) r.theta_max = std::max(r.theta_max, t);
  };
  gs::testing::run_to(sim, 1.0e-2, watch);
  const auto s1 = gs::take_snapshot(sim);
  gs::testing::run_to(sim, 2.0e-2, watch);
  const auto s2 = gs::take_snapshot(sim);
  // alpha_s2 from the middle of the compacted region (away from the wall
  // cell and the shock), at the later time.
  const double x_guess = crossing_from_left(s2, "bin1.alpha", 0.55);
  const double w0 = 0.2 * x_guess, w1 = 0.8 * x_guess;
  r.alpha2 = gs::testing::window_mean(s2, "bin1.alpha", w0, w1);
  r.pf_mean = gs::testing::window_mean(s2, "bin1.p_fric", w0, w1);
  r.u2 = gs::testing::window_mean(s2, "bin1.u", w0, w1);
  const auto& a = field_values(s2, "bin1.alpha");
  for (size_t o = 0; o < a.size(); ++o) {
    const double x = gs::testing::snapshot_center(s2, o, 0);
    if (x >= w0 && x <= w1) r.noise = std::max(r.noise, std::fabs(a[o] - r.alpha2));
  }
  const double level = 0.5 * (alpha1 + r.alpha2);
  r.xa = crossing_from_left(s1, "bin1.alpha", level);
  r.xb = crossing_from_left(s2, "bin1.alpha", level);
  r.S = (r.xb - r.xa) / 1.0e-2 + V;  // in the frame of the bed ahead
  r.pf = gs::granular::friction_pressure(r.alpha2, r.alpha2, alpha_max, fp);
  r.S_mom = std::sqrt(r.alpha2 / (r.alpha2 - alpha1) * r.pf / (alpha1 * rho_s));
  r.S_mass = V * r.alpha2 / (r.alpha2 - alpha1);
  std::printf("granular shock (%s): alpha_s2 = %.5f, p_fric(alpha_s2) = %.1f Pa (run's mean p_fric %.1f Pa), "
              "post-shock u %+.2e m/s, max |alpha - alpha_s2| %.1e, max Theta %.1e\n",
              overrides.empty() ? "defaults" : overrides[0].c_str(), r.alpha2, r.pf, r.pf_mean, r.u2, r.noise,
              r.theta_max);
  std::printf("  shock at %.5f m (10 ms), %.5f m (20 ms): S = %.4f m/s relative to the bed ahead; RH momentum %.4f "
              "(%+.2e), RH mass %.4f (%+.2e)\n",
              r.xa, r.xb, r.S, r.S_mom, r.S / r.S_mom - 1, r.S_mass, r.S / r.S_mass - 1);
  return r;
}

}  // namespace

// A bed of one bin (100 um, 2500 kg/m^3) at alpha_s1 = 0.5 moving at V =
// 0.5 m/s into a reflecting wall, i.e. (Galilean) a piston driven at V into
// a bed at rest: a compaction shock runs off the wall and leaves the bed at
// rest at alpha_s2 ~ 0.6 < alpha_max = 0.65, where the stress is purely
// frictional: Theta = 0 (terms.pte false, the zero-granular-temperature
// model) and p_fric(alpha_s1 = 0.5) = 0. The gas is nearly absent: 1 Pa of
// a heavy gas (100 kg/mol, ~0.04 kg/m^3; its sound speed 5.9 m/s keeps the
// gas from setting the time step) and no drag or heat exchange; the gas
// pressure (~1.2 Pa) and its gradient are ~1e-3 of the 1.9 kPa friction.
// Rankine-Hugoniot across the shock (speed S relative to the bed ahead,
// text eq. 33-34; PHYSICS.md's friction law 3.22, one bin: p_fric =
// Fr (a - a_c)^2 / max(a_max - a, delta)^5 a):
//   mass      S = V alpha_s2 / (alpha_s2 - alpha_s1)
//   momentum  S = sqrt(alpha_s2/(alpha_s2 - alpha_s1) p_fric(alpha_s2)/(alpha_s1 rho_s))
// S is measured from the run (the alpha = (alpha_s1 + alpha_s2)/2 point at
// 10 and 20 ms, plus V for the bed's frame), alpha_s2 as the mean over the
// middle of the compacted region. The momentum relation is stiff in alpha_s2
// (d ln S / d alpha_s2 ~ 57: p_fric grows like (a_max - a)^-5), so it pins
// alpha_s2 to ~2e-4.
// Measured at 0.1 mm cells, CFL 0.5: alpha_s2 = 0.59982, S = 3.0051 m/s,
// mismatch +2.0e-4 (momentum) and +1.8e-4 (mass), plateau quiet (|alpha -
// alpha_s2| < 1e-5); the same at CFL 0.8. Asserted: 1% on both, quiet
// plateau (< 1e-4), at both CFL.
// Found by this test at CFL 0.8: with the time step from |u| + c alone, the
// bed behind the compaction shock kept a grid-scale oscillation, |alpha -
// alpha_s2| up to 2.2e-3 (p_fric 1.6 .. 2.2 kPa around 1.88 kPa, u +-0.07
// m/s, momentum mismatch 1.1%) that did not decay; 6e-6 at CFL <= 0.6, 2e-5
// with F off. Cause: the dense-packing dissipation F adds lambda (arL -
// arR)/2 to the mass flux, lambda = c (1 + |M|(1 - G/2)) alpha_M/alpha_max,
// on top of AUSM+-up's own dissipation, so the explicit step was over its
// diffusion limit. Fixed by counting lambda in the signal rate (|u| + c +
// lambda, numerics/cfl.hpp; with max(c, lambda) instead of the sum the
// oscillation stays at 2.3e-3): now 2.9e-6 at CFL 0.8.
TEST(MultiphaseGranularRiemann, FrictionalCompactionShockSpeedMatchesRankineHugoniot) {
  for (const double cfl : {0.5, 0.8}) {
    const auto r = granular_shock_run({"numerics.cfl=" + std::to_string(cfl)});
    const double tol = 0.01;
    EXPECT_EQ(r.theta_max, 0.0);
    EXPECT_GT(r.alpha2, 0.55);
    EXPECT_LT(r.alpha2, 0.65);
    EXPECT_LT(std::fabs(r.u2), 0.01);  // the compacted bed is at rest (V = 0.5 m/s)
    EXPECT_LT(std::fabs(r.S / r.S_mom - 1), tol) << "CFL " << cfl;
    EXPECT_LT(std::fabs(r.S / r.S_mass - 1), tol) << "CFL " << cfl;
    EXPECT_LT(r.noise, 1e-4) << "CFL " << cfl;
  }
}


// ---------------------------------------------------------------------------
// 5. Admissibility under stress: absent bins, Theta = 0, near-packed beds.
// ---------------------------------------------------------------------------

namespace {

// Worst values seen over all interior cells and all steps.
struct Admissibility {
  long bad_cells = 0;            // any non-finite U, W or C, or a violated bound
  double min_alpha = 1e300, min_rho = 1e300, min_p = 1e300, min_theta = 1e300, min_T = 1e300;
  double max_alpha_ratio = 0;    // max alpha_t / alpha_max(cell)
  double max_alpha_total = 0;
  long steps = 0;
  std::string first_bad;
};

void check_admissible(gs::Simulation& sim, Admissibility& a) {
  sim.update_primitives();
  const auto& g = sim.grid();
  const auto& v = sim.layout();
  const auto U = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.fields().U);
  const auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.fields().W);
  const auto C = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.fields().C);
  const auto& eos = sim.config().eos;
  ++a.steps;
  for (int b = 0; b < g.num_blocks(); ++b)
    for (int k = g.ghosts(2); k < g.ghosts(2) + g.cells[2]; ++k)
      for (int j = g.ghosts(1); j < g.ghosts(1) + g.cells[1]; ++j)
        for (int i = g.ghosts(0); i < g.ghosts(0) + g.cells[0]; ++i) {
          bool ok = true;
          for (int c = 0; c < v.num_conserved(); ++c) ok = ok && std::isfinite(U(b, c, k, j, i));
          for (int c = 0; c < v.num_primitive(); ++c) ok = ok && std::isfinite(W(b, c, k, j, i));
          for (int c = 0; c < v.num_closures(); ++c) ok = ok && std::isfinite(C(b, c, k, j, i));
          const double rho = W(b, v.prim_density(), k, j, i), p = W(b, v.prim_pressure(), k, j, i);
          const double T = eos.temperature(rho, p);
          ok = ok && rho > 0 && p > 0 && T > 0;
          a.min_rho = std::min(a.min_rho, rho);
          a.min_p = std::min(a.min_p, p);
          a.min_T = std::min(a.min_T, T);
          double at = 0;
          for (int l = 0; l < v.nbins; ++l) {
            const double al = W(b, v.prim_alpha(l), k, j, i), th = W(b, v.prim_theta(l), k, j, i);
            const double Tl = W(b, v.prim_temperature(l), k, j, i);
            // PTE and internal energy as stored (W floors Theta at 0: look at U).
            const double pte = U(b, v.bin_pte(l), k, j, i), ein = U(b, v.bin_internal(l), k, j, i);
            ok = ok && al >= 0 && th >= 0 && Tl > 0 && pte >= 0 && ein >= 0 &&
                 C(b, v.closure_solids_pressure(l), k, j, i) >= 0 && C(b, v.closure_friction_pressure(l), k, j, i) >= 0;
            a.min_alpha = std::min(a.min_alpha, al);
            a.min_theta = std::min(a.min_theta, U(b, v.bin_density(l), k, j, i) > 0 ? pte : 0.0);
            at += al;
          }
          const double amax = C(b, v.closure_alpha_max(), k, j, i);
          ok = ok && at < amax;
          a.max_alpha_total = std::max(a.max_alpha_total, at);
          a.max_alpha_ratio = std::max(a.max_alpha_ratio, at / amax);
          if (!ok) {
            if (a.bad_cells == 0) {
              char m[300];
              std::snprintf(m, sizeof m, "step %ld block %d cell (%d,%d,%d): rho %.3e p %.3e alpha_t %.5f alpha_max %.5f",
                            sim.step(), b, i, j, k, rho, p, at, amax);
              a.first_bad = m;
            }
            ++a.bad_cells;
          }
        }
}

void run_admissibility(const char* label, const std::string& deck, const std::vector<std::string>& overrides,
                       double t_end, int max_steps, double min_alpha_ratio) {
  auto sim = gs::testing::make_simulation(deck, overrides);
  Admissibility a;
  check_admissible(sim, a);
  bool threw = false;
  try {
    while (sim.time() < t_end && sim.step() < max_steps) {
      sim.advance_with_retry(std::min(sim.stable_dt(), t_end - sim.time()));
      check_admissible(sim, a);
      if (a.bad_cells) break;
    }
  } catch (const std::exception& e) {
    threw = true;
    ADD_FAILURE() << label << ": the run stopped: " << e.what();
  }
  std::printf("stress %s: %ld steps to t = %.3e s: bad cells %ld, min alpha %.2e, min rho_g %.3e, min p %.3e, min "
              "T_g %.1f, min alpha rho E_pte %.2e, max alpha_t %.5f (max alpha_t/alpha_max %.5f)\n",
              label, a.steps - 1, sim.time(), a.bad_cells, a.min_alpha, a.min_rho, a.min_p, a.min_T, a.min_theta,
              a.max_alpha_total, a.max_alpha_ratio);
  EXPECT_FALSE(threw);
  EXPECT_EQ(a.bad_cells, 0) << label << ": first at " << a.first_bad;
  EXPECT_GE(sim.time(), t_end * (1 - 1e-12)) << label;
  // The stress really happened: the bed was pushed close to packing.
  EXPECT_GT(a.max_alpha_ratio, min_alpha_ratio) << label;
}

}  // namespace

// Every cell at every step must stay admissible: all of U, W and the
// closures finite, gas rho, p, T > 0, every bin alpha >= 0, Theta >= 0 (and
// the stored PTE and internal energy >= 0), bin T > 0, p_s, p_fric >= 0 and
// alpha_t < alpha_max of the cell (Yu-Standish). No tolerance: these are
// hard bounds (the PTE >= 0 check is on the stored value after each step,
// which the source step floors; a negative one would be caught there).
// 1D: a 20 bar gas driver hits a bed at alpha = 0.6 (one bin, 100 um;
// alpha_max 0.65) with empty gas on the far side (bins absent, alpha = 0)
// and Theta = 0 in the bed initially; all sources on. The shock compacts
// the bed against... nothing: it is blown into the empty region, so it
// both compacts (alpha_t up to ~0.64) and disperses (alpha -> 0 at the
// cloud front).
TEST(MultiphaseNoNaNStress, DrivenDenseBedNextToEmptyRegion1D) {
  const std::string deck =
      "problem: {t_end: 4.0e-4}\n"
      "mesh: {dim: 1, cells: [400], block_cells: [100], lower: [0.0], upper: [0.4]}\n"
      "boundary: {x_lower: reflecting, x_upper: outflow}\n"
      "granular:\n"
      "  bins:\n"
      "    - {diameter: 1.0e-4, density: 2500.0}\n"
      "initial:\n"
      "  state: {T: 300.0, p: 1.0e5}\n"
      "  regions:\n"
      "    - {shape: box, lower: [0.0], upper: [0.1], state: {T: 600.0, p: 2.0e6}}\n"
      "    - {shape: box, lower: [0.1], upper: [0.15], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.6}]}}\n";
  run_admissibility("1D bed blown into empty gas, 20 bar", deck, {}, 4.0e-4, 20000, 0.95);
}

namespace {

// A bed at alpha = 0.6 (one bin, 100 um) blown by a gas driver across an
// empty gap onto a reflecting wall, where it is compacted to packing.
std::string wall_impact_deck(double p_driver) {
  char d[900];
  std::snprintf(d, sizeof d,
                "problem: {t_end: 3.0e-3}\n"
                "mesh: {dim: 1, cells: [300], block_cells: [100], lower: [0.0], upper: [0.3]}\n"
                "boundary: {x_lower: reflecting, x_upper: reflecting}\n"
                "granular:\n"
                "  bins:\n"
                "    - {diameter: 1.0e-4, density: 2500.0}\n"
                "initial:\n"
                "  state: {T: 300.0, p: 1.0e5}\n"
                "  regions:\n"
                "    - {shape: box, lower: [0.0], upper: [0.1], state: {T: 600.0, p: %.6e}}\n"
                "    - {shape: box, lower: [0.1], upper: [0.15], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.6}]}}\n",
                p_driver);
  return d;
}

}  // namespace

// The bed of the previous test, driven by 50 bar across a 15 cm gap onto a
// reflecting wall, where it is compacted, at CFL 0.4 (see BedBlownOntoWallDefaultNumerics
// below for CFL 0.8): with the text's Fr = 0.1 Pa it reaches alpha_t =
// 0.6457 (alpha_t/alpha_max 0.9934); with Fr = 1e-3 Pa, 0.6486 (0.9978),
// there with a small friction floor delta = 1e-5. (The gap alpha_max -
// alpha_t stays >= 1.4e-3, so neither floor is reached: the friction law
// acts unfloored.) Observation, not asserted: with Fr = 1e-5 Pa the impact
// drives alpha_t to exactly alpha_max with delta = 1e-3 (the floored
// friction saturates at Fr (a - a_c)^2 / delta^5 a, so nothing then stops
// the compaction) and blows up with delta = 1e-5.
TEST(MultiphaseNoNaNStress, BedBlownOntoWall1D) {
  run_admissibility("wall impact 50 bar, CFL 0.4, Fr 0.1, delta 1e-3", wall_impact_deck(5.0e6), {"numerics.cfl=0.4"},
                    3.0e-3, 40000, 0.99);
  run_admissibility("wall impact 50 bar, CFL 0.4, Fr 1e-3, delta 1e-5", wall_impact_deck(5.0e6),
                    {"numerics.cfl=0.4", "granular.friction.coefficient=1.0e-3", "granular.friction.delta=1.0e-5"},
                    3.0e-3, 40000, 0.997);
}

// Found by this test and fixed by retrying a step that goes non-physical
// with a quarter of the step (Simulation::advance_with_retry) and the
// granular default CFL 0.5. Before, wall_impact_deck with the default
// numerics (MUSCL minmod, SSP-RK3, CFL 0.8) failed:
//  - 50 bar: the run dies when the bed reaches the wall, step 2271, t =
//    2.664 ms, cell x = 0.2975 m (alpha = 4.6e26, gas p < 0);
//  - 200 bar: it dies at step 6 (t = 8.4e-6 s) in the bed's third cell
//    (x = 0.1025 m; alpha = 8.7e5) as the driver's shock compacts the bed's
//    face: alpha 0.600 -> 0.636 in 5 steps, p_fric 1.9 kPa -> 2 MPa.
// Both survive with first-order reconstruction at CFL 0.8 and at CFL 0.1;
// 50 bar survives at CFL 0.4, 200 bar does not (it dies at the wall, t =
// 1.306 ms). F off or PTE off do not help. Probable cause: the time step is
// set from the state at the start of the step, while near packing the
// compaction speed c_fric ~ sqrt(5 p_fric/((a_max - a) rho)) grows ~100x
// within one step (alpha 0.636 -> 0.645: c 540 -> 1.3e4 m/s); the explicit
// RK stages then overshoot alpha_max (the face states of MUSCL extrapolate
// alpha further towards it). Candidate fixes: limit dt so that no cell's
// alpha_t can close more than a fraction of its gap to alpha_max in one
// step (e.g. dt <= 0.2 (alpha_max - alpha_t) / (alpha_t |div u_s|)), or
// retry a step with dt/2 when a stage is non-physical, and/or fall back to
// first order in cells within delta of alpha_max.
TEST(MultiphaseNoNaNStress, BedBlownOntoWallDefaultNumerics) {
  run_admissibility("wall impact 50 bar, defaults", wall_impact_deck(5.0e6), {}, 3.0e-3, 40000, 0.99);
  run_admissibility("wall impact 200 bar, defaults", wall_impact_deck(2.0e7), {}, 3.0e-3, 40000, 0.99);
}

// 2D: two bins (50 and 300 um; Yu-Standish alpha_max ~0.7 for the mix)
// in a disc at alpha_t = 0.62 (Theta = 0), a second disc of one bin only,
// driven by a 50 bar box and surrounded by empty gas; reflecting walls.
TEST(MultiphaseNoNaNStress, DrivenPolydisperseDiscs2D) {
  const std::string deck =
      "problem: {t_end: 1.0e-4}\n"
      "mesh: {dim: 2, cells: [48, 48], block_cells: [24, 16], lower: [0.0, 0.0], upper: [0.1, 0.1]}\n"
      "boundary: {x_lower: reflecting, x_upper: reflecting, y_lower: reflecting, y_upper: outflow}\n"
      "granular:\n"
      "  bins:\n"
      "    - {diameter: 5.0e-5, density: 2500.0}\n"
      "    - {diameter: 3.0e-4, density: 1500.0, restitution: 0.7}\n"
      "initial:\n"
      "  state: {T: 300.0, p: 1.0e5}\n"
      "  regions:\n"
      "    - {shape: box, lower: [0.0, 0.0], upper: [0.03, 0.1], state: {T: 800.0, p: 5.0e6}}\n"
      "    - {shape: sphere, center: [0.05, 0.05], radius: 0.015, state: {T: 300.0, p: 1.0e5,"
      " bins: [{alpha: 0.2}, {alpha: 0.42}]}}\n"
      "    - {shape: sphere, center: [0.07, 0.08], radius: 0.01, state: {T: 300.0, p: 1.0e5,"
      " bins: [{alpha: 0.0}, {alpha: 0.6}]}}\n";
  run_admissibility("2D discs", deck, {}, 1.0e-4, 20000, 0.9);
}

// ---------------------------------------------------------------------------
// 6. Grid convergence on a smooth two-phase problem.
// ---------------------------------------------------------------------------

namespace {

// Volume-fraction and gas-density waves carried by a uniform velocity: gas
// p = 1e5 Pa and every velocity uniform (u = 100 m/s, and v = 100 m/s in
// 2D), Theta = 0, T uniform, sources off. By the pressure-equilibrium
// property this translates exactly: alpha_l(x - u t), rho_g(x - u t).
// Two bins with waves of different phase; regions cannot paint them, so U
// is set directly.
struct SmoothWave {
  double a0[2] = {0.2, 0.1}, da[2] = {0.05, 0.04}, ph[2] = {0.0, 1.3};
  double rho_amp = 0.1, rho_ph = 0.6;
  double alpha(int l, double s) const { return a0[l] + da[l] * std::sin(2 * kPi * s + ph[l]); }
  double rho(double rho0, double s) const { return rho0 * (1.0 + rho_amp * std::sin(2 * kPi * s + rho_ph)); }
};

struct SmoothErrors {
  double alpha1, alpha2, rho;
};

SmoothErrors smooth_wave_errors(int n, const std::string& limiter, int dim, double t_end) {
  const std::string cells = dim == 2 ? "[" + std::to_string(n) + ", " + std::to_string(n) + "]" : "[" + std::to_string(n) + "]";
  const std::string blocks = dim == 2 ? "[" + std::to_string(n / 2) + ", " + std::to_string(n / 2) + "]"
                                      : "[" + std::to_string(n / 2) + "]";
  const double u = 100.0, v = dim == 2 ? 100.0 : 0.0, p = 1e5, T = 300.0;
  const std::string deck =
      "problem: {t_end: 1.0}\n"
      "mesh: {dim: " + std::to_string(dim) + ", cells: " + cells + ", block_cells: " + blocks +
      ", lower: " + (dim == 2 ? "[0, 0]" : "[0]") + ", upper: " + (dim == 2 ? "[1, 1]" : "[1]") + "}\n" +
      "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n"
      "granular:\n"
      "  bins:\n"
      "    - {diameter: 5.0e-5, density: 2500.0, cv: 800.0}\n"
      "    - {diameter: 2.0e-4, density: 1000.0, cv: 1500.0}\n"
      "  terms: {drag: false, bin_drag: false, heat_transfer: false, pte: false}\n"
      "numerics: {limiter: " + limiter + "}\n"
      "initial: {state: {T: 300.0, p: 1.0e5}}\n";
  auto sim = gs::testing::make_simulation(deck);
  const SmoothWave w;
  const auto& eos = sim.config().eos;
  const double rho0 = eos.density(p, T);
  auto phase = [&](double x, double y) { return x + (dim == 2 ? y : 0.0); };
  gs::testing::paint_state(sim, [&](double x, double y, double) {
    const double s = phase(x, y);
    gs::MixturePrimitive st;
    st.gas.rho = w.rho(rho0, s);
    st.gas.u[0] = u;
    st.gas.u[1] = v;
    st.gas.p = p;
    for (int l = 0; l < 2; ++l) {
      st.bin[l].alpha = w.alpha(l, s);
      st.bin[l].u[0] = u;
      st.bin[l].u[1] = v;
      st.bin[l].T = T;
    }
    return st;
  });
  gs::testing::run_to(sim, t_end);
  const auto snap = gs::take_snapshot(sim);
  auto shifted = [&](double x, double y) { return phase(x - u * t_end, y - v * t_end); };
  SmoothErrors e;
  e.alpha1 = gs::testing::l1_error(snap, "bin1.alpha", [&](double x, double y, double) { return w.alpha(0, shifted(x, y)); });
  e.alpha2 = gs::testing::l1_error(snap, "bin2.alpha", [&](double x, double y, double) { return w.alpha(1, shifted(x, y)); });
  e.rho = gs::testing::l1_error(snap, "gas.rho", [&](double x, double y, double) { return w.rho(rho0, shifted(x, y)); });
  return e;
}

double observed_order(double coarse, double fine) { return std::log2(coarse / fine); }

}  // namespace

// Exact solution known (translation). With the unlimited kappa = 1/3 MUSCL
// slope (limiter none) and SSP-RK3 the scheme is third order where the
// reconstructed primitive is a conserved variable over a constant: alpha_l =
// (alpha rho)_l / rho_l. Measured, 1D, one period (t = 10 ms at 100 m/s), N
// = 32, 64, 128: L1(alpha) orders 2.99, 3.00 (both bins). The gas density is
// asymptotically second order (orders 2.71, 2.23 here; 2.06 and 2.02 on N =
// 256, 512): the primitive rho_g = <alpha_g rho_g>/<alpha_g> of cell averages
// differs from <rho_g> by O(dx^2) (dx^2/12 alpha_g' rho_g' / alpha_g), and
// MUSCL treats it as the cell average; inherent to MUSCL on primitives of a
// product, not a defect (the gas-only entropy wave, where rho is conserved
// directly, is third order). Minmod clips the extrema: orders 2.16, 2.33 on
// this wave. Asserted: alpha >= 2.5 and rho_g >= 1.9 for limiter none on
// both pairs, > 1.3 for minmod on the finest pair; 2D (diagonal, half a
// period, N = 16, 32, 64; measured alpha 2.97, 3.00, rho_g 2.93, 2.71): the
// same bounds.
TEST(MultiphaseSmoothConvergence, AdvectedVolumeFractionWave1D) {
  for (const char* lim : {"none", "minmod"}) {
    const int n[3] = {32, 64, 128};
    SmoothErrors e[3];
    for (int r = 0; r < 3; ++r) e[r] = smooth_wave_errors(n[r], lim, 1, 0.01);
    std::printf("smooth alpha wave 1D, limiter %s: L1(alpha1) %.3e %.3e %.3e, orders %.2f %.2f; L1(alpha2) orders "
                "%.2f %.2f; L1(rho_g) %.3e %.3e %.3e, orders %.2f %.2f\n",
                lim, e[0].alpha1, e[1].alpha1, e[2].alpha1, observed_order(e[0].alpha1, e[1].alpha1),
                observed_order(e[1].alpha1, e[2].alpha1), observed_order(e[0].alpha2, e[1].alpha2),
                observed_order(e[1].alpha2, e[2].alpha2), e[0].rho, e[1].rho, e[2].rho,
                observed_order(e[0].rho, e[1].rho), observed_order(e[1].rho, e[2].rho));
    const bool unlimited = std::string(lim) == "none";
    const double need_alpha = unlimited ? 2.5 : 1.3, need_rho = unlimited ? 1.9 : 1.3;
    for (int r = unlimited ? 0 : 1; r < 2; ++r) {
      EXPECT_GE(observed_order(e[r].alpha1, e[r + 1].alpha1), need_alpha) << lim;
      EXPECT_GE(observed_order(e[r].alpha2, e[r + 1].alpha2), need_alpha) << lim;
      EXPECT_GE(observed_order(e[r].rho, e[r + 1].rho), need_rho) << lim;
    }
  }
}

TEST(MultiphaseSmoothConvergence, AdvectedVolumeFractionWave2DUnlimited) {
  const int n[3] = {16, 32, 64};
  SmoothErrors e[3];
  for (int r = 0; r < 3; ++r) e[r] = smooth_wave_errors(n[r], "none", 2, 0.005);
  std::printf("smooth alpha wave 2D, limiter none: L1(alpha1) %.3e %.3e %.3e, orders %.2f %.2f; L1(rho_g) orders "
              "%.2f %.2f\n",
              e[0].alpha1, e[1].alpha1, e[2].alpha1, observed_order(e[0].alpha1, e[1].alpha1),
              observed_order(e[1].alpha1, e[2].alpha1), observed_order(e[0].rho, e[1].rho),
              observed_order(e[1].rho, e[2].rho));
  for (int r = 0; r < 2; ++r) {
    EXPECT_GE(observed_order(e[r].alpha1, e[r + 1].alpha1), 2.5);
    EXPECT_GE(observed_order(e[r].alpha2, e[r + 1].alpha2), 2.5);
    EXPECT_GE(observed_order(e[r].rho, e[r + 1].rho), 1.9);
  }
}
