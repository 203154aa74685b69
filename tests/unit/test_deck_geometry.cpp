// Deck validation of curvilinear meshes and charges: each bad deck is
// refused naming the key and what was expected; good ones resolve.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/deck_errors.hpp"

namespace gs = grainshock;
using gs::testing::deck_error;

namespace {

const std::string kSpherical =
    "problem: {t_end: 0.2}\n"
    "mesh: {dim: 1, geometry: spherical, cells: [100], lower: [0.0], upper: [1.0]}\n"
    "boundary: {x_lower: axis}\n"
    "initial:\n  state: {rho: 1.0, p: 1.0}\n";

}  // namespace

TEST(DeckGeometry, CurvilinearMeshesNeedTheirDimensionRadiusAndAxis) {
  EXPECT_EQ(deck_error(kSpherical), "");
  EXPECT_NE(deck_error(kSpherical, {"mesh.geometry=axisymmetric"}).find("needs mesh.dim = 2"), std::string::npos);
  EXPECT_NE(deck_error(kSpherical, {"mesh.lower=[-0.5]"}).find("expected mesh.lower[0] >= 0"), std::string::npos);
  EXPECT_NE(deck_error(kSpherical, {"boundary.x_lower=outflow"}).find("expected axis"), std::string::npos);
  EXPECT_NE(deck_error(kSpherical, {"mesh.lower=[0.5]", "boundary.x_lower=periodic", "boundary.x_upper=periodic"})
                .find("the radius cannot be periodic"),
            std::string::npos);
  // 'axis' only where r = 0 is on the mesh.
  EXPECT_NE(deck_error(kSpherical, {"mesh.geometry=cartesian"}).find("'axis' is the face r = 0"), std::string::npos);
  EXPECT_NE(deck_error(kSpherical, {"mesh.lower=[0.5]"}).find("'axis' is the face r = 0"), std::string::npos);
  EXPECT_NE(deck_error(kSpherical, {"boundary.x_upper=axis"}).find("'axis' is the face r = 0"), std::string::npos);
  EXPECT_NE(deck_error(kSpherical, {"mesh.geometry=conical"}).find("mesh.geometry"), std::string::npos);
}

TEST(DeckGeometry, ChargesAreRefusedWhenTheyCannotDepositTheirEnergy) {
  const std::string charge = kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.05, energy: 10.0}\n";
  EXPECT_EQ(deck_error(charge), "");
  const std::string negative = kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.05, energy: -1.0}\n";
  EXPECT_NE(deck_error(negative).find("initial.regions[0].energy"), std::string::npos) << deck_error(negative);
  const std::string tiny = kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.004, energy: 1.0}\n";
  EXPECT_NE(deck_error(tiny).find("covers no cell centre"), std::string::npos) << deck_error(tiny);
  const std::string outside = kSpherical + "  regions:\n    - {shape: sphere, center: [3.0], radius: 0.5, tnt_mass: 0.1}\n";
  EXPECT_NE(deck_error(outside).find("covers no cell centre"), std::string::npos) << deck_error(outside);
  const std::string both = kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.05, energy: 1.0, tnt_mass: 1.0}\n";
  EXPECT_NE(deck_error(both).find("at most one of 'energy' and 'tnt_mass'"), std::string::npos);
  const std::string state_and_energy =
      kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.05, energy: 1.0, state: {rho: 2.0, p: 2.0}}\n";
  EXPECT_NE(deck_error(state_and_energy).find("give a state or an energy, not both"), std::string::npos);
  const std::string neither = kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.05}\n";
  EXPECT_NE(deck_error(neither).find("a region needs a state, or an energy or tnt_mass"), std::string::npos);
}

// The deposited energy density times the painted cells' curvilinear
// volume is the charge's energy; a TNT mass counts 4.184 MJ/kg.
TEST(DeckGeometry, ChargeEnergyDensityHoldsTheChargeEnergy) {
  const std::string charge = kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], radius: 0.05, tnt_mass: 0.09}\n";
  const auto cfg = gs::testing::run_config(charge);
  ASSERT_EQ(cfg.initial.regions.size(), 1u);
  const auto& r = cfg.initial.regions[0];
  EXPECT_TRUE(r.deposit);
  // Five cells of 0.01 m: the ball of radius 0.05 m exactly.
  const double volume = 4.0 / 3.0 * 3.14159265358979323846 * std::pow(0.05, 3);
  EXPECT_NEAR(r.energy_density * volume, 0.09 * 4.184e6, 1e-9 * 0.09 * 4.184e6);
}

// A pocket of gas at a given state holding a charge's energy (the thesis'
// charge model): its radius follows from p V / (gamma - 1) = E.
TEST(DeckGeometry, PocketRadiusFollowsFromItsEnergy) {
  const std::string pocket =
      kSpherical + "  regions:\n    - {shape: sphere, center: [0.0], tnt_mass: 0.09, state: {T: 4020.0, p: 1.38e9}}\n";
  const auto cfg = gs::testing::run_config(pocket, {"gas.gamma=1.2", "mesh.upper=[0.5]", "mesh.cells=[1000]"});
  const auto& r = cfg.initial.regions[0];
  EXPECT_FALSE(r.deposit);
  const double E = 0.09 * 4.184e6, V = 4.0 / 3.0 * 3.14159265358979323846 * std::pow(r.radius, 3);
  EXPECT_NEAR(1.38e9 * V / 0.2, E, 1e-9 * E);
  EXPECT_NEAR(r.radius, 0.02349, 1e-4);  // the thesis' 0.02366 m holds 1.6 % more (Sec. 6.2)
  const std::string off_axis_rz =
      "problem: {t_end: 0.2}\n"
      "mesh: {dim: 2, geometry: axisymmetric, cells: [10, 10], lower: [0.0, 0.0], upper: [1.0, 1.0]}\n"
      "boundary: {x_lower: axis}\n"
      "initial:\n  state: {rho: 1.0, p: 1.0}\n"
      "  regions:\n    - {shape: sphere, center: [0.5, 0.5], energy: 10.0, state: {rho: 1.0, p: 10.0}}\n";
  EXPECT_NE(deck_error(off_axis_rz).find("centre on the axis"), std::string::npos) << deck_error(off_axis_rz);
}
