// The granular shock, contact and ejecta fronts of history.csv
// (diagnostics/blast_rays.hpp) on hand-painted states whose fronts are known:
// a compacted shell of radius 1 around a cavity of radius 0.6, a dust core at
// the centre, a column of ejecta above a surface. Deck refusals of the keys.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "grainshock/diagnostics/run_diagnostics.hpp"
#include "grainshock/driver/simulation.hpp"
#include "tests/support/deck_errors.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

double column(const gs::HistoryRow& h, const std::string& name) {
  for (size_t c = 0; c < h.names.size(); ++c)
    if (h.names[c] == name) return h.values[c];
  ADD_FAILURE() << "no history column " << name;
  return std::nan("");
}

gs::HistoryRow history_of(const std::string& deck) {
  auto sim = gs::testing::make_simulation(deck);
  return gs::history_row(sim, sim.config().output.edge_alpha, sim.config().output.shock_alpha);
}

const char* kBin = "granular:\n  bins: [{name: grit, diameter: 1.0e-4, density: 2000.0}]\n";

// Shell (alpha 0.4) from 0.6 to 1.0 around centre c, a dust core (alpha 0.5)
// inside r = 0.06, regolith (alpha 0.25, below the shock threshold 0.3)
// below y = 6 in 2D.
std::string shell_regions(const std::string& c, bool regolith) {
  std::string r = "  regions:\n";
  if (regolith)
    r += "    - {shape: box, lower: [0.0, 0.0], upper: [2.0, 6.0], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.25}]}}\n";
  r += "    - {shape: sphere, center: " + c + ", radius: 1.0, state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.4}]}}\n";
  r += "    - {shape: sphere, center: " + c + ", radius: 0.6, state: {T: 300.0, p: 1.0e5}}\n";
  r += "    - {shape: sphere, center: " + c + ", radius: 0.06, state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.5}]}}\n";
  return r;
}

}  // namespace

// 1D spherical, 100 cells of 0.02 m: the shock is the last shell cell
// (centre 0.99), the contact the last cavity cell (0.59), not the dust core
// at the centre (the smallest radius above edge_alpha, the old rule, gave 0.01).
TEST(BlastFronts, SphericalShellAroundACavityWithACore) {
  const std::string deck = std::string("problem: {t_end: 1.0}\n") +
                           "mesh: {dim: 1, geometry: spherical, cells: [100], lower: [0.0], upper: [2.0]}\n"
                           "boundary: {x_lower: axis}\n" + kBin +
                           "initial:\n  state: {T: 300.0, p: 1.0e5}\n" + shell_regions("[0.0]", false) +
                           "output: {shock_alpha: 0.3, edge_alpha: 1.0e-3}\n";
  const auto h = history_of(deck);
  EXPECT_DOUBLE_EQ(column(h, "granular_shock_radius"), 0.99);
  EXPECT_DOUBLE_EQ(column(h, "contact_radius"), 0.59);
}

// r-z, 40 x 160 cells of 0.05 m, shell centred on the axis at y = 4 (a cell
// face), regolith up to y = 6 and a column of ejecta (alpha 0.01) from 6 to
// 7 near the axis: along every ray the shock is within a cell of 1 and the
// contact within a cell of 0.6; the ejecta top is the last cell centre below
// 7 (0.975 above the surface).
TEST(BlastFronts, AxisymmetricShellAlongRaysAndEjectaAboveTheSurface) {
  const std::string deck =
      std::string("problem: {t_end: 1.0}\n") +
      "mesh: {dim: 2, geometry: axisymmetric, cells: [40, 160], block_cells: [20, 20], lower: [0.0, 0.0], "
      "upper: [2.0, 8.0]}\n"
      "boundary: {x_lower: axis}\n" + kBin + "initial:\n  state: {T: 300.0, p: 1.0e5}\n" +
      shell_regions("[0.0, 4.0]", true) +
      "    - {shape: box, lower: [0.0, 6.0], upper: [0.2, 7.0], state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.01}]}}\n"
      "output: {shock_alpha: 0.3, edge_alpha: 1.0e-3, blast_center: [0.0, 4.0], blast_rays: [-90, -45, 0, 30, 90],"
      " surface_height: 6.0}\n";
  const auto h = history_of(deck);
  const double dx = 0.05;
  for (const char* ray : {"-90", "-45", "0", "30", "90"}) {
    const double R = column(h, std::string("granular_shock_radius_") + ray + "deg");
    const double C = column(h, std::string("contact_radius_") + ray + "deg");
    std::printf("ray %4s deg: shock %.4f m, contact %.4f m\n", ray, R, C);
    EXPECT_GT(R, 1.0 - dx) << ray;
    EXPECT_LE(R, 1.0) << ray;
    EXPECT_GT(C, 0.6 - dx) << ray;
    EXPECT_LE(C, 0.6) << ray;
  }
  // Straight along the axis and the midplane the cells are those of the 1D case.
  EXPECT_DOUBLE_EQ(column(h, "granular_shock_radius_-90deg"), 0.975);
  EXPECT_DOUBLE_EQ(column(h, "contact_radius_0deg"), 0.575);
  EXPECT_DOUBLE_EQ(column(h, "ejecta_height"), 0.975);
}

// A dust haze (alpha 0.05) between 0.6 and 0.8 inside the shell: the cavity
// edge is where output.contact_alpha puts it, the haze's or the shell's.
TEST(BlastFronts, ContactThresholdSeparatesTheHazeFromTheShell) {
  const std::string deck =
      std::string("problem: {t_end: 1.0}\n") +
      "mesh: {dim: 1, geometry: spherical, cells: [100], lower: [0.0], upper: [2.0]}\n"
      "boundary: {x_lower: axis}\n" + kBin + "initial:\n  state: {T: 300.0, p: 1.0e5}\n  regions:\n"
      "    - {shape: sphere, center: [0.0], radius: 1.0, state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.4}]}}\n"
      "    - {shape: sphere, center: [0.0], radius: 0.8, state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.05}]}}\n"
      "    - {shape: sphere, center: [0.0], radius: 0.6, state: {T: 300.0, p: 1.0e5}}\n"
      "output: {shock_alpha: 0.3, edge_alpha: 1.0e-3}\n";
  EXPECT_DOUBLE_EQ(column(history_of(deck), "contact_radius"), 0.59);
  const std::string shell = deck.substr(0, deck.rfind('}')) + ", contact_alpha: 0.1}\n";
  EXPECT_DOUBLE_EQ(column(history_of(shell), "contact_radius"), 0.79);
  EXPECT_DOUBLE_EQ(column(history_of(shell), "granular_shock_radius"), 0.99);
}

// Before a front exists the columns say so: no shell, no shock, no contact.
TEST(BlastFronts, NoShellMeansNoFronts) {
  const std::string deck = std::string("problem: {t_end: 1.0}\n") +
                           "mesh: {dim: 1, geometry: spherical, cells: [50], lower: [0.0], upper: [1.0]}\n"
                           "boundary: {x_lower: axis}\n" + kBin +
                           "initial:\n  state: {T: 300.0, p: 1.0e5, bins: [{alpha: 0.25}]}\n"
                           "output: {shock_alpha: 0.3, edge_alpha: 1.0e-3}\n";
  const auto h = history_of(deck);
  EXPECT_TRUE(std::isnan(column(h, "granular_shock_radius")));
  EXPECT_TRUE(std::isnan(column(h, "contact_radius")));
}

TEST(BlastFronts, DeckRefusesRaysWhereTheyMeanNothing) {
  using gs::testing::deck_error;
  const std::string two_d = std::string("problem: {t_end: 1.0}\n") +
                            "mesh: {dim: 2, geometry: axisymmetric, cells: [8, 8], lower: [0.0, 0.0], upper: [1.0, 1.0]}\n"
                            "boundary: {x_lower: axis}\n" + kBin +
                            "initial:\n  state: {T: 300.0, p: 1.0e5}\n"
                            "output: {shock_alpha: 0.3, blast_center: [0.0, 0.5]}\n";
  EXPECT_EQ(deck_error(two_d), "");
  EXPECT_NE(deck_error(two_d, {"output.blast_center=[0.0]"}).find("output.blast_center: expected 2 coordinates"),
            std::string::npos);
  const std::string no_center = two_d.substr(0, two_d.find("output:")) + "output: {shock_alpha: 0.3}\n";
  EXPECT_NE(deck_error(no_center).find("output.blast_center: missing"), std::string::npos) << deck_error(no_center);
  EXPECT_NE(deck_error(two_d, {"output.blast_rays=[0, 45, 0]"}).find("expected distinct angles"), std::string::npos);
  EXPECT_NE(deck_error(two_d, {"output.blast_rays=[200]"}).find("output.blast_rays"), std::string::npos);
  EXPECT_NE(deck_error(two_d, {"output.shock_alpha=0", "output.blast_rays=[0]"}).find("needs output.shock_alpha > 0"),
            std::string::npos);
  EXPECT_NE(deck_error(two_d, {"output.contact_alpha=0.3"}).find("expected a fraction below output.shock_alpha"),
            std::string::npos);
  EXPECT_NE(deck_error(two_d, {"output.surface_height=2.0"}).find("expected a height inside the domain along y"),
            std::string::npos);
  const std::string gas_only = two_d.substr(0, two_d.find("granular:")) + two_d.substr(two_d.find("initial:"));
  EXPECT_NE(deck_error(gas_only).find("needs particle bins"), std::string::npos) << deck_error(gas_only);
  const std::string one_d = std::string("problem: {t_end: 1.0}\n") +
                            "mesh: {dim: 1, cells: [8], lower: [0.0], upper: [1.0]}\n" + kBin +
                            "initial:\n  state: {T: 300.0, p: 1.0e5}\n"
                            "output: {shock_alpha: 0.3}\n";
  EXPECT_EQ(deck_error(one_d), "");
  EXPECT_NE(deck_error(one_d, {"output.blast_rays=[0]"}).find("only on 2D meshes"), std::string::npos);
  EXPECT_NE(deck_error(one_d, {"output.surface_height=0.5"}).find("only on 2D meshes"), std::string::npos);
  const std::string three_d = std::string("problem: {t_end: 1.0}\n") +
                              "mesh: {dim: 3, cells: [4, 4, 4], lower: [0.0, 0.0, 0.0], upper: [1.0, 1.0, 1.0]}\n" +
                              kBin + "initial:\n  state: {T: 300.0, p: 1.0e5}\n"
                              "output: {shock_alpha: 0.3}\n";
  EXPECT_NE(deck_error(three_d).find("output.shock_alpha: expected 0 on a 3D mesh"), std::string::npos);
}
