// Waves leaving through nonreflecting faces (boundary kind nonreflecting).
// The reflection is measured against the same run on a domain three times
// as large (the same cells where they overlap), which no wave leaves in the
// time compared, relative to the incident amplitude; zero-gradient
// (outflow) faces are measured beside it. A 1D acoustic pulse leaves with
// less than 1 % reflected (an independent requirement); a 2D pulse (oblique
// incidence) and Sod's shock reflect more, 4.3 % and 2.4 % (zero gradient
// 5.0 %, 3.1 %; before the leaving waves were continued with the last
// cells' slope, 5.7 % and 2.9 %): those bounds are regression guards at
// 1.3x the measured values. The relaxation toward the target is checked on its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

// A smooth isentropic pressure pulse at rest: p = 1 + eps exp(-(r/w)^2),
// rho = p^(1/gamma) (gamma 1.4, c = 1.18), centred in [0, 1]^dim; it splits
// into waves of amplitude ~eps/2 (1D) that leave through every face.
constexpr double kEps = 1e-2, kWidth = 0.05;

std::string pulse_deck(int dim, int cells, double lo, double hi, const std::string& bc, double t_end,
                       double u0 = 0.0, const std::string& x_lower = "") {
  const std::string n = std::to_string(cells), b = std::to_string(cells / (hi - lo > 1.5 ? 6 : 2));
  std::string mesh = dim == 1 ? "mesh: {dim: 1, cells: [" + n + "], block_cells: [" + b + "], lower: [" +
                                    std::to_string(lo) + "], upper: [" + std::to_string(hi) + "]}\n"
                              : "mesh: {dim: 2, cells: [" + n + ", " + n + "], block_cells: [" + b + ", " + b +
                                    "], lower: [" + std::to_string(lo) + ", " + std::to_string(lo) + "], upper: [" +
                                    std::to_string(hi) + ", " + std::to_string(hi) + "]}\n";
  const std::string flow = "rho: 1.0, p: 1.0, u: " + std::to_string(u0);
  std::string boundary = "boundary: {x_lower: " + (x_lower.empty() ? bc : x_lower) + ", x_upper: " + bc;
  if ((x_lower.empty() ? bc : x_lower) == "inflow") boundary += ", x_lower_inflow: {" + flow + "}";
  if (dim > 1) boundary += ", y_lower: " + bc + ", y_upper: " + bc;
  return "problem: {t_end: " + std::to_string(t_end) + "}\n" + mesh + boundary + "}\n" +
         "initial: {state: {" + flow + "}}\n";
}

gs::MixturePrimitive pulse_state(double x, double y, int dim, double u0) {
  const double r2 = (x - 0.5) * (x - 0.5) + (dim > 1 ? (y - 0.5) * (y - 0.5) : 0.0);
  gs::MixturePrimitive w;
  w.gas.u[0] = u0;
  w.gas.p = 1.0 + kEps * std::exp(-r2 / (kWidth * kWidth));
  w.gas.rho = std::pow(w.gas.p, 1.0 / 1.4);
  return w;
}

// Largest |p - p_ref| over the cells of `small` (the reference sampled at
// the same centres).
double largest_difference(const gs::Snapshot& small, const gs::Snapshot& ref) {
  const auto& p = gs::testing::field_values(small, "gas.p");
  const auto& q = gs::testing::field_values(ref, "gas.p");
  double worst = 0;
  for (size_t o = 0; o < p.size(); ++o) {
    const double x = gs::testing::snapshot_center(small, o, 0), y = gs::testing::snapshot_center(small, o, 1);
    worst = std::max(worst, std::fabs(p[o] - gs::testing::sample(ref, q, x, y)));
  }
  return worst;
}

gs::Snapshot run_pulse(int dim, int cells, double lo, double hi, const std::string& bc, double t_end,
                       double u0 = 0.0, const std::string& x_lower = "") {
  auto sim = gs::testing::make_simulation(pulse_deck(dim, cells, lo, hi, bc, t_end, u0, x_lower));
  gs::testing::paint_state(sim, [&](double x, double y, double) { return pulse_state(x, y, dim, u0); });
  gs::testing::run_to(sim, t_end);
  return gs::take_snapshot(sim);
}

// The reflection of the pulse on [0, 1]^dim at t_end, relative to the
// incident amplitude (the reference's largest |p - 1| on the faces' cells
// at t_hit, when the wave front crosses them).
double pulse_reflection(int dim, int cells, const std::string& bc, double t_end, double u0 = 0.0,
                        const std::string& x_lower = "") {
  const gs::Snapshot small = run_pulse(dim, cells, 0.0, 1.0, bc, t_end, u0, x_lower);
  const gs::Snapshot ref = run_pulse(dim, 3 * cells, -1.0, 2.0, "outflow", t_end, u0);
  const double t_hit = 0.5 / (std::sqrt(1.4) + u0);  // the downstream front at x = 1
  const gs::Snapshot at_hit = run_pulse(dim, 3 * cells, -1.0, 2.0, "outflow", t_hit, u0);
  const auto& p = gs::testing::field_values(at_hit, "gas.p");
  double incident = 0;
  const double h = 1.0 / cells;
  for (int c = 0; c < cells; ++c) {
    const double s = (c + 0.5) * h;
    incident = std::max(incident, std::fabs(gs::testing::sample(at_hit, p, 1.0 - 0.5 * h, dim > 1 ? s : 0.0) - 1.0));
  }
  return largest_difference(small, ref) / incident;
}

}  // namespace

TEST(NonReflectingBoundaries, AcousticPulseLeaves1D) {
  const double nonreflecting = pulse_reflection(1, 200, "nonreflecting", 1.0);
  const double zero_gradient = pulse_reflection(1, 200, "outflow", 1.0);
  std::printf("1D pulse: reflected / incident = %.3e nonreflecting, %.3e zero-gradient\n", nonreflecting, zero_gradient);
  EXPECT_LT(nonreflecting, 0.01);
}

// Oblique incidence: the characteristic state sees only the normal
// direction, so a wave meeting a face at an angle partly reflects (at 45
// degrees, in the corners, the most). The measured reflection is the
// regression bound (1.3x), not the 1 % the straight waves meet. It does not
// fall with the cell: 4.3 / 5.3 / 6.3 % at 40 / 80 / 160 cells (zero
// gradient 5.0 / 6.4 / 6.4 %), the largest difference at the faces' middle
// cells, where the 2D pulse's slowly decaying wake keeps leaving.
TEST(NonReflectingBoundaries, AcousticPulseLeaves2D) {
  const double nonreflecting = pulse_reflection(2, 40, "nonreflecting", 1.0);
  const double zero_gradient = pulse_reflection(2, 40, "outflow", 1.0);
  std::printf("2D pulse: reflected / incident = %.3e nonreflecting, %.3e zero-gradient\n", nonreflecting, zero_gradient);
  EXPECT_LT(nonreflecting, 1.3 * 4.333e-2);
}

namespace {

// Gas at rest at p = 1.1 in [0, 1] with both faces nonreflecting toward a
// target at p = 1: the mean pressure after `t_end`.
double relaxed_mean_pressure(int cells, double relaxation, double t_end) {
  const std::string deck = "problem: {t_end: " + std::to_string(t_end) + "}\nmesh: {dim: 1, cells: [" +
                           std::to_string(cells) + "], block_cells: [" + std::to_string(cells / 4) +
                           "], lower: [0.0], upper: [1.0]}\n"
                           "boundary: {x_lower: nonreflecting, x_upper: nonreflecting, nonreflecting_relaxation: " +
                           std::to_string(relaxation) +
                           ", x_lower_target: {rho: 1.0, p: 1.0}, x_upper_target: {rho: 1.0, p: 1.0}}\n"
                           "initial: {state: {rho: 1.0, p: 1.1}}\n";
  auto sim = gs::testing::make_simulation(deck);
  gs::testing::run_to(sim, t_end);
  const gs::Snapshot snap = gs::take_snapshot(sim);
  const auto& p = gs::testing::field_values(snap, "gas.p");
  double sum = 0;
  for (const double v : p) sum += v;
  return sum / static_cast<double>(p.size());
}

}  // namespace

// The entering acoustic wave's relaxation (NSCBC's sigma) pulls the mean
// state to the target over a time that does not depend on the cell size,
// and not at all with sigma = 0 (zero gradient for that wave): the mean
// excess pressure after 8 acoustic times L/c falls by more than half with
// sigma = 0.25, alike at 100 and 200 cells (within 10 %), and stays with
// sigma = 0.
TEST(NonReflectingBoundaries, RelaxationPullsTheMeanStateToTheTarget) {
  const double t = 8.0 / std::sqrt(1.4 * 1.1);
  const double coarse = relaxed_mean_pressure(100, 0.25, t) - 1.0, fine = relaxed_mean_pressure(200, 0.25, t) - 1.0;
  const double none = relaxed_mean_pressure(100, 0.0, t) - 1.0;
  std::printf("mean excess pressure after 8 L/c: %.4e (100 cells), %.4e (200 cells), %.4e (sigma 0); 0.1 at start\n",
              coarse, fine, none);
  EXPECT_LT(coarse, 0.01);
  EXPECT_GT(coarse, 0.0);
  EXPECT_NEAR(fine, coarse, 0.1 * coarse);
  EXPECT_NEAR(none, 0.1, 1e-9);
}

namespace {

std::string sod_deck(int cells, double lo, double hi, const std::string& bc, double t_end) {
  return "problem: {t_end: " + std::to_string(t_end) + "}\n" + "mesh: {dim: 1, cells: [" + std::to_string(cells) +
         "], block_cells: [" + std::to_string(cells / 4) + "], lower: [" + std::to_string(lo) + "], upper: [" +
         std::to_string(hi) + "]}\n" + "boundary: {x_lower: " + bc + ", x_upper: " + bc +
         (bc == "nonreflecting" ? ", x_lower_target: {rho: 1.0, p: 1.0}" : "") + "}\n"
         "initial:\n  state: {rho: 0.125, p: 0.1}\n"
         "  regions: [{shape: halfspace, axis: x, side: below, position: 0.5, state: {rho: 1.0, p: 1.0}}]\n";
}

// Sod's waves leave [0, 1] (the shock at t = 0.29, the rarefaction's head
// at 0.42); at t = 0.7 what came back is compared with the reference,
// relative to the shock's pressure jump (0.203).
double sod_reflection(const std::string& bc, const std::string& extra_override = "") {
  std::vector<std::string> o;
  if (!extra_override.empty()) o.push_back(extra_override);
  auto small = gs::testing::make_simulation(sod_deck(200, 0.0, 1.0, bc, 0.7), o);
  auto ref = gs::testing::make_simulation(sod_deck(600, -1.0, 2.0, "outflow", 0.7));
  gs::testing::run_to(small, 0.7);
  gs::testing::run_to(ref, 0.7);
  return largest_difference(gs::take_snapshot(small), gs::take_snapshot(ref)) / (0.30313 - 0.1);
}

}  // namespace

// The shock's smeared profile leaving through the face makes a wave of
// 2.4 % of its jump (zero gradient 3.1 %; 2.2 % already at t = 0.35, so it
// is the shock's exit, not the contact's, and the relaxation toward the
// far state is not it: sigma = 0 gives 2.6 %), a known limit of a ghost
// state built from the last cells. Regression bound 1.3x the measured value.
TEST(NonReflectingBoundaries, SodWavesLeave1D) {
  const double nonreflecting = sod_reflection("nonreflecting");
  const double zero_gradient = sod_reflection("outflow");
  std::printf("Sod: reflected / incident = %.3e nonreflecting, %.3e zero-gradient\n", nonreflecting, zero_gradient);
  EXPECT_LT(nonreflecting, 1.3 * 2.378e-2);
}
