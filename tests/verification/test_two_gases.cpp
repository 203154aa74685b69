// Several ideal gases in one run (gas.species): a helium | nitrogen
// interface carried at uniform p and u keeps p and u uniform (the
// quasi-conservative advection of 1/(gamma-1)), where the conservative
// formulation makes pressure oscillate; the He 10 atm | N2 1 atm Riemann
// problem against an exact two-gamma Riemann solver; species mass conserved
// and mass fractions in [0, 1].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tests/support/exact_riemann.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;
using gs::testing::PrimState;

namespace {

constexpr double kGammaN2 = 1.4, kGammaHe = 1.6667;
constexpr double kMolarN2 = 0.0280134, kMolarHe = 0.0040026;

std::string species_section(const std::string& interface) {
  return "gas:\n"
         "  species:\n"
         "    - {name: N2, gamma: 1.4, molecular_weight: 0.0280134}\n"
         "    - {name: He, gamma: 1.6667, molecular_weight: 0.0040026}\n"
         "  default_species: N2\n"
         "  interface: " + interface + "\n";
}

struct Spread {
  double p = 0, u = 0;  // max relative deviation from the carried state
};

Spread deviation(const gs::Snapshot& s, double p0, double u0, double v0) {
  Spread d;
  const auto& p = gs::testing::field_values(s, "gas.p");
  const auto& u = gs::testing::field_values(s, "gas.u");
  const double speed = std::hypot(u0, v0);
  for (size_t o = 0; o < p.size(); ++o) {
    d.p = std::max(d.p, std::fabs(p[o] - p0) / p0);
    double du = std::fabs(u[o] - u0);
    if (s.grid.dim > 1) du = std::hypot(du, gs::testing::field_values(s, "gas.v")[o] - v0);
    d.u = std::max(d.u, du / speed);
  }
  return d;
}

// Where the dust sits in the interface decks.
enum class Dust { None, Apart, Touching };

// A helium slab (1D) or disc (2D) at 300 K in nitrogen at T_n2, both at
// 1 bar, carried at (100, 50) m/s (1D: 100 m/s) across a periodic unit box,
// for `crossings` of the box at 100 m/s. Dust::Apart puts a 10 um bin at
// alpha 1e-3 moving with the gas in nitrogen at x in [0.8, 0.95], away
// from the helium, with gas-grain heat transfer off: the AUSM flux leaves a
// trace of grains (alpha ~1e-12, at their own 1000 K) all around the box,
// which would heat the 300 K helium (|dp|/p ~ 4e-9: heat exchange the
// numerical spreading of the grains causes, not the gas formulation); Dust::Touching in the nitrogen of x in [0.45, 0.95]
// (painted first, so the helium displaces it): on the helium's right edge
// both the gas and alpha jump in one cell; one temperature there, or the
// grains would exchange heat with the numerically mixed gas (a physical
// response to the mixing, not an error of the formulation).
std::string interface_deck(int dim, const std::string& interface, Dust dust, double T_n2, double crossings,
                           int cells, const std::string& mesh_extra = "") {
  const std::string n = std::to_string(cells), nb = std::to_string(cells / 4);
  const std::string v = dim > 1 ? "50.0" : "0.0";
  const std::string motion = "p: 1.0e5, u: 100.0, v: " + v;
  const std::string n2 = "T: " + std::to_string(T_n2) + ", " + motion;
  std::string deck = "problem: {t_end: " + std::to_string(crossings / 100.0) + "}\n";
  if (dim == 1)
    deck += "mesh: {dim: 1, cells: [" + n + "], block_cells: [" + nb + "], lower: [0.0], upper: [1.0]" + mesh_extra +
            "}\nboundary: {x_lower: periodic, x_upper: periodic}\n";
  else
    deck += "mesh: {dim: 2, cells: [" + n + ", " + n + "], block_cells: [" + nb + ", " + nb +
            "], lower: [0.0, 0.0], upper: [1.0, 1.0]" + mesh_extra +
            "}\nboundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n";
  deck += species_section(interface);
  if (dust != Dust::None)
    deck += std::string("granular: {bins: [{diameter: 10.0e-6, density: 2500.0, cv: 1000.0}]") +
            (dust == Dust::Apart ? ", terms: {heat_transfer: false}" : "") + "}\n";
  deck += "initial:\n  state: {" + n2 + "}\n  regions:\n";
  const std::string x0 = dust == Dust::Apart ? "0.8" : "0.45";
  if (dust != Dust::None)
    deck += "    - {shape: box, lower: " + (dim == 1 ? "[" + x0 + "], upper: [0.95]" : "[" + x0 + ", 0.0], upper: [0.95, 1.0]") +
            ", state: {" + n2 + ", bins: [{alpha: 1.0e-3, u: 100.0, v: " + v + "}]}}\n";
  deck += std::string("    - {shape: ") +
          (dim == 1 ? "box, lower: [0.25], upper: [0.6]" : "sphere, center: [0.4, 0.5], radius: 0.15") +
          ", state: {T: 300.0, " + motion + ", mass_fractions: {He: 1.0}}}\n";
  return deck;
}

Spread interface_spread(int dim, const std::string& interface, Dust dust, double T_n2, double crossings, int cells,
                        const std::string& mesh_extra = "") {
  auto sim = gs::testing::make_simulation(interface_deck(dim, interface, dust, T_n2, crossings, cells, mesh_extra));
  gs::testing::run_to(sim, sim.config().t_end);
  return deviation(gs::take_snapshot(sim), 1.0e5, 100.0, dim > 1 ? 50.0 : 0.0);
}

const char* dust_name(Dust d) { return d == Dust::None ? "gas only" : d == Dust::Apart ? "dust apart" : "dust touching"; }

// Both formulations on one layout; the quasi-conservative one must keep p
// and u uniform to round-off. With a temperature jump the conservative one
// must not (else the test would not show what the formulation buys).
void check_interface(int dim, Dust dust, double T_n2, double crossings, int cells) {
  const Spread q = interface_spread(dim, "quasi_conservative", dust, T_n2, crossings, cells);
  const Spread c = interface_spread(dim, "conservative", dust, T_n2, crossings, cells);
  std::printf("%dD %s, N2 at %.0f K: quasi-conservative max |dp|/p = %.3e, |du|/|u| = %.3e; "
              "conservative %.3e, %.3e\n", dim, dust_name(dust), T_n2, q.p, q.u, c.p, c.u);
  EXPECT_LT(q.p, 1e-11) << dim << "D " << dust_name(dust);
  EXPECT_LT(q.u, 1e-11) << dim << "D " << dust_name(dust);
  if (T_n2 != 300.0) {
    EXPECT_GT(c.p, 1e-3) << "the conservative formulation is expected to oscillate";
  }
}

}  // namespace

// The bound: each step adds round-off of relative size ~1e-16 to p (the
// updates of alpha_g p/(gamma-1) and of alpha_g/(gamma-1) agree only to
// round-off), so after n steps |dp|/p ~ n 1e-16; 1e-11 holds for the
// ~10^3 steps here with a margin of ~10 over the measured worst (1e-12).
// With helium at 300 K and nitrogen at 1000 K the conservative formulation
// (gamma from the mass fractions) is measured at |dp|/p of order 1e-2; it
// must exceed 1e-3, so the test shows the difference the formulation makes.
// At one temperature it stays uniform too (the internal energy is then
// linear in the partial densities), hence the temperature jump.
TEST(TwoGases, MovingInterfaceKeepsPressureAndVelocityUniform1D) {
  check_interface(1, Dust::None, 1000.0, 1.0, 200);
  check_interface(1, Dust::Apart, 1000.0, 1.0, 200);
  check_interface(1, Dust::Touching, 300.0, 1.0, 200);
}

TEST(TwoGases, MovingInterfaceKeepsPressureAndVelocityUniform2D) {
  check_interface(2, Dust::None, 1000.0, 0.25, 48);
  check_interface(2, Dust::Apart, 1000.0, 0.25, 48);
  check_interface(2, Dust::Touching, 300.0, 0.25, 48);
}

namespace {

// An interface deck on a 2-level adaptive mesh refined on `field` (Loehner,
// every 2 steps): p and u must stay uniform as on the uniform mesh, the
// refined blocks must move (more than `min_regrids` regrids), and the gas
// and helium masses must hold to `mass_tolerance` (relative).
void check_adaptive_interface(int dim, Dust dust, double T_n2, double crossings, int cells, const std::string& field,
                              long min_regrids, double mass_tolerance) {
  const std::string amr = ", max_level: 2, adapt: {every: 2, criteria: [{field: " + field +
                          ", method: loehner, refine: 0.3, derefine: 0.1}]}";
  auto sim = gs::testing::make_simulation(interface_deck(dim, "quasi_conservative", dust, T_n2, crossings, cells, amr));
  const auto& v = sim.layout();
  const std::vector<double> before = sim.totals();
  gs::testing::run_to(sim, sim.config().t_end);
  const std::vector<double> after = sim.totals();
  const Spread d = deviation(gs::take_snapshot(sim), 1.0e5, 100.0, dim > 1 ? 50.0 : 0.0);
  const int he = v.gas_species_density(1), gas = v.gas_density();
  std::printf("%dD AMR on %s: max |dp|/p = %.3e, |du|/|u| = %.3e, %ld regrids, He mass change %.3e, gas %.3e\n", dim,
              field.c_str(), d.p, d.u, sim.regrids(), (after[he] - before[he]) / before[he],
              (after[gas] - before[gas]) / before[gas]);
  EXPECT_GT(sim.regrids(), min_regrids) << "the refined region must move";
  EXPECT_LT(d.p, 1e-11);
  EXPECT_LT(d.u, 1e-11);
  for (const int c : {gas, he}) EXPECT_NEAR(after[c], before[c], mass_tolerance * before[c]) << "component " << c;
}

}  // namespace

// The interface carried across coarse-fine boundaries: a 2D adaptive mesh
// refined on the density moves its refined blocks with the helium disc.
// p and u stay uniform as on the uniform mesh (prolongation, restriction
// and the flux correction treat the partial densities, alpha_g/(gamma-1)
// and the face volume flux like the rest), and each species' mass is
// conserved to round-off.
TEST(TwoGases, MovingInterfaceOnAdaptiveMesh) {
  check_adaptive_interface(2, Dust::Touching, 300.0, 0.1, 32, "gas.rho", 3, 1e-13);
}

// The same in 1D, refined on the helium mass fraction (gas.Y_He), once
// around the box. Round-off: ~1e-16 per step over ~1500 steps and 20
// regrids (measured 1.1e-13 for the helium).
TEST(TwoGases, MovingInterfaceOnAMeshRefinedOnTheMassFraction) {
  check_adaptive_interface(1, Dust::None, 1000.0, 1.0, 64, "gas.Y_He", 10, 1e-12);
}

namespace {

// He 10 atm | N2 1 atm at 300 K, diaphragm at 0.5 m of a 1 m closed tube,
// to 0.3 ms (no wave reaches a wall).
struct TwoGasRiemann {
  PrimState he{1013250.0 / (gs::gas::kUniversalGasConstant / kMolarHe * 300.0), 0.0, 1013250.0};
  PrimState n2{101325.0 / (gs::gas::kUniversalGasConstant / kMolarN2 * 300.0), 0.0, 101325.0};
  double x0 = 0.5, t_end = 3.0e-4;
};

std::string two_gas_riemann_deck(int cells) {
  const int block = cells >= 100 ? cells / 10 : cells;
  return "problem: {t_end: 3.0e-4}\n"
         "mesh: {dim: 1, cells: [" + std::to_string(cells) + "], block_cells: [" + std::to_string(block) +
         "], lower: [0.0], upper: [1.0]}\n"
         "boundary: {x_lower: reflecting, x_upper: reflecting}\n" +
         species_section("quasi_conservative") +
         "initial:\n"
         "  state: {T: 300.0, p: 101325.0}\n"
         "  regions: [{shape: halfspace, axis: x, side: below, position: 0.5,\n"
         "             state: {T: 300.0, p: 1013250.0, mass_fractions: {He: 1.0}}}]\n";
}

}  // namespace

// Against the exact solution of the two-gamma Riemann problem
// (tests/support/exact_riemann.hpp, each side with its own gamma): L1
// errors of rho, u, p relative to the largest value of each, at 100-800
// cells. The observed order of a solution with a shock and a contact is
// below 1 (measured ~0.8-0.9 for rho): it must exceed 0.6 between 200 and
// 800 cells (independent of the code's own numbers). The bounds at 800
// cells are 1.3x the measured errors (a regression guard). Each species'
// mass is conserved to round-off and the mass fractions stay in [0, 1]
// (to round-off: Y is the quotient of two conserved densities).
TEST(TwoGases, HeliumNitrogenRiemannProblemAgainstExactSolution) {
  const TwoGasRiemann rp;
  auto exact = [&](double x) { return gs::testing::exact_riemann_sample(rp.he, rp.n2, kGammaHe, kGammaN2, (x - rp.x0) / rp.t_end); };
  const int cells[4] = {100, 200, 400, 800};
  double err_rho[4], err_u[4], err_p[4];
  const gs::testing::StarState star = gs::testing::exact_riemann_star(rp.he, rp.n2, kGammaHe, kGammaN2);
  for (int n = 0; n < 4; ++n) {
    auto sim = gs::testing::make_simulation(two_gas_riemann_deck(cells[n]));
    const auto& v = sim.layout();
    const std::vector<double> before = sim.totals();
    gs::testing::run_to(sim, rp.t_end);
    const std::vector<double> after = sim.totals();
    const auto snap = gs::take_snapshot(sim);
    err_rho[n] = gs::testing::l1_error(snap, "gas.rho", [&](double x, double, double) { return exact(x).rho; }) / rp.he.rho;
    err_u[n] = gs::testing::l1_error(snap, "gas.u", [&](double x, double, double) { return exact(x).u; }) / star.u;
    err_p[n] = gs::testing::l1_error(snap, "gas.p", [&](double x, double, double) { return exact(x).p; }) / rp.he.p;
    std::printf("He|N2 N=%d relative L1: rho %.4e u %.4e p %.4e\n", cells[n], err_rho[n], err_u[n], err_p[n]);
    for (const int c : {v.gas_density(), v.gas_species_density(1)})
      EXPECT_NEAR(after[c], before[c], 1e-14 * before[c]) << "species mass, N=" << cells[n];
    for (const char* y : {"gas.Y_He", "gas.Y_N2"})
      for (const double value : gs::testing::field_values(snap, y)) {
        ASSERT_GE(value, -1e-14) << y;  // round-off: Y = (rho Y) / rho
        ASSERT_LE(value, 1.0 + 1e-14) << y;
      }
  }
  const double order_rho = std::log2(err_rho[1] / err_rho[3]) / 2.0;
  const double order_p = std::log2(err_p[1] / err_p[3]) / 2.0;
  std::printf("He|N2 observed order 200-800: rho %.3f, p %.3f (star state p* = %.6g Pa, u* = %.6g m/s)\n", order_rho,
              order_p, star.p, star.u);
  EXPECT_GT(order_rho, 0.6);
  EXPECT_GT(order_p, 0.6);
  // Measured at 800 cells: rho 3.97e-3, u 1.71e-3, p 6.45e-4 (the
  // conservative formulation: 4.42e-3, 2.22e-3, 8.26e-4).
  EXPECT_LT(err_rho[3], 5.2e-3);
  EXPECT_LT(err_u[3], 2.2e-3);
  EXPECT_LT(err_p[3], 8.4e-4);
}
