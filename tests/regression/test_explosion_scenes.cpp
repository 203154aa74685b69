// Regression tests of the explosion scenes of thesis Ch. 6 (decks in
// inputs/), run in-process: what must hold on any adequate grid, and guards
// pinned to this code's own measured output (said where).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/diagnostics/run_diagnostics.hpp"
#include "grainshock/driver/simulation.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

gs::Simulation load(const std::string& deck, const std::vector<std::string>& overrides) {
  gs::Deck d = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/" + deck, overrides);
  return gs::Simulation(gs::make_run_config(d));
}

double column(const gs::HistoryRow& h, const std::string& name) {
  for (size_t c = 0; c < h.names.size(); ++c)
    if (h.names[c] == name) return h.values[c];
  ADD_FAILURE() << "no history column " << name;
  return std::nan("");
}

}  // namespace

// Sec. 6.2: the granular shock forms ahead of the contact, both move out, and
// R ~ t^n. The thesis' n -> 0.4; this code measures 0.351 over 1-9 ms at the
// deck's 400 cells (0.344 / 0.356 at 200 / 800; 0.349 over 0.5-3 ms here;
// 0.366 / 0.37 before the dense-packing flux displaced gas and entered the
// time step): a regression guard of +-10 % around the measured value, not a
// verification.
TEST(ExplosionScenes, SphericalGranularBlastFormsAGranularShock) {
  auto sim = load("granular_blast_1d_spherical.yaml", {});
  const double shock_alpha = sim.config().output.shock_alpha, edge = sim.config().output.edge_alpha;
  std::vector<double> t, R;
  double contact = 0;
  for (double target : {5e-4, 1e-3, 2e-3, 3e-3}) {
    gs::testing::run_to(sim, target);
    const auto h = gs::history_row(sim, edge, shock_alpha);
    const double r = column(h, "granular_shock_radius");
    contact = column(h, "contact_radius");
    std::printf("granular blast t = %.1f ms: granular shock %.4f m, contact %.4f m, retried steps %.0f\n",
                target * 1e3, r, contact, column(h, "retried_steps"));
    EXPECT_GT(r, contact);
    EXPECT_GT(contact, 0.02366);  // the contact has left the charge's surface
    t.push_back(target);
    R.push_back(r);
    EXPECT_EQ(column(h, "solid.clipped_mass"), 0.0);
  }
  const double n = std::log(R.back() / R.front()) / std::log(t.back() / t.front());
  std::printf("granular blast exponent over 0.5-3 ms: %.4f\n", n);
  EXPECT_NEAR(n, 0.35, 0.035);
}

// The spherical twin of the blast tube: the 1.1e8 pressure ratio expands
// through the axis and the hoop term with density and pressure positive
// (the run's admissibility check throws otherwise), and the outgoing shock
// weakens faster than the planar one, as spherical divergence must.
TEST(ExplosionScenes, SphericalBlastStaysPositiveAndWeakensFasterThanPlanar) {
  auto sphere = load("blast_sphere_1d.yaml", {});
  auto tube = load("blast_tube_1d.yaml", {});
  gs::testing::run_to(sphere, sphere.config().t_end);
  gs::testing::run_to(tube, tube.config().t_end);
  auto peak_pressure = [](gs::Simulation& s) {
    const auto snap = gs::take_snapshot(s);
    double p = 0;
    for (double v : gs::testing::field_values(snap, "gas.p")) p = std::max(p, v);
    return p;
  };
  const double ps = peak_pressure(sphere), pt = peak_pressure(tube);
  std::printf("blast at t = 0.2 ms: peak pressure spherical %.3e Pa, planar %.3e Pa\n", ps, pt);
  EXPECT_LT(ps, 0.1 * pt);
}

// Explosion products (gamma 1.2) against air (gamma 1.4), 1D spherical
// (inputs/blast_products_air_1d.yaml): the air shock leads the products-air
// contact, which overshoots and falls back (the fireball's edge); each
// gas's mass is conserved to round-off over spherical volumes until the
// shock reaches the outer face, and the mass fractions stay in [0, 1].
// The contact's largest radius is a regression guard (measured 0.409 m at
// 0.5 ms, 0.365 m at 1 ms).
TEST(ExplosionScenes, ProductsAgainstAirKeepTheirOwnGasBehindTheShock) {
  auto sim = load("blast_products_air_1d.yaml", {});
  const auto& v = sim.layout();
  const std::vector<double> before = sim.totals();
  double contact_max = 0, contact = 0, shock = 0;
  auto fronts = [&](gs::Simulation& s) {
    const auto snap = gs::take_snapshot(s);
    const auto& p = gs::testing::field_values(snap, "gas.p");
    const auto& y = gs::testing::field_values(snap, "gas.Y_products");
    contact = shock = 0;
    for (size_t o = 0; o < p.size(); ++o) {
      const double r = gs::testing::snapshot_center(snap, o, 0);
      if (p[o] > 1.1 * 101325.0) shock = std::max(shock, r);
      if (y[o] > 0.5) contact = std::max(contact, r);
      ASSERT_GE(y[o], -1e-12);
      ASSERT_LE(y[o], 1.0 + 1e-12);
    }
    contact_max = std::max(contact_max, contact);
  };
  for (const double t : {2.5e-4, 5.0e-4, 7.5e-4, 1.0e-3}) {
    gs::testing::run_to(sim, t);
    fronts(sim);
    std::printf("t = %.2e s: air shock at %.4f m, products-air contact at %.4f m\n", t, shock, contact);
    EXPECT_LT(contact, shock);
  }
  const std::vector<double> after = sim.totals();
  for (const int c : {v.gas_density(), v.gas_species_density(1)})
    EXPECT_NEAR(after[c], before[c], 1e-12 * before[c]) << "component " << c;
  EXPECT_GT(contact_max, contact + 0.02) << "the contact overshoots and falls back";
  EXPECT_NEAR(contact_max, 0.409, 0.03);
}

namespace {

// Least-squares slope of ln R against ln t.
double power_law_exponent(const std::vector<double>& t, const std::vector<double>& R) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    const double x = std::log(t[k]), y = std::log(R[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

// Sec. 6.3: the 2D axisymmetric subsurface explosion
// (inputs/subsurface_explosion_2d.yaml) at its default cells, the charge
// 3 m deep so the shock stays in the regolith over 20-80 ms. Independent
// expectations: far from the surface the granular shock is spherical, and
// both fronts grow with the exponent of the 1D spherical run of the same
// charge, grains and cells (within the 10 %; measured: shock 0.362
// at -45 and 0.372 at 0 degrees against 0.369, contact 0.369 and 0.362
// against 0.379). The sphericity bounds come from the charge itself,
// painted on cells as a cylinder two cells wide and four high (the shock
// 18 % farther along the axis at 4 ms in the deck's run): the axis bounds
// (measured 1.09 at 20 ms, 1.03 at 80 ms) are regression guards; the
// midplane must agree with 45 degrees within two cells.
TEST(ExplosionScenes, SubsurfaceExplosionShockIsNearlySphericalWithThe1DExponent) {
  const std::string deep = "[0.0,17.0]";
  auto rz = load("subsurface_explosion_2d.yaml", {"initial.regions[1].center=" + deep,
                                                   "mesh.refine[0].center=" + deep, "output.blast_center=" + deep});
  const double pocket = rz.config().initial.regions.at(1).radius;
  const double dx = 20.0 / 40 / 16;  // the finest cells
  char radius[64];
  std::snprintf(radius, sizeof radius, "initial.regions[0].radius=%.17g", pocket);
  auto sphere = load("granular_blast_1d_spherical.yaml",
                     {"mesh.upper=[5.0]", "mesh.cells=[160]", "mesh.block_cells=[32]", radius,
                      "output.contact_alpha=" + std::to_string(rz.config().output.contact_alpha)});
  ASSERT_DOUBLE_EQ(sphere.grid().dx[0], dx);
  const auto& o = rz.config().output;
  std::vector<double> t, shock_1d, contact_1d, axis, diagonal, midplane, contact_diagonal, contact_midplane;
  for (const double target : {0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08}) {
    gs::testing::run_to(rz, target);
    gs::testing::run_to(sphere, target);
    const auto h = gs::history_row(rz, o.edge_alpha, o.shock_alpha);
    const auto s = gs::history_row(sphere, o.edge_alpha, o.shock_alpha);
    t.push_back(target);
    shock_1d.push_back(column(s, "granular_shock_radius"));
    contact_1d.push_back(column(s, "contact_radius"));
    axis.push_back(column(h, "granular_shock_radius_-90deg"));
    diagonal.push_back(column(h, "granular_shock_radius_-45deg"));
    midplane.push_back(column(h, "granular_shock_radius_0deg"));
    contact_diagonal.push_back(column(h, "contact_radius_-45deg"));
    contact_midplane.push_back(column(h, "contact_radius_0deg"));
    std::printf("t = %.0f ms: shock 1D %.4f, axis %.4f, -45 %.4f, 0 %.4f m; contact 1D %.4f, -45 %.4f, 0 %.4f m; "
                "retried %.0f\n",
                target * 1e3, shock_1d.back(), axis.back(), diagonal.back(), midplane.back(), contact_1d.back(),
                contact_diagonal.back(), contact_midplane.back(), column(h, "retried_steps"));
    EXPECT_LT(axis.back() / diagonal.back(), 1.12);
    EXPECT_GE(axis.back() / diagonal.back(), 1.0 - 2 * dx / diagonal.back());
    EXPECT_NEAR(midplane.back(), diagonal.back(), 2 * dx);
    EXPECT_GT(contact_diagonal.back(), pocket);
    EXPECT_LT(contact_diagonal.back(), diagonal.back());
    EXPECT_LT(column(h, "solid.clipped_mass"), 1e-9 * column(h, "bin1.mass"));
  }
  EXPECT_LT(axis.back() / diagonal.back(), 1.06);
  const double n_1d = power_law_exponent(t, shock_1d), n_contact_1d = power_law_exponent(t, contact_1d);
  std::printf("exponents over 20-80 ms: shock 1D %.4f, axis %.4f, -45 %.4f, 0 %.4f; contact 1D %.4f, -45 %.4f, "
              "0 %.4f\n",
              n_1d, power_law_exponent(t, axis), power_law_exponent(t, diagonal), power_law_exponent(t, midplane),
              n_contact_1d, power_law_exponent(t, contact_diagonal), power_law_exponent(t, contact_midplane));
  // Not along the axis: the cylinder-shaped charge gives that ray its early
  // lead, which it loses (measured 0.328 against the 1D 0.369; reported).
  for (const auto* R : {&diagonal, &midplane}) EXPECT_NEAR(power_law_exponent(t, *R), n_1d, 0.1 * n_1d);
  for (const auto* R : {&contact_diagonal, &contact_midplane})
    EXPECT_NEAR(power_law_exponent(t, *R), n_contact_1d, 0.1 * n_contact_1d);
}
