// Mixture closures of several ideal gases (physics/gas/species_set.hpp) and
// HLLC with a different gamma on each side.
#include <gtest/gtest.h>

#include <cmath>

#include "grainshock/physics/gas/hllc.hpp"
#include "grainshock/physics/gas/species_set.hpp"

namespace gas = grainshock::gas;

namespace {

gas::SpeciesSet helium_nitrogen() {
  gas::SpeciesSet s;
  s.n = 2;
  s.gamma[0] = 1.4, s.molar_mass[0] = 0.0280134, s.viscosity[0] = 1.79e-5, s.conductivity[0] = 0.0258;
  s.gamma[1] = 1.6667, s.molar_mass[1] = 0.0040026, s.viscosity[1] = 1.99e-5, s.conductivity[1] = 0.1513;
  for (int i = 0; i < 2; ++i) s.R[i] = gas::kUniversalGasConstant / s.molar_mass[i];
  return s;
}

}  // namespace

// c_v and R are mass-weighted (Dalton); 1/(gamma-1) = c_v/R, worked by hand.
TEST(GasMixture, MassWeightedGasConstantAndHeatCapacity) {
  const auto s = helium_nitrogen();
  const double Y[2] = {0.3, 0.7};
  const double R = 0.3 * 296.8050 + 0.7 * 2077.2653;
  const double cv = 0.3 * 296.8050 / 0.4 + 0.7 * 2077.2653 / 0.6667;
  EXPECT_NEAR(gas::mixture_gas_constant(s, Y), R, 1e-3);
  EXPECT_NEAR(gas::mixture_energy_factor(s, Y), cv / R, 1e-6);
  const gas::IdealGas m = gas::mixture_gas(s, Y);
  EXPECT_NEAR(m.gamma, 1.0 + R / cv, 1e-6);
  // A pure species is that species.
  const double pure[2] = {0.0, 1.0};
  EXPECT_NEAR(gas::mixture_gas(s, pure).gamma, 1.6667, 1e-12);
  // One species returns its gas bit for bit.
  gas::SpeciesSet one = gas::single_gas(gas::IdealGas{1.3, 287.0});
  const double y1[1] = {1.0};
  EXPECT_EQ(gas::mixture_gas(one, y1).gamma, 1.3);
  EXPECT_EQ(gas::mixture_gas(one, y1).R, 287.0);
}

// Wilke's rule: a pure gas gives its own value, a mixture of two identical
// gases gives that value for any composition, and 50/50 by mass of N2 and
// He (mole fractions 0.12502, 0.87498) gives, worked by hand from
// Phi_NHe = 0.31330 and Phi_HeN = 2.43772, 2.0366e-5 Pa s: above both
// pure values, as a light-heavy pair's viscosity is (He-Ar and He-N2 both
// show such a maximum).
TEST(GasMixture, WilkeRuleLimits) {
  const auto s = helium_nitrogen();
  const double n2[2] = {1.0, 0.0}, he[2] = {0.0, 1.0}, mix[2] = {0.5, 0.5};
  EXPECT_NEAR(gas::wilke_mixture_property(s, n2, s.viscosity), 1.79e-5, 1e-18);
  EXPECT_NEAR(gas::wilke_mixture_property(s, he, s.conductivity), 0.1513, 1e-15);
  const double mu = gas::wilke_mixture_property(s, mix, s.viscosity);
  EXPECT_NEAR(mu, 2.0366e-5, 1e-9);
  gas::SpeciesSet twins = s;
  twins.viscosity[1] = twins.viscosity[0];
  twins.molar_mass[1] = twins.molar_mass[0];
  const double y[2] = {0.2, 0.8};
  EXPECT_NEAR(gas::wilke_mixture_property(twins, y, twins.viscosity), 1.79e-5, 1e-18);
  double Y[2];
  const double extra[1] = {0.25};
  gas::complete_mass_fractions(2, extra, Y);
  EXPECT_DOUBLE_EQ(Y[0], 0.75);
  EXPECT_DOUBLE_EQ(Y[1], 0.25);
}

// Uniform p and u across a gamma and density jump: HLLC's mass flux is the
// upwind density times u, its momentum flux rho u^2 + p, and its energy
// flux (p/(gamma-1) + rho u^2/2 + p) u with the upwind side's gamma.
TEST(GasMixture, HllcCarriesAMaterialInterfaceAtUniformPressure) {
  const gas::IdealGas he{1.6667, 2077.2653}, n2{1.4, 296.805};
  for (const double u : {120.0, -80.0}) {
    gas::GasPrimitive L, R;
    L.rho = 0.16, L.u[0] = u, L.p = 1e5;
    R.rho = 1.12, R.u[0] = u, R.p = 1e5;
    gas::GasFlux f;
    gas::InterfaceState face;
    gas::hllc_flux(he, n2, L, R, 0, f, face);
    const bool from_left = u > 0;
    const double rho = from_left ? L.rho : R.rho;
    const double gamma = from_left ? he.gamma : n2.gamma;
    EXPECT_NEAR(f.mass, rho * u, 1e-12 * std::fabs(rho * u));
    EXPECT_NEAR(f.momentum[0], rho * u * u + 1e5, 1e-9);
    EXPECT_NEAR(f.energy, (1e5 / (gamma - 1) + 0.5 * rho * u * u + 1e5) * u, 1e-9 * std::fabs(f.energy));
    EXPECT_NEAR(face.un, u, 1e-12 * std::fabs(u));
    EXPECT_NEAR(face.p, 1e5, 1e-7);
  }
}
