// Deck validation of several gases (gas.species, mass_fractions): each bad
// deck is refused naming the file, the key and what was expected; a good
// one resolves to the species with the default first.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/deck_errors.hpp"

namespace gs = grainshock;
using gs::testing::deck_error;

namespace {

std::string two_gas_deck(const std::string& gas_extra, const std::string& region_fractions) {
  return "problem: {t_end: 1.0e-4}\n"
         "mesh: {dim: 1, cells: [100], lower: [0.0], upper: [1.0]}\n"
         "gas:\n"
         "  species:\n"
         "    - {name: N2, gamma: 1.4, molecular_weight: 0.0280134}\n"
         "    - {name: He, gamma: 1.6667, molecular_weight: 0.0040026, viscosity: 1.99e-5}\n" +
         gas_extra +
         "initial:\n"
         "  state: {T: 300.0, p: 1.0e5}\n"
         "  regions: [{shape: halfspace, axis: x, side: below, position: 0.5,\n"
         "             state: {T: 300.0, p: 1.0e6, mass_fractions: " + region_fractions + "}}]\n";
}

bool has(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

}  // namespace

TEST(DeckSpecies, ResolvesTheDefaultSpeciesFirstAndEachStatesComposition) {
  const auto cfg = gs::testing::run_config(two_gas_deck("  default_species: He\n", "{N2: 0.25, He: 0.75}"));
  ASSERT_EQ(cfg.species.n, 2);
  EXPECT_EQ(cfg.species_names[0], "He");
  EXPECT_EQ(cfg.species_names[1], "N2");
  EXPECT_DOUBLE_EQ(cfg.species.gamma[0], 1.6667);
  EXPECT_DOUBLE_EQ(cfg.species.viscosity[0], 1.99e-5);
  EXPECT_DOUBLE_EQ(cfg.species.viscosity[1], 1.8e-5);  // gas.viscosity
  EXPECT_DOUBLE_EQ(cfg.eos.gamma, 1.6667);
  EXPECT_DOUBLE_EQ(cfg.initial.background.mass_fraction[0], 1.0);  // no mass_fractions: the default
  const auto& w = cfg.initial.regions[0].state;
  EXPECT_DOUBLE_EQ(w.mass_fraction[0], 0.75);
  EXPECT_DOUBLE_EQ(w.mass_fraction[1], 0.25);
  // rho from p and T with the mixture's R = sum Y_s R_s.
  const double R = 0.75 * gs::gas::kUniversalGasConstant / 0.0040026 + 0.25 * gs::gas::kUniversalGasConstant / 0.0280134;
  EXPECT_NEAR(w.gas.rho, 1.0e6 / (R * 300.0), 1e-12 * w.gas.rho);
}

TEST(DeckSpecies, RefusesUnknownNamesBadSumsAndAMissingDefault) {
  const std::string unknown = deck_error(two_gas_deck("  default_species: N2\n", "{He: 0.5, Ar: 0.5}"));
  EXPECT_TRUE(has(unknown, "deck.yaml:")) << unknown;
  EXPECT_TRUE(has(unknown, "initial.regions[0].state.mass_fractions.Ar")) << unknown;
  EXPECT_TRUE(has(unknown, "unknown species 'Ar'")) << unknown;
  EXPECT_TRUE(has(unknown, "N2, He")) << unknown;
  const std::string near = deck_error(two_gas_deck("  default_species: N2\n", "{Hе: 1.0}"));
  EXPECT_TRUE(has(near, "unknown species")) << near;

  const std::string sum = deck_error(two_gas_deck("  default_species: N2\n", "{He: 0.5, N2: 0.4}"));
  EXPECT_TRUE(has(sum, "initial.regions[0].state.mass_fractions")) << sum;
  EXPECT_TRUE(has(sum, "sum to 0.9, off by -0.1")) << sum;

  const std::string missing = deck_error(two_gas_deck("", "{He: 1.0}"));
  EXPECT_TRUE(has(missing, "gas.default_species is missing")) << missing;
  const std::string wrong = deck_error(two_gas_deck("  default_species: H2\n", "{He: 1.0}"));
  EXPECT_TRUE(has(wrong, "gas.default_species: expected one of gas.species (N2, He), got 'H2'")) << wrong;

  const std::string criterion = deck_error(two_gas_deck("  default_species: N2\n", "{He: 1.0}"),
                                          {"mesh.max_level=1", "mesh.block_cells=[10]",
                                           "mesh.adapt={every: 2, criteria: [{field: gas.Y_N2, refine: 0.3}]}"});
  EXPECT_TRUE(has(criterion, "expected gas.rho, gas.p, gas.Y_He")) << criterion;
  const std::string range = deck_error(two_gas_deck("  default_species: N2\n", "{He: 1.5}"));
  EXPECT_TRUE(has(range, "mass_fractions.He")) << range;
  EXPECT_TRUE(has(range, "<= 1")) << range;
}

TEST(DeckSpecies, RefusesOneGasKeysBesideSpeciesAndCompositionsWithoutThem) {
  const std::string both = deck_error(two_gas_deck("  default_species: N2\n  gamma: 1.3\n", "{He: 1.0}"));
  EXPECT_TRUE(has(both, "gas.gamma: give it per species in gas.species")) << both;
  const std::string twice = deck_error(
      "problem: {t_end: 1.0}\nmesh: {dim: 1, cells: [10], lower: [0.0], upper: [1.0]}\n"
      "gas: {species: [{name: A, gamma: 1.4, molecular_weight: 0.03}, {name: A, gamma: 1.3, molecular_weight: 0.02}],"
      " default_species: A}\ninitial: {state: {T: 300.0, p: 1.0e5}}\n");
  EXPECT_TRUE(has(twice, "gas.species[1].name: the name 'A' is given twice")) << twice;
  const std::string one_gas = deck_error(
      "problem: {t_end: 1.0}\nmesh: {dim: 1, cells: [10], lower: [0.0], upper: [1.0]}\n"
      "initial: {state: {T: 300.0, p: 1.0e5, mass_fractions: {He: 1.0}}}\n");
  EXPECT_TRUE(has(one_gas, "initial.state.mass_fractions: a gas composition needs several gases")) << one_gas;
  const std::string stray = deck_error(gs::testing::kMinimalDeck1d, {"gas.default_species=N2"});
  EXPECT_TRUE(has(stray, "gas.default_species: has no effect without gas.species")) << stray;
  // One gas keeps its defaults in the resolved deck.
  const auto cfg = gs::testing::run_config(gs::testing::kMinimalDeck1d);
  EXPECT_EQ(cfg.species.n, 1);
  EXPECT_DOUBLE_EQ(cfg.eos.gamma, 1.4);
}
