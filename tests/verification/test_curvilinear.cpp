// Verification of the curvilinear geometries (mesh/geometry.hpp): 1D
// cylindrical and spherical, 2D axisymmetric r-z.
//   CurvilinearFreeStream     a uniform state at rest stays so, with and without bins
//   CurvilinearEquilibrium    p and u uniform across alpha jumps
//   CurvilinearConservation   mass and energy to round-off (curvilinear volume sums)
//   SedovBlast                shock radius, density profile and R ~ t^(2/(nu+2))
//                             against the self-similar solution (tests/support/sedov_exact.hpp)
//   CurvilinearFarFromAxis    a planar dusty shock far from the axis matches the planar run
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/support/run_helpers.hpp"
#include "tests/support/sedov_exact.hpp"

namespace gs = grainshock;

namespace {

using gs::testing::field_values;

struct GeometryCase {
  const char* label;
  std::string mesh;      // the mesh and boundary lines of the deck
  std::string velocity;  // velocity keys of a state moving along a direction that is steady ("" for rest)
};

// Each geometry once with the axis at r = 0 and once away from it (an outer
// wall, so that every face has a neighbour state to mirror).
std::vector<GeometryCase> geometry_cases() {
  return {
      {"cartesian 1D", "mesh: {dim: 1, cells: [64], block_cells: [16], lower: [0.0], upper: [1.0]}\n"
                       "boundary: {x_lower: reflecting, x_upper: reflecting}\n", ""},
      {"cylindrical, axis", "mesh: {dim: 1, geometry: cylindrical, cells: [64], block_cells: [16], lower: [0.0], upper: [1.0]}\n"
                            "boundary: {x_lower: axis, x_upper: reflecting}\n", ""},
      {"cylindrical, r in [0.5, 1.5]", "mesh: {dim: 1, geometry: cylindrical, cells: [64], block_cells: [16], lower: [0.5], upper: [1.5]}\n"
                                       "boundary: {x_lower: reflecting, x_upper: reflecting}\n", ""},
      {"spherical, axis", "mesh: {dim: 1, geometry: spherical, cells: [64], block_cells: [16], lower: [0.0], upper: [1.0]}\n"
                          "boundary: {x_lower: axis, x_upper: reflecting}\n", ""},
      {"spherical, r in [0.5, 1.5]", "mesh: {dim: 1, geometry: spherical, cells: [64], block_cells: [16], lower: [0.5], upper: [1.5]}\n"
                                     "boundary: {x_lower: reflecting, x_upper: reflecting}\n", ""},
      {"axisymmetric, flow along z", "mesh: {dim: 2, geometry: axisymmetric, cells: [32, 32], block_cells: [16, 16], lower: [0.0, 0.0], upper: [1.0, 1.0]}\n"
                                     "boundary: {x_lower: axis, x_upper: reflecting, y_lower: periodic, y_upper: periodic}\n",
       ", v: 10.0"},
  };
}

const char* kTwoBins =
    "granular:\n"
    "  bins:\n"
    "    - {diameter: 50.0e-6, density: 2500.0, cv: 800.0}\n"
    "    - {diameter: 200.0e-6, density: 1000.0, cv: 1500.0}\n";

// Largest deviation from the uniform state (p0, velocity along y of v0 in r-z).
struct Deviation {
  double p = 0, u = 0;
};

// p: the spread (max - min) / min over the cells (the sources heat a
// uniform state uniformly); u: the largest |u - expected| / c.
Deviation deviation(gs::Simulation& sim, double v0) {
  const auto s = gs::take_snapshot(sim);
  Deviation e;
  const auto& p = field_values(s, "gas.p");
  const auto [lo, hi] = std::minmax_element(p.begin(), p.end());
  e.p = (*hi - *lo) / *lo;
  const double c = 347.0;  // sound speed of the 300 K air of the decks: the velocity scale
  auto check = [&](const std::string& name, double expected, const std::vector<double>* weight) {
    if (gs::testing::field_index(s, name) < 0) return;
    const auto& u = field_values(s, name);
    const double peak = weight ? *std::max_element(weight->begin(), weight->end()) : 1.0;
    for (size_t o = 0; o < u.size(); ++o)
      e.u = std::max(e.u, (weight ? (*weight)[o] / peak : 1.0) * std::fabs(u[o] - expected) / c);
  };
  check("gas.u", 0.0, nullptr);
  check("gas.v", v0, nullptr);
  // Bins alpha-weighted (alpha |u - u0| / alpha_peak: the momentum error
  // against the bin's peak momentum), since where a bin is absent its
  // velocity reads 0 and in the diffused tails of a moving jump it is the
  // round-off of fluxes divided by a vanishing alpha.
  for (int l = 0; l < sim.layout().nbins; ++l) {
    const std::string b = "bin" + std::to_string(l + 1);
    const auto& alpha = field_values(s, b + ".alpha");
    check(b + ".u", 0.0, &alpha);
    check(b + ".v", v0, &alpha);
  }
  return e;
}

Deviation worst_deviation(const std::string& deck, const std::vector<std::string>& overrides, int steps, double v0) {
  auto sim = gs::testing::make_simulation(deck, overrides);
  Deviation worst;
  for (int n = 0; n < steps; ++n) {
    sim.advance(sim.stable_dt());
    if (n % 10 != 9) continue;
    const auto e = deviation(sim, v0);
    worst.p = std::max(worst.p, e.p);
    worst.u = std::max(worst.u, e.u);
  }
  return worst;
}

}  // namespace

// A uniform state at rest (or, in r-z, moving along the axis) is a steady
// state in every geometry: the hoop terms p dA/dV (gas) and p_s,tot dA/dV
// (bins) cancel the uniform pressures' flux divergence exactly. With the
// bins at alpha 0.3 + 0.25 (friction on, alpha_t > alpha_c) and Theta > 0,
// a missing or mis-weighted bin hoop term gives a radial bin velocity of
// order dt p_s/(alpha rho_s r) after the first step, orders above the bound.
// Measured: p spread and |u|/c below 1e-14 in every case.
//
// The gas-particle heat transfer is off in the runs with bins: Gunn's
// Nu = ... (1 + 0.7 Re^0.2 Pr^1/3) turns the round-off slip of a curvilinear
// mesh (|u| ~ 1e-18 m/s, where the area-weighted divergence and the hoop
// term round differently) into a 1e-4 relative change of Nu, and with the
// bins a few mK warmer than the gas (collisional heating) into a p spread
// of ~1e-6 within two steps: an amplifier of round-off in the closure
// (Re^0.2 has an infinite slope at Re = 0), the same on a Cartesian mesh
// wherever round-off slip exists, not an error of the geometry.
TEST(CurvilinearFreeStream, UniformStateStaysUniform) {
  for (const auto& c : geometry_cases()) {
    for (bool bins : {false, true}) {
      std::string deck = "problem: {t_end: 1.0}\n" + c.mesh;
      if (bins) deck += kTwoBins;
      deck += "initial:\n  state: {T: 300.0, p: 1.0e5" + c.velocity;
      if (bins) {
        const std::string v = c.velocity.empty() ? "" : ", v: 10.0";
        deck += ", bins: [{alpha: 0.3, theta: 2.0" + v + "}, {alpha: 0.25, theta: 1.0" + v + "}]";
      }
      deck += "}\n";
      const std::vector<std::string> no_heat = {"granular.terms.heat_transfer=false"};
      const auto w = worst_deviation(deck, bins ? no_heat : std::vector<std::string>{}, 100,
                                     c.velocity.empty() ? 0.0 : 10.0);
      std::printf("free stream %-30s %-8s: max |dp|/p %.2e, max |du|/c %.2e\n", c.label, bins ? "2 bins" : "gas",
                  w.p, w.u);
      EXPECT_LT(w.p, 1e-12) << c.label << (bins ? " with bins" : " gas only");
      EXPECT_LT(w.u, 1e-12) << c.label << (bins ? " with bins" : " gas only");
    }
  }
}

// p and u stay uniform across volume-fraction jumps at rest (Theta = 0, so
// no solids pressure), in every geometry; in r-z also across a jump along z
// carried by a uniform axial velocity. The gas's face alpha_g and the curvilinear
// divergence of the solids' volume flux in its energy equation must agree
// for this to hold. Strict (1e-12) with the sources off, the transport alone;
// with the defaults the round-off amplifiers of the sources (PTE slip
// production, Gunn's Re^0.2; test_multiphase_verification.cpp and the
// free-stream test above) raise it to ~1e-10, bounded at 1e-9 as a guard.
TEST(CurvilinearEquilibrium, PressureAndVelocityUniformAcrossAlphaJumps) {
  for (const auto& c : geometry_cases()) {
    const bool rz = !c.velocity.empty();
    const std::string v = rz ? ", v: 10.0" : "";
    const std::string lo = rz ? "[0.2, 0.3]" : "[0.2]", hi = rz ? "[0.7, 0.6]" : "[0.6]";
    const std::string lo2 = rz ? "[0.5, 0.1]" : "[0.7]", hi2 = rz ? "[0.9, 0.5]" : "[0.9]";
    std::string deck = "problem: {t_end: 1.0}\n" + c.mesh + kTwoBins +
                       "initial:\n  state: {T: 300.0, p: 1.0e5" + v + "}\n  regions:\n"
                       "    - {shape: box, lower: " + lo + ", upper: " + hi + ", state: {T: 300.0, p: 1.0e5" + v +
                       ", bins: [{alpha: 0.2" + v + "}, {alpha: 0.1" + v + "}]}}\n"
                       "    - {shape: box, lower: " + lo2 + ", upper: " + hi2 + ", state: {T: 300.0, p: 1.0e5" + v +
                       ", bins: [{alpha: 0.0}, {alpha: 0.35" + v + "}]}}\n";
    const std::vector<std::string> off = {"granular.terms.drag=false", "granular.terms.bin_drag=false",
                                          "granular.terms.heat_transfer=false", "granular.terms.pte=false"};
    const auto strict = worst_deviation(deck, off, 200, rz ? 10.0 : 0.0);
    const auto all_on = worst_deviation(deck, {}, 200, rz ? 10.0 : 0.0);
    std::printf("alpha jumps %-30s: sources off: p spread %.2e, max |du|/c %.2e; defaults: %.2e, %.2e\n", c.label,
                strict.p, strict.u, all_on.p, all_on.u);
    EXPECT_LT(strict.p, 1e-12) << c.label;
    EXPECT_LT(strict.u, 1e-12) << c.label;
    EXPECT_LT(all_on.p, 1e-9) << c.label;
    EXPECT_LT(all_on.u, 1e-9) << c.label;
  }
}

// ---------------------------------------------------------------------------
// Sedov point blasts against the self-similar solution.
// ---------------------------------------------------------------------------

namespace {

struct BlastCase {
  const char* label;
  gs::GeometryKind geometry;
  int nu;  // 2 cylindrical, 3 spherical and r-z
  double gamma;
};

// A blast of energy E into rho0 = 1 at rest with p0 = 1e-6 (1e-5 of the
// shock pressure at R = 1, so the strong-shock limit holds to ~1e-5),
// deposited in the three cells nearest the centre; the outer wall at 1.2 is
// not reached. r-z: a quarter plane r, z in [0, 1.2] with z = 0 a symmetry
// plane, so the deck deposits E/2 and the blast is that of E; its charge is
// a sphere of radius 0.06 (at least 3 cells), a staircase of cells whose
// memory is gone by R = 0.5 (R/r0 > 8).
std::string blast_deck(const BlastCase& c, int n) {
  const double dx = 1.2 / n;
  char charge[160];
  std::string deck = "problem: {t_end: 1.0}\n";
  if (c.geometry == gs::GeometryKind::Axisymmetric) {
    std::snprintf(charge, sizeof charge, "{shape: sphere, center: [0.0, 0.0], radius: %.9g, energy: 0.5}",
                  std::max(3.01 * dx, 0.06));
    deck += "mesh: {dim: 2, geometry: axisymmetric, cells: [" + std::to_string(n) + ", " + std::to_string(n) +
            "], block_cells: [" + std::to_string(n / 2) + ", " + std::to_string(n / 2) +
            "], lower: [0.0, 0.0], upper: [1.2, 1.2]}\n"
            "boundary: {x_lower: axis, x_upper: reflecting, y_lower: reflecting, y_upper: reflecting}\n";
  } else {
    std::snprintf(charge, sizeof charge, "{shape: sphere, center: [0.0], radius: %.9g, energy: 1.0}", 3.01 * dx);
    deck += std::string("mesh: {dim: 1, geometry: ") +
            (c.geometry == gs::GeometryKind::Spherical ? "spherical" : "cylindrical") + ", cells: [" +
            std::to_string(n) + "], block_cells: [" + std::to_string(n / 4) + "], lower: [0.0], upper: [1.2]}\n"
            "boundary: {x_lower: axis, x_upper: reflecting}\n";
  }
  char gas[80];
  std::snprintf(gas, sizeof gas, "gas: {gamma: %.3f}\n", c.gamma);
  return deck + gas + "initial:\n  state: {rho: 1.0, p: 1.0e-6}\n  regions:\n    - " + charge + "\n";
}

// Radius where the pressure, coming in from outside, first reaches half its
// largest value along a ray of (radius, pressure) samples sorted by radius.
double half_pressure_radius(const std::vector<std::pair<double, double>>& ray) {
  double p_max = 0;
  for (const auto& s : ray) p_max = std::max(p_max, s.second);
  for (size_t n = ray.size() - 1; n > 0; --n)
    if (ray[n - 1].second >= 0.5 * p_max) {
      const auto& a = ray[n - 1];
      const auto& b = ray[n];
      return a.first + (b.first - a.first) * (a.second - 0.5 * p_max) / (a.second - b.second);
    }
  return 0;
}

// Rays of (radius, value) of a field: 1D: the mesh; r-z: along the axis (the
// first column), the midplane (the first row) and the diagonal cells i = j.
std::vector<std::vector<std::pair<double, double>>> rays(const gs::Snapshot& s, const std::string& name) {
  const auto& v = field_values(s, name);
  const gs::BlockGrid& g = s.grid;
  std::vector<std::vector<std::pair<double, double>>> out(g.dim == 1 ? 1 : 3);
  for (size_t o = 0; o < v.size(); ++o) {
    const double x = gs::testing::snapshot_center(s, o, 0);
    if (g.dim == 1) {
      out[0].push_back({x, v[o]});
      continue;
    }
    const double y = gs::testing::snapshot_center(s, o, 1);
    const long i = std::lround(x / g.dx[0] - 0.5), j = std::lround(y / g.dx[1] - 0.5);
    if (i == 0) out[0].push_back({y, v[o]});
    if (j == 0) out[1].push_back({x, v[o]});
    if (i == j) out[2].push_back({std::hypot(x, y), v[o]});
  }
  for (auto& r : out) std::sort(r.begin(), r.end());
  return out;
}

struct BlastResult {
  std::vector<double> times, radii;  // shock radius (mean of the rays) per sample time
  std::vector<double> ray_radii;     // last time, per ray
  double R_exact = 0, density_error = 0, density_bound = 0, mass_change = 0, energy_change = 0;
};

BlastResult run_blast(const BlastCase& c, int n) {
  const gs::testing::SedovExact exact(c.nu, c.gamma);
  const double E = 1.0, rho0 = 1.0;
  const double t_end = std::sqrt(rho0 * std::pow(1.0 / exact.beta(), c.nu + 2) / E);  // R(t_end) = 1
  auto sim = gs::testing::make_simulation(blast_deck(c, n));
  const auto start = sim.totals();
  BlastResult res;
  gs::Snapshot s;
  for (double f : {0.25, 0.5, 0.75, 1.0}) {
    gs::testing::run_to(sim, f * t_end);
    s = gs::take_snapshot(sim);
    const auto p_rays = rays(s, "gas.p");
    double mean = 0;
    res.ray_radii.clear();
    for (const auto& r : p_rays) {
      res.ray_radii.push_back(half_pressure_radius(r));
      mean += res.ray_radii.back() / p_rays.size();
    }
    res.times.push_back(sim.time());
    res.radii.push_back(mean);
  }
  res.R_exact = exact.radius(E, rho0, sim.time());
  // Density against the exact profile inside 1.1 R, along r (in r-z the
  // midplane: the cells next to the axis carry the well-known axis
  // anomaly of Godunov schemes, a density dip where the flow turns).
  // Bound: the L1 difference, summed in cells, of a jump of the exact
  // height smeared or displaced by 3 cells.
  double diff = 0, norm = 0;
  const auto rho_rays = rays(s, "gas.rho");
  for (const auto& [r, rho] : rho_rays[rho_rays.size() > 1 ? 1 : 0]) {
    if (r > 1.1 * res.R_exact) continue;
    const double e = exact.density(rho0, r, res.R_exact);
    diff += std::fabs(rho - e);
    norm += e;
  }
  res.density_error = diff / norm;
  res.density_bound = 3.0 * ((c.gamma + 1) / (c.gamma - 1) - 1) * rho0 / norm;
  const auto end = sim.totals();
  const int ie = sim.layout().gas_energy();
  res.mass_change = std::fabs(end[0] - start[0]) / start[0];
  res.energy_change = std::fabs(end[ie] - start[ie]) / start[ie];
  return res;
}

// Least-squares slope of log R against log t.
double power_law_exponent(const std::vector<double>& t, const std::vector<double>& R) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    const double x = std::log(t[k]), y = std::log(R[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void check_blast(const BlastCase& c, int n_coarse) {
  const auto coarse = run_blast(c, n_coarse), fine = run_blast(c, 2 * n_coarse);
  const double expected_n = 2.0 / (c.nu + 2.0);
  for (const auto* r : {&coarse, &fine}) {
    const int n = r == &coarse ? n_coarse : 2 * n_coarse;
    const double dx = 1.2 / n;
    const double R = r->radii.back(), exponent = power_law_exponent(r->times, r->radii);
    std::printf("sedov %-26s N=%4d: R = %.5f (exact %.5f, error %+.2f%% = %+.2f cells), exponent %.4f (exact %.4f), "
                "density L1 %.3f (bound %.3f), mass change %.1e, energy change %.1e",
                c.label, n, R, r->R_exact, 100 * (R / r->R_exact - 1), (R - r->R_exact) / dx, exponent, expected_n,
                r->density_error, r->density_bound, r->mass_change, r->energy_change);
    for (double rr : r->ray_radii) std::printf(" [ray %.5f]", rr);
    std::printf("\n");
    EXPECT_NEAR(R, r->R_exact, 1.5 * dx) << c.label << " N=" << n;
    // A front position biased by up to 1.5 cells lowers the fitted slope by
    // up to n 1.5 dx / R(first sample); 1 % more for the fit itself.
    const double exponent_tol = expected_n * (0.01 + 1.5 * dx / r->radii.front());
    EXPECT_NEAR(exponent, expected_n, exponent_tol) << c.label << " N=" << n;
    // Round-off: ~1e-16 per step, over 1e3-1e4 steps.
    EXPECT_LT(r->mass_change, 1e-11) << c.label;
    EXPECT_LT(r->energy_change, 1e-11) << c.label;
    EXPECT_LT(r->density_error, r->density_bound) << c.label << " N=" << n;
    for (double rr : r->ray_radii) EXPECT_NEAR(rr, R, 1.0 * dx) << c.label << " N=" << n << ": ray radii differ";
  }
  // First-order convergence of the 1D profile at the shock. In r-z the
  // front is wider (the 2D time step splits the Courant number between the
  // directions, so each direction diffuses more per unit time) and its
  // error falls more slowly on these grids (0.30 -> 0.26 measured, gamma
  // 1.4); it is held to the smeared-jump bound only.
  if (c.geometry != gs::GeometryKind::Axisymmetric) {
    EXPECT_LT(fine.density_error, 0.8 * coarse.density_error) << c.label << ": density profile does not converge";
  }
}

}  // namespace

// The radius, the post-shock density profile and the power law of the
// point blast, against the self-similar solution computed in the test
// (tests/support/sedov_exact.hpp, checked against the published constants
// in tests/unit/test_geometry.cpp); mass and energy are conserved to
// round-off in the curvilinear volume sums (closed domain: the axis and a
// wall). Bounds: the radius within 1.5 cells (the half-pressure point of a
// front 2-3 cells wide; measured 0.7-1.1 cells, ahead of the exact front);
// the exponent as derived at the check; in r-z the radii along the axis, the
// midplane and 45 degrees within one cell of their mean; the density L1
// error below that of the exact jump smeared over 3 cells, and in 1D
// falling by at least 20 % per doubling (first order at a shock).
TEST(SedovBlast, SphericalAgainstSelfSimilarSolution) {
  check_blast({"spherical, gamma 1.4", gs::GeometryKind::Spherical, 3, 1.4}, 240);
  check_blast({"spherical, gamma 1.2", gs::GeometryKind::Spherical, 3, 1.2}, 240);
}

TEST(SedovBlast, CylindricalAgainstSelfSimilarSolution) {
  check_blast({"cylindrical, gamma 1.4", gs::GeometryKind::Cylindrical, 2, 1.4}, 240);
  check_blast({"cylindrical, gamma 1.2", gs::GeometryKind::Cylindrical, 2, 1.2}, 240);
}

TEST(SedovBlast, AxisymmetricIsSphericalAgainstSelfSimilarSolution) {
  check_blast({"r-z, gamma 1.4", gs::GeometryKind::Axisymmetric, 3, 1.4}, 64);
  check_blast({"r-z, gamma 1.2", gs::GeometryKind::Axisymmetric, 3, 1.2}, 64);
}

// ---------------------------------------------------------------------------
// A planar dusty shock far from the axis.
// ---------------------------------------------------------------------------

namespace {

// A Mach 1.5 shock running into air laden with 10 um grains (alpha 1e-3),
// relaxing behind the front, on r (or x) in [R0, R0 + 1] m. "cartesian_2d"
// is the planar twin of the r-z mesh (same cells, so the same time step).
std::string dusty_shock_deck(const std::string& geometry, double r0) {
  char mesh[400];
  if (geometry == "axisymmetric" || geometry == "cartesian_2d")
    std::snprintf(mesh, sizeof mesh,
                  "mesh: {dim: 2, geometry: %s, cells: [200, 4], block_cells: [50, 4], lower: [%.1f, 0.0], "
                  "upper: [%.1f, 0.02]}\nboundary: {y_lower: periodic, y_upper: periodic}\n",
                  geometry == "axisymmetric" ? "axisymmetric" : "cartesian", r0, r0 + 1.0);
  else
    std::snprintf(mesh, sizeof mesh,
                  "mesh: {dim: 1, geometry: %s, cells: [200], block_cells: [50], lower: [%.1f], upper: [%.1f]}\n",
                  geometry.c_str(), r0, r0 + 1.0);
  char shock[120];
  std::snprintf(shock, sizeof shock, "  shock: {mach: 1.5, position: %.1f}\n", r0 + 0.2);
  return std::string("problem: {t_end: 1.0e-3}\n") + mesh +
         "granular:\n  bins:\n    - {diameter: 10.0e-6, density: 2500.0, cv: 800.0}\n"
         "initial:\n  state: {T: 300.0, p: 1.0e5, bins: [{alpha: 1.0e-3}]}\n" +
         shock;
}

struct Profiles {
  std::vector<double> p, alpha;
};

Profiles dusty_shock_profiles(const std::string& geometry, double r0) {
  auto sim = gs::testing::make_simulation(dusty_shock_deck(geometry, r0));
  gs::testing::run_to(sim, 1.0e-3);
  const auto s = gs::take_snapshot(sim);
  Profiles out;
  for (const char* name : {"gas.p", "bin1.alpha"}) {
    const auto r = rays(s, name);
    auto& dst = name[0] == 'g' ? out.p : out.alpha;
    for (const auto& [x, v] : r[s.grid.dim == 1 ? 0 : 1]) dst.push_back(v);
  }
  return out;
}

// Sum |a - b| over sum |b - b_ahead|: the difference against the size of
// the disturbance.
double relative_l1(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, size = 0;
  for (size_t n = 0; n < a.size(); ++n) {
    diff += std::fabs(a[n] - b[n]);
    size += std::fabs(b[n] - b.back());
  }
  return diff / size;
}

}  // namespace

// At R0 = 1000 m the 0.5 m the front travels change the face area by 0.05 %
// and the hoop terms act at the L/R0 = 1e-3 level, so each curvilinear run
// must reproduce the planar profiles of gas pressure and particle volume
// fraction to within that order; at R0 = 1 m (measured alongside) the
// geometry is visible, which shows the comparison can tell. The r-z run is
// compared with a planar 2D run on the same cells: its time step is that of
// a 2D mesh, and against the 1D planar run the alpha difference was 3.4e-3
// at CFL 0.8, time-step error rather than geometry.
TEST(CurvilinearFarFromAxis, PlanarDustyShockReproduced) {
  for (const char* geometry : {"cylindrical", "spherical", "axisymmetric"}) {
    const std::string planar_geometry = std::string(geometry) == "axisymmetric" ? "cartesian_2d" : "cartesian";
    const auto planar = dusty_shock_profiles(planar_geometry, 1000.0);
    const auto far = dusty_shock_profiles(geometry, 1000.0);
    const auto near = dusty_shock_profiles(geometry, 1.0);
    const auto planar_near = dusty_shock_profiles(planar_geometry, 1.0);
    const double dp = relative_l1(far.p, planar.p), da = relative_l1(far.alpha, planar.alpha);
    const double dp_near = relative_l1(near.p, planar_near.p), da_near = relative_l1(near.alpha, planar_near.alpha);
    std::printf("dusty shock %-13s: relative L1 against planar at R0 = 1000 m: p %.2e alpha %.2e; at R0 = 1 m: "
                "p %.2e alpha %.2e\n",
                geometry, dp, da, dp_near, da_near);
    EXPECT_LT(dp, 3e-3) << geometry;
    EXPECT_LT(da, 3e-3) << geometry;
    EXPECT_GT(dp_near, 10 * dp) << geometry << ": the comparison does not see the geometry at R0 = 1 m";
  }
}

// A blast in a dusty gas on closed curvilinear domains: the gas mass and
// each bin's mass are conserved to round-off by the area-weighted
// divergence (the clip of negative bin mass, counted separately, stays 0).
TEST(CurvilinearConservation, DustyBlastKeepsEveryPhaseMass) {
  const std::string bins = "granular:\n  bins:\n    - {diameter: 10.0e-6, density: 2500.0, cv: 800.0}\n"
                           "    - {diameter: 80.0e-6, density: 1300.0, cv: 1000.0}\n";
  const std::string state = "initial:\n  state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.02}, {alpha: 0.1}]}\n"
                            "  regions:\n    - {shape: sphere, center: [0.0%s], radius: 0.05, energy: 2.0e4}\n";
  const std::string meshes[] = {
      "mesh: {dim: 1, geometry: spherical, cells: [200], block_cells: [50], lower: [0.0], upper: [1.0]}\n"
      "boundary: {x_lower: axis, x_upper: reflecting}\n",
      "mesh: {dim: 1, geometry: cylindrical, cells: [200], block_cells: [50], lower: [0.0], upper: [1.0]}\n"
      "boundary: {x_lower: axis, x_upper: reflecting}\n",
      "mesh: {dim: 2, geometry: axisymmetric, cells: [40, 40], block_cells: [20, 20], lower: [0.0, 0.0], upper: [1.0, 1.0]}\n"
      "boundary: {x_lower: axis, x_upper: reflecting, y_lower: reflecting, y_upper: reflecting}\n"};
  for (const auto& mesh : meshes) {
    char regions[400];
    std::snprintf(regions, sizeof regions, state.c_str(), mesh.find("dim: 2") != std::string::npos ? ", 0.0" : "");
    auto sim = gs::testing::make_simulation("problem: {t_end: 1.0}\n" + mesh + bins + regions);
    const auto& v = sim.layout();
    const auto start = sim.totals();
    for (int n = 0; n < 300; ++n) sim.advance_with_retry(sim.stable_dt());
    const auto end = sim.totals();
    const int comps[3] = {v.gas_density(), v.bin_density(0), v.bin_density(1)};
    for (int c : comps) {
      const double change = std::fabs(end[c] - start[c]) / start[c];
      std::printf("dusty blast %.40s... component %d: relative mass change %.2e after 300 steps\n", mesh.c_str(), c,
                  change);
      EXPECT_LT(change, 1e-12) << mesh << " component " << c;
    }
    EXPECT_EQ(sim.clipped_mass(), 0.0) << mesh;
  }
}
