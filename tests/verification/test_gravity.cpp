// Gravity (coupling/gravity_force.hpp, in the hyperbolic right-hand side) and
// the hydrostatic initial gas (initial.hydrostatic):
//   Gravity.PeriodicBoxFallsFreely        every phase at g t, nothing heated
//   Gravity.HydrostaticColumnStaysAtRest  the balanced gas stays at rest; the
//                                         unbalanced one falls (the control)
//   Gravity.RestingLayerStaysPut          a dust layer on a floor (thesis 5.3)
//                                         settles no faster than free fall
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;
using gs::testing::field_values;

namespace {

constexpr double kG = 9.81;

double max_abs(const std::vector<double>& v, size_t skip_ends = 0) {
  double m = 0;
  for (size_t o = skip_ends; o + skip_ends < v.size(); ++o) m = std::max(m, std::fabs(v[o]));
  return m;
}

}  // namespace

// A periodic box along g has no pressure gradient to hold anything up: every
// phase falls at exactly g t, with all sources on (no slip ever arises), and
// the work g . m goes into kinetic energy only, so p and T stay put (Theta
// = 0: with Theta > 0 its viscous damping would heat the gas). SSP-RK3
// integrates a momentum linear in t and an energy quadratic in t exactly:
// round-off bounds. Two bins of different sizes, 2D with g at an angle.
TEST(Gravity, PeriodicBoxFallsFreely) {
  const std::string deck =
      "problem: {t_end: 2.0e-3}\n"
      "mesh: {dim: 2, cells: [16, 16], block_cells: [8, 8], lower: [0.0, 0.0], upper: [0.1, 0.1]}\n"
      "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n"
      "granular:\n"
      "  bins: [{diameter: 80.0e-6, density: 1300.0}, {diameter: 10.0e-6, density: 2500.0}]\n"
      "  terms: {gravity: true}\n"
      "  gravity: [3.0, -9.81]\n"
      "initial:\n"
      "  hydrostatic: false\n"
      "  state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.2}, {alpha: 0.1}]}\n";
  auto sim = gs::testing::make_simulation(deck);
  gs::testing::run_to(sim, 2.0e-3);
  const auto s = gs::take_snapshot(sim);
  const double t = sim.time(), g[2] = {3.0, -kG};
  const char* comp[2] = {"u", "v"};
  double worst_u = 0;
  for (const std::string phase : {"gas.", "bin1.", "bin2."})
    for (int d = 0; d < 2; ++d)
      for (double u : field_values(s, phase + comp[d])) worst_u = std::max(worst_u, std::fabs(u / (g[d] * t) - 1));
  double worst_p = 0;
  for (double p : field_values(s, "gas.p")) worst_p = std::max(worst_p, std::fabs(p / 67000.0 - 1));
  std::printf("periodic box after %ld steps, t = %.3e s: max |u/(g t) - 1| %.2e, max |p/p0 - 1| %.2e\n", sim.step(), t,
              worst_u, worst_p);
  EXPECT_LT(worst_u, 1e-10);
  EXPECT_LT(worst_p, 1e-12);
}

// A 100 m column of still air on a floor, closed at the top. Started
// hydrostatic (p ~ exp(-g x/(R T)), the default under gravity), it stays at
// rest: gravity and the pressure gradient meet in the same stage. The one
// exception is the cell at each wall, whose mirrored ghost holds the cell's
// own pressure instead of the hydrostatic one: it settles at u = g dx/(2c)
// (the acoustic impedance rho c u makes up the missing rho g dx/2), 7e-3 m/s
// at these 0.5 m cells, 1e-5 m/s at a dust layer's 1 mm cells, and does not
// grow; the sound it sends out on the way there reaches c t = 17 m into
// the column by t = 0.05 s (its numerically spread foot 30 m). Beyond 35 m
// of either wall (cells 70-129) the gas must be at rest to round-off
// (measured 1.4e-13 m/s). Started uniform instead, the column away from its ends falls
// freely (u = g t) until the walls' pressure waves reach it: the control
// that shows the test can tell.
TEST(Gravity, HydrostaticColumnStaysAtRest) {
  const std::string deck =
      "problem: {t_end: 0.05}\n"
      "mesh: {dim: 1, cells: [200], block_cells: [50], lower: [0.0], upper: [100.0]}\n"
      "boundary: {x_lower: reflecting, x_upper: reflecting}\n"
      "granular:\n"
      "  bins: [{diameter: 10.0e-6, density: 1300.0}]\n"
      "  terms: {gravity: true}\n"
      "  gravity: [-9.81]\n"
      "initial:\n"
      "  state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.0}]}\n";
  auto balanced = gs::testing::make_simulation(deck);
  auto uniform = gs::testing::make_simulation(deck, {"initial.hydrostatic=false"});
  gs::testing::run_to(balanced, 0.05);
  gs::testing::run_to(uniform, 0.05);
  const auto sb = gs::take_snapshot(balanced), su = gs::take_snapshot(uniform);
  const auto& ub = field_values(sb, "gas.u");
  const auto& uu = field_values(su, "gas.u");
  const auto& p = field_values(sb, "gas.p");
  const double c = std::sqrt(1.4 * 67000.0 / field_values(sb, "gas.rho")[0]);
  const double wall = kG * 0.5 / (2 * c);
  const double interior = max_abs(ub, 70), middle = std::fabs(uu[100]);
  const double near_walls = max_abs(ub, 1);
  // The floor pressure is the deck's, up to half a cell of hydrostatic head.
  const double rho0 = field_values(sb, "gas.rho")[0];
  std::printf("hydrostatic column, t = 0.05 s: max |u| beyond 35 m of the walls %.2e m/s, within (wall cells "
              "excluded) %.2e, wall cells %.2e %.2e (g dx/2c = %.2e); floor p %.3f Pa; started uniform: |u| "
              "mid-column %.4e (g t = %.4e)\n",
              interior, near_walls, std::fabs(ub.front()), std::fabs(ub.back()), wall, p.front(), middle, kG * 0.05);
  EXPECT_LT(interior, 1e-10);
  EXPECT_LT(near_walls, wall);
  EXPECT_NEAR(std::fabs(ub.front()), wall, 0.05 * wall);
  EXPECT_NEAR(std::fabs(ub.back()), wall, 0.05 * wall);
  EXPECT_NEAR(p.front(), 67000.0 - rho0 * kG * 0.25, 1e-3);
  EXPECT_NEAR(middle, kG * 0.05, 1e-6 * kG * 0.05);
}

// Thesis 5.3's layer at rest: 1.27 cm of 80 + 10 um coal dust (alpha 0.235
// each, 1300 kg/m^3) on a reflecting floor under still air (67 kPa, 295 K),
// for 2.07 ms, the time a Mach 1.4 shock (482 m/s) needs to cross 1 m of
// channel. The model gives an alpha 0.47 layer with Theta = 0 no support
// (friction starts at 0.5): it settles, handing its weight (76 Pa) to the
// gas through drag. Bounds that hold for any correct discretisation:
//   - no bin falls faster than free fall, |u_l| <= g t (drag, buoyancy and
//     the bins' mutual drag all oppose or share the fall);
//   - the gas only gives way to the settling solids: |u_g| <= alpha_s/alpha_g
//     max |u_l| (volume balance over the closed floor);
//   - each bin's alpha profile moves by at most the free-fall distance at
//     each of the layer's two ends: int |d alpha_l| dx <= 2 alpha_l g t^2/2;
//   - the floor's gas pressure rises by at most twice the layer's weight
//     (gravity is a load applied at once; an acoustic system's response to
//     a step load overshoots its static value by at most 2x);
//   - Theta stays at zero to 1e-4 m^2/s^2 (nothing collides).
// Measured at 0.78 mm cells (1D; CFL 0.8 / 0.4 / 0.2): |u_80um| 1.37 /
// 1.29 / 1.25e-2 of g t = 2.03e-2, int |d alpha_80um| 7.86 / 7.28 / 6.99e-6
// of 9.9e-6 m, floor p +71.9 / 77.7 / 81.0 Pa against 76 Pa: hindered
// settling, and the layer and the air above it ringing at their acoustic
// periods (which is why the snapshot velocities depend on dt).
// The 2D run with x periodic must repeat the 1D column: its horizontal
// velocities stay at round-off.
TEST(Gravity, RestingLayerStaysPut) {
  const double t_end = 2.07e-3, alpha = 0.235;
  auto layer_deck = [](bool two_d) {
    std::string mesh = two_d ? "mesh: {dim: 2, cells: [8, 128], block_cells: [8, 32], lower: [0.0, 0.0], "
                               "upper: [0.00625, 0.1]}\n"
                               "boundary: {x_lower: periodic, x_upper: periodic, y_lower: reflecting, "
                               "y_upper: reflecting}\n"
                             : "mesh: {dim: 1, cells: [128], block_cells: [32], lower: [0.0], upper: [0.1]}\n"
                               "boundary: {x_lower: reflecting, x_upper: reflecting}\n";
    return "problem: {t_end: 2.07e-3}\n" + mesh +
           "granular:\n"
           "  bins: [{diameter: 80.0e-6, density: 1300.0}, {diameter: 10.0e-6, density: 1300.0}]\n"
           "  terms: {gravity: true}\n"
           "  gravity: " +
           std::string(two_d ? "[0.0, -9.81]" : "[-9.81]") +
           "\n"
           "initial:\n"
           "  state: {T: 295.0, p: 67000.0}\n"
           "  regions:\n"
           "    - {shape: box, lower: " +
           (two_d ? "[-1.0, 0.0], upper: [1.0, 0.0127]" : "[0.0], upper: [0.0127]") +
           ", state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.235}, {alpha: 0.235}]}}\n";
  };
  const double weight = 2 * alpha * 1300.0 * kG * 0.0127;
  for (const bool two_d : {false, true}) {
    auto sim = gs::testing::make_simulation(layer_deck(two_d));
    const auto s0 = gs::take_snapshot(sim);
    gs::testing::run_to(sim, t_end);
    const auto s = gs::take_snapshot(sim);
    const std::string vert = two_d ? ".v" : ".u";
    const size_t n = field_values(s, "gas.p").size();
    const double cell = (0.1 / 128) / (two_d ? 8 : 1);  // height per cell, per column
    double u_bin[2], int_da[2], theta = 0;
    for (int l = 0; l < 2; ++l) {
      const std::string b = "bin" + std::to_string(l + 1);
      const auto& a = field_values(s, b + ".alpha");
      const auto& a0 = field_values(s0, b + ".alpha");
      const auto& u = field_values(s, b + vert);
      u_bin[l] = 0;
      int_da[l] = 0;
      for (size_t o = 0; o < n; ++o) {
        if (a[o] > 1e-9) u_bin[l] = std::max(u_bin[l], std::fabs(u[o]));
        int_da[l] += std::fabs(a[o] - a0[o]) * cell;
      }
      theta = std::max(theta, max_abs(field_values(s, b + ".theta")));
    }
    const double u_gas = max_abs(field_values(s, "gas" + vert));
    const auto& p = field_values(s, "gas.p");
    const auto& p0 = field_values(s0, "gas.p");
    double dp_floor = 0;
    for (size_t o = 0; o < n; ++o) dp_floor = std::max(dp_floor, p[o] - p0[o]);
    double horizontal = 0;
    if (two_d)
      for (const char* f : {"gas.u", "bin1.u", "bin2.u"}) horizontal = std::max(horizontal, max_abs(field_values(s, f)));
    const double fall = kG * t_end;
    std::printf("resting layer %s, %ld steps: |u| 80um %.3e 10um %.3e gas %.3e m/s (g t = %.3e); int |d alpha| %.3e "
                "%.3e m (bound %.3e); max p rise %.2f Pa (weight %.2f); max Theta %.2e; horizontal |u| %.2e\n",
                two_d ? "2D" : "1D", sim.step(), u_bin[0], u_bin[1], u_gas, fall, int_da[0], int_da[1],
                alpha * kG * t_end * t_end, dp_floor, weight, theta, horizontal);
    for (int l = 0; l < 2; ++l) {
      EXPECT_LT(u_bin[l], fall) << "bin " << l + 1;
      EXPECT_LT(int_da[l], alpha * kG * t_end * t_end) << "bin " << l + 1;
    }
    EXPECT_LT(u_gas, 0.47 / 0.53 * std::max(u_bin[0], u_bin[1]));
    EXPECT_LT(dp_floor, 2 * weight);
    EXPECT_LT(theta, 1e-4);
    EXPECT_EQ(sim.retried_steps(), 0);
    if (two_d) {
      EXPECT_LT(horizontal, 1e-12);
    }
  }
}

// The same layer at the layer deck's cell (2.08 mm, inputs/dust_layer_2d_case1.yaml
// at its finest level), for 3 ms: nothing lifts it, every bin settles, so no
// solids may appear above its initial top. The bound 1e-9 (the decks' cloud
// edge) is far below the thesis' layer edge alpha_l = 5e-5 that the lifting
// heights read: a top that creeps past it moves the edge ahead of the shock.
// HO16's dense-packing flux F at any alpha (dissipation_onset: none) is a
// mass diffusion at the compaction speed of the settling layer's Theta
// and fails this: the first cell above the top holds alpha 5.6e-5 / 2.1e-4
// / 4.3e-4 at 1 / 2 / 3 ms. From the friction onset (the default), F leaves
// the alpha 0.47 layer alone and the cells above the top stay empty.
TEST(Gravity, RestingLayerTopGainsNoSolids) {
  auto top_excess = [](const std::string& onset, double& theta) {
    auto sim = gs::testing::make_simulation(
        "problem: {t_end: 3.0e-3}\n"
        "mesh: {dim: 1, cells: [48], block_cells: [12], lower: [0.0], upper: [0.1]}\n"
        "boundary: {x_lower: reflecting, x_upper: reflecting}\n"
        "granular:\n"
        "  bins: [{diameter: 80.0e-6, density: 1300.0}, {diameter: 10.0e-6, density: 1300.0}]\n"
        "  terms: {gravity: true}\n"
        "  gravity: [-9.81]\n"
        "  dense_packing: {dissipation_onset: " +
        onset +
        "}\n"
        "initial:\n"
        "  state: {T: 295.0, p: 67000.0}\n"
        "  regions:\n"
        "    - {shape: box, lower: [0.0], upper: [0.0127], state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.235}, "
        "{alpha: 0.235}]}}\n");
    gs::testing::run_to(sim, 3.0e-3);
    const auto s = gs::take_snapshot(sim);
    const auto& a1 = field_values(s, "bin1.alpha");
    const auto& a2 = field_values(s, "bin2.alpha");
    double above = 0;
    theta = std::max(max_abs(field_values(s, "bin1.theta")), max_abs(field_values(s, "bin2.theta")));
    for (size_t o = 0; o < a1.size(); ++o)
      if (gs::testing::snapshot_center(s, o, 0) > 0.0127) above = std::max(above, a1[o] + a2[o]);
    EXPECT_EQ(sim.retried_steps(), 0) << onset;
    return above;
  };
  double theta_onset = 0, theta_any = 0;
  const double onset = top_excess("friction", theta_onset), any = top_excess("none", theta_any);
  std::printf("resting layer at 2.08 mm, 3 ms: largest alpha_total above the top %.3e (F from the friction onset), "
              "%.3e (F at any alpha); max Theta %.2e / %.2e\n",
              onset, any, theta_onset, theta_any);
  EXPECT_LT(onset, 1e-9);
  EXPECT_GT(any, 5e-5);  // the creep this guards against is real
}
