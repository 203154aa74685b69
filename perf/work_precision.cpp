// Error against wall time over resolutions and scheme options, for four
// problems with an independent reference:
//   sod     1D Sod tube at t = 0.2; L1 of rho against the exact Riemann
//           solution (cell averages of 8 samples);
//   vortex  2D isentropic vortex (beta 5, free stream (1, 1, 1, 1), periodic
//           [-5, 5]^2) at t = 2; L1 of rho against the exact advected vortex
//           (3x3 Gauss cell averages, as the initial state);
//   dusty   the piston-driven dusty shock of the verification test at 1.5 ms;
//           largest relative deviation of the plateau's p and T_g from the
//           equilibrium state of the conservation laws;
//   dense   the HO16 dense tube (inputs/dense_tube_ho16.yaml) at 100 us; L1
//           of the bed's alpha against a run 4x finer than the finest.
// Prints CSV rows: problem,limiter,integrator,cfl,cells,steps,seconds,error.
// usage: work_precision [sod|vortex|dusty|dense|all] [--quick]
//   --quick: the two coarsest resolutions only (a check that it runs)
#include <Kokkos_Core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/dusty_equilibrium.hpp"
#include "tests/support/exact_riemann.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

struct Scheme {
  const char* limiter;
  const char* integrator;
  double cfl;
};

struct Result {
  long steps;
  double seconds;
};

std::vector<std::string> scheme_overrides(const Scheme& s) {
  return {std::string("numerics.limiter=") + s.limiter, std::string("numerics.integrator=") + s.integrator,
          "numerics.cfl=" + std::to_string(s.cfl)};
}

// Runs to t_end, timing the steps only (not the set-up or the error).
Result run_timed(gs::Simulation& sim, double t_end) {
  const auto t0 = std::chrono::steady_clock::now();
  gs::testing::run_to(sim, t_end);
  Kokkos::fence();
  return {sim.step(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

void print_row(const char* problem, const Scheme& s, long cells, const Result& r, double error) {
  std::printf("%s,%s,%s,%.2f,%ld,%ld,%.6f,%.6e\n", problem, s.limiter, s.integrator, s.cfl, cells, r.steps, r.seconds,
              error);
  std::fflush(stdout);
}

// --- Sod -------------------------------------------------------------------

void sod(const std::vector<Scheme>& schemes, const std::vector<int>& cells) {
  const gs::testing::PrimState L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
  for (const Scheme& s : schemes)
    for (int n : cells) {
      const std::string deck =
          "problem: {t_end: 0.2}\nmesh: {dim: 1, cells: [" + std::to_string(n) +
          "], lower: [0.0], upper: [1.0]}\nboundary: {x_lower: outflow, x_upper: outflow}\n"
          "gas: {gamma: 1.4}\ninitial:\n  state: {rho: 0.125, p: 0.1}\n  regions:\n"
          "    - {shape: box, lower: [0.0], upper: [0.5], state: {rho: 1.0, p: 1.0}}\n";
      auto sim = gs::testing::make_simulation(deck, scheme_overrides(s));
      const Result r = run_timed(sim, 0.2);
      const auto snap = gs::take_snapshot(sim);
      const double dx = 1.0 / n;
      const double error = gs::testing::l1_error(snap, "gas.rho", [&](double x, double, double) {
        double mean = 0;
        for (int q = 0; q < 8; ++q) {
          const double xq = x - 0.5 * dx + (q + 0.5) * dx / 8;
          mean += gs::testing::exact_riemann_sample(L, R, 1.4, (xq - 0.5) / 0.2).rho / 8;
        }
        return mean;
      });
      print_row("sod", s, n, r, error);
    }
}

// --- Isentropic vortex ------------------------------------------------------

constexpr double kVortexBeta = 5.0, kVortexGamma = 1.4, kVortexHalfWidth = 5.0;

// Conserved state (rho, rho u, rho v, E) of the vortex centred at (xc, yc)
// at (x, y), with the periodic image nearest to the point.
void vortex_conserved(double x, double y, double xc, double yc, double U[4]) {
  const double L = 2 * kVortexHalfWidth;
  double dx = x - xc, dy = y - yc;
  dx -= L * std::round(dx / L);
  dy -= L * std::round(dy / L);
  const double r2 = dx * dx + dy * dy, g = kVortexGamma, pi = M_PI;
  const double du = -kVortexBeta / (2 * pi) * std::exp(0.5 * (1 - r2)) * dy;
  const double dv = kVortexBeta / (2 * pi) * std::exp(0.5 * (1 - r2)) * dx;
  const double T = 1 - (g - 1) * kVortexBeta * kVortexBeta / (8 * g * pi * pi) * std::exp(1 - r2);
  const double rho = std::pow(T, 1 / (g - 1)), p = rho * T, u = 1 + du, v = 1 + dv;
  U[0] = rho;
  U[1] = rho * u;
  U[2] = rho * v;
  U[3] = p / (g - 1) + 0.5 * rho * (u * u + v * v);
}

// 3x3 Gauss-Legendre mean over the cell of centre (x, y), sides h.
void vortex_cell_mean(double x, double y, double h, double xc, double yc, double U[4]) {
  const double node[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  for (int c = 0; c < 4; ++c) U[c] = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double q[4];
      vortex_conserved(x + 0.5 * h * node[a], y + 0.5 * h * node[b], xc, yc, q);
      for (int c = 0; c < 4; ++c) U[c] += weight[a] * weight[b] * q[c];
    }
}

void vortex(const std::vector<Scheme>& schemes, const std::vector<int>& cells) {
  const double t_end = 2.0;
  for (const Scheme& s : schemes)
    for (int n : cells) {
      const std::string deck =
          "problem: {t_end: 2.0}\nmesh: {dim: 2, cells: [" + std::to_string(n) + ", " + std::to_string(n) +
          "], lower: [-5, -5], upper: [5, 5]}\n"
          "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n"
          "gas: {gamma: 1.4}\ninitial:\n  state: {rho: 1.0, p: 1.0, u: 1.0, v: 1.0}\n";
      auto sim = gs::testing::make_simulation(deck, scheme_overrides(s));
      // Paint the cell means of the vortex over the deck's uniform state.
      std::vector<double> U = sim.conserved_copy();
      const gs::BlockGrid& g = sim.grid();
      const size_t nx = g.extent(0), ny = g.extent(1), per_comp = nx * ny;
      const int nc = sim.layout().num_conserved();
      for (int b = 0; b < g.num_blocks(); ++b) {
        const gs::BlockBox& box = sim.mesh().stored_box(b);
        for (size_t j = g.ng; j < ny - g.ng; ++j)
          for (size_t i = g.ng; i < nx - g.ng; ++i) {
            double q[4];
            vortex_cell_mean(box.center(0, i, g.ng), box.center(1, j, g.ng), box.dx[0], 0.0, 0.0, q);
            for (int c = 0; c < 4; ++c) U[(static_cast<size_t>(b) * nc + c) * per_comp + j * nx + i] = q[c];
          }
      }
      sim.restore(U, 0.0, 0, 0.0, 0);
      const Result r = run_timed(sim, t_end);
      const auto snap = gs::take_snapshot(sim);
      const double h = 10.0 / n;
      const double error = gs::testing::l1_error(snap, "gas.rho", [&](double x, double y, double) {
        double q[4];
        vortex_cell_mean(x, y, h, t_end, t_end, q);
        return q[0];
      });
      print_row("vortex", s, static_cast<long>(n) * n, r, error);
    }
}

// --- Dusty shock ------------------------------------------------------------

void dusty(const std::vector<Scheme>& schemes, const std::vector<int>& cells) {
  const double p1 = 67000.0, T1 = 295.0, gamma = 1.4, R = gs::gas::kUniversalGasConstant / 0.0289647;
  const double a1 = std::sqrt(gamma * R * T1), M = 1.4, U = 2.0 * a1 / (gamma + 1.0) * (M - 1.0 / M);
  const std::vector<gs::testing::DustyBin> bins = {{2.6e-4, 1300.0, 1000.0, 5e-6}, {1.3e-4, 2500.0, 800.0, 3e-6}};
  const auto eq = gs::testing::dusty_equilibrium(p1, T1, U, R, gamma, bins);
  char state[600];
  std::snprintf(state, sizeof state, "{T: %.1f, p: %.1f, u: %.10f, bins: [{alpha: 2.6e-4, u: %.10f}, {alpha: 1.3e-4, u: %.10f}]}",
                T1, p1, -U, -U, -U);
  for (const Scheme& s : schemes)
    for (int n : cells) {
      const std::string deck =
          std::string("problem: {t_end: 1.5e-3}\nmesh: {dim: 1, cells: [") + std::to_string(n) +
          "], block_cells: [" + std::to_string(n / 12) + "], lower: [0.0], upper: [0.6]}\n"
          "boundary: {x_lower: reflecting, x_upper: inflow, x_upper_inflow: " + state + "}\n"
          "gas: {gamma: 1.4, molecular_weight: 0.0289647}\ngranular:\n  bins:\n"
          "    - {diameter: 5.0e-6, density: 1300.0, cv: 1000.0}\n    - {diameter: 3.0e-6, density: 2500.0, cv: 800.0}\n"
          "initial:\n  state: " + state + "\n";
      auto sim = gs::testing::make_simulation(deck, scheme_overrides(s));
      const Result r = run_timed(sim, 1.5e-3);
      const auto snap = gs::take_snapshot(sim);
      const double p = gs::testing::window_mean(snap, "gas.p", 0.06, 0.16), T = gs::testing::window_mean(snap, "gas.T", 0.06, 0.16);
      print_row("dusty", s, n, r, std::fmax(std::fabs(p / eq.p - 1), std::fabs(T / eq.T - 1)));
    }
}

// --- Dense tube ---------------------------------------------------------------

std::vector<double> dense_alpha(int n, const Scheme& s, Result& r, const std::string& deck_path) {
  std::vector<std::string> o = scheme_overrides(s);
  o.push_back("mesh.cells=[" + std::to_string(n) + "]");
  o.push_back("mesh.block_cells=[" + std::to_string(n / 12) + "]");
  gs::Deck deck = gs::Deck::load(deck_path, o);
  gs::Simulation sim(gs::make_run_config(deck));
  r = run_timed(sim, 1.0e-4);
  const auto snap = gs::take_snapshot(sim);
  const auto& v = gs::testing::field_values(snap, "bin1.alpha");
  std::vector<double> alpha(n);
  for (size_t o2 = 0; o2 < v.size(); ++o2)
    alpha[static_cast<size_t>(gs::testing::snapshot_center(snap, o2, 0) / (0.06 / n))] = v[o2];
  return alpha;
}

void dense(const std::vector<Scheme>& schemes, const std::vector<int>& cells, const std::string& deck_path) {
  const int n_ref = 4 * cells.back();
  Result rr;
  const std::vector<double> ref = dense_alpha(n_ref, Scheme{"minmod", "ssprk3", 0.5}, rr, deck_path);
  std::fprintf(stderr, "dense tube reference: %d cells, %ld steps, %.1f s\n", n_ref, rr.steps, rr.seconds);
  for (const Scheme& s : schemes)
    for (int n : cells) {
      Result r;
      const std::vector<double> alpha = dense_alpha(n, s, r, deck_path);
      const int m = n_ref / n;
      double error = 0;
      for (int i = 0; i < n; ++i) {
        double mean = 0;
        for (int q = 0; q < m; ++q) mean += ref[static_cast<size_t>(i) * m + q] / m;
        error += std::fabs(alpha[i] - mean) / n;
      }
      print_row("dense", s, n, r, error);
    }
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::initialize(argc, argv);
  {
    const std::string which = argc > 1 ? argv[1] : "all";
    if (which != "sod" && which != "vortex" && which != "dusty" && which != "dense" && which != "all") {
      std::fprintf(stderr, "work_precision: unknown problem '%s' (expected sod, vortex, dusty, dense or all)\n",
                   which.c_str());
      Kokkos::finalize();
      return 2;
    }
    bool quick = false;
    for (int a = 1; a < argc; ++a) quick = quick || std::string(argv[a]) == "--quick";
    auto first = [&](std::vector<int> v) {
      if (quick) v.resize(2);
      return v;
    };
    const std::string root = GRAINSHOCK_SOURCE_DIR;
    std::printf("problem,limiter,integrator,cfl,cells,steps,seconds,error\n");
    const std::vector<Scheme> gas_schemes = {{"minmod", "ssprk3", 0.8}, {"minmod", "ssprk3", 0.4},
                                             {"van_albada", "ssprk3", 0.8}, {"minmod", "rk4", 0.8},
                                             {"van_albada", "rk4", 0.8}};
    if (which == "sod" || which == "all") sod(gas_schemes, first({100, 200, 400, 800, 1600}));
    if (which == "vortex" || which == "all") {
      std::vector<Scheme> smooth = gas_schemes;
      smooth.push_back({"none", "ssprk3", 0.8});
      vortex(smooth, first({32, 64, 128, 256}));
    }
    const std::vector<Scheme> granular_schemes = {{"minmod", "ssprk3", 0.5}, {"minmod", "ssprk3", 0.25},
                                                  {"van_albada", "ssprk3", 0.5}, {"minmod", "rk4", 0.5}};
    if (which == "dusty" || which == "all") dusty(granular_schemes, first({300, 600, 1200}));
    if (which == "dense" || which == "all")
      dense(granular_schemes, first({96, 192, 384}), root + "/inputs/dense_tube_ho16.yaml");
  }
  Kokkos::finalize();
  return 0;
}
