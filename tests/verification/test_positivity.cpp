// Density and pressure stay positive through a 1.38e8 pressure ratio.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

TEST(Positivity, BlastTubeStaysPositiveEveryStep) {
  for (const char* integrator : {"ssprk3", "rk4"}) {
    gs::Deck deck = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/blast_tube_1d.yaml",
                                   {"mesh.cells=[400]", "mesh.block_cells=[50]", "problem.t_end=1.0e-4",
                                    std::string("numerics.integrator=") + integrator,
                                    std::string("numerics.cfl=") + (std::string(integrator) == "rk4" ? "0.5" : "0.8")});
    gs::Simulation sim(gs::make_run_config(deck));
    double min_rho = 1e300, min_p = 1e300;
    gs::testing::run_to(sim, 1.0e-4, [&](gs::Simulation& s) {
      const auto snap = gs::take_snapshot(s);
      const auto& rho = snap.values[gs::testing::field_index(snap, "gas.rho")];
      const auto& p = snap.values[gs::testing::field_index(snap, "gas.p")];
      for (size_t o = 0; o < rho.size(); ++o) {
        ASSERT_GT(rho[o], 0.0) << "step " << s.step();
        ASSERT_GT(p[o], 0.0) << "step " << s.step();
        ASSERT_TRUE(std::isfinite(rho[o]) && std::isfinite(p[o]));
      }
      min_rho = std::min(min_rho, *std::min_element(rho.begin(), rho.end()));
      min_p = std::min(min_p, *std::min_element(p.begin(), p.end()));
    });
    // The blast front must have left the driver region and travelled far.
    const auto snap = gs::take_snapshot(sim);
    const auto& p = snap.values[gs::testing::field_index(snap, "gas.p")];
    double front = 0;
    for (size_t o = 0; o < p.size(); ++o)
      if (p[o] > 1e3) front = std::max(front, gs::testing::snapshot_center(snap, o, 0));
    std::printf("%s: %ld steps, min rho %.3e, min p %.3e, front at %.4f m\n", integrator, sim.step(), min_rho, min_p,
                front);
    EXPECT_GT(front, 0.1);
  }
}

// Where a Runge-Kutta stage leaves a bin's mass negative the clip adds it
// back; history's solid.clipped_mass must be the mass the step added, which
// is the stage's clip times the weight later stages keep of that stage's
// state (SSP-RK3: 1/6, 2/3, 1; RK4: only the last stage). A dense disc in a
// periodic box clips at its trailing edge: bin mass minus the clipped mass
// stays at its initial value to round-off. (Summing the stages' clips
// instead overstated it by ~15 % here: 6e-8 of the bin mass.)
TEST(Positivity, ClippedMassIsWhatTheStepAdded) {
  const std::string deck = gs::testing::advected_dusty_disc_deck(
      "mesh: {dim: 2, cells: [64, 64], block_cells: [16, 16], lower: [0, 0], upper: [1, 1]}", 0.1);
  auto sim = gs::testing::make_simulation(deck);
  const int bin = sim.layout().bin_density(0);
  const double m0 = sim.totals()[bin];
  double worst = 0;
  gs::testing::run_to(sim, 0.1, [&](gs::Simulation& s) {
    worst = std::max(worst, std::fabs(s.totals()[bin] - m0 - s.clipped_mass()) / m0);
  });
  std::printf("clipped %.3e of %.3e kg/m; |bin mass - initial - clipped| / initial <= %.2e\n", sim.clipped_mass(), m0,
              worst);
  EXPECT_GT(sim.clipped_mass(), 1e-9 * m0);  // the clip acted
  EXPECT_LT(worst, 1e-13);
}
