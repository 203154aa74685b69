// Deck validation: each class of bad input is refused with the file, line,
// key and what was expected; good decks resolve with every default filled.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/core/deck_schema.hpp"
#include "grainshock/core/error.hpp"
#include "tests/support/deck_errors.hpp"

namespace gs = grainshock;

namespace {

const char* const kGood = grainshock::testing::kMinimalDeck1d;

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return grainshock::testing::deck_error(yaml, overrides);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(Deck, GoodDeckResolvesDefaults) {
  gs::Deck deck = gs::Deck::from_string(kGood, "deck.yaml");
  EXPECT_EQ(deck.string("numerics.limiter"), "minmod");
  EXPECT_EQ(deck.string("boundary.x_lower"), "outflow");
  EXPECT_FALSE(deck.has("initial.shock"));
  const auto cfg = gs::make_run_config(deck);
  // Defaults that depend on other keys (gas.gamma: only without gas.species)
  // are resolved with the configuration.
  EXPECT_DOUBLE_EQ(deck.real("gas.gamma"), 1.4);
  EXPECT_EQ(cfg.grid.cells[0], 100);
  EXPECT_EQ(cfg.output.basename, "run");
  const std::string resolved = deck.resolved_yaml();
  EXPECT_NE(resolved.find("cfl: 0.8"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("block_cells"), std::string::npos) << resolved;
  // The resolved deck is itself a valid deck that resolves to the same text.
  EXPECT_EQ(gs::Deck::from_string(resolved, "resolved.yaml").resolved_yaml(), resolved);
}

TEST(Deck, OverridesReplaceValuesAndAreNamedInErrors) {
  gs::Deck deck = gs::Deck::from_string(kGood, "deck.yaml", {"gas.gamma=1.67", "mesh.cells=[200]"});
  EXPECT_DOUBLE_EQ(deck.real("gas.gamma"), 1.67);
  EXPECT_EQ(deck.integers("mesh.cells")[0], 200);
  const std::string e = error_of(kGood, {"gas.gamma=fast"});
  EXPECT_NE(e.find("command line override 'gas.gamma=fast'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  const std::string u = error_of(kGood, {"gas.gama=1.3"});
  EXPECT_NE(u.find("did you mean 'gas.gamma'"), std::string::npos) << u;
  EXPECT_NE(error_of(kGood, {"no_equals_sign"}).find("expected section.key=value"), std::string::npos);
}

TEST(Deck, UnknownKeySuggestsClosest) {
  const std::string e = error_of(replace(kGood, "  cells: [100]", "  cels: [100]"));
  EXPECT_NE(e.find("deck.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("mesh.cels: unknown key; did you mean 'cells'?"), std::string::npos) << e;
  const std::string s = error_of(std::string(kGood) + "numerix: {cfl: 0.5}\n");
  EXPECT_NE(s.find("did you mean 'numerics'?"), std::string::npos) << s;
}

TEST(Deck, WrongTypeNamesExpected) {
  const std::string e = error_of(replace(kGood, "dim: 1", "dim: one"));
  EXPECT_NE(e.find("deck.yaml:3: mesh.dim: expected an integer >= 1 and <= 3, got 'one'"), std::string::npos) << e;
  // (A scalar is a list of one: tests/unit/test_deck_overrides.cpp.)
  const std::string l = error_of(replace(kGood, "cells: [100]", "cells: {n: 100}"));
  EXPECT_NE(l.find("mesh.cells: expected a list of 1-3 integers"), std::string::npos) << l;
  const std::string f = error_of(replace(kGood, "cells: [100]", "cells: [10.5]"));
  EXPECT_NE(f.find("mesh.cells[0]: expected a list"), std::string::npos) << f;
}

TEST(Deck, OutOfRangeNamesBounds) {
  const std::string e = error_of(std::string(kGood) + "numerics: {cfl: 1.5}\n");
  EXPECT_NE(e.find("numerics.cfl: expected a number >= 0.01 and <= 1, got '1.5'"), std::string::npos) << e;
  const std::string p = error_of(replace(kGood, "p: 1.0", "p: -1.0"));
  EXPECT_NE(p.find("initial.state.p: expected a number > 0"), std::string::npos) << p;
}

TEST(Deck, BadChoiceSuggestsClosest) {
  const std::string e = error_of(std::string(kGood) + "numerics: {limiter: minmood}\n");
  EXPECT_NE(e.find("expected one of: minmod, van_albada, none, got 'minmood'; did you mean 'minmod'?"),
            std::string::npos)
      << e;
}

TEST(Deck, MissingSectionAndKey) {
  const std::string s = error_of("problem: {t_end: 1.0}\ninitial: {state: {rho: 1, p: 1}}\n");
  EXPECT_NE(s.find("mesh: missing required section"), std::string::npos) << s;
  const std::string k = error_of(replace(kGood, "problem: {t_end: 0.2}", "problem: {name: x}"));
  EXPECT_NE(k.find("problem.t_end: missing required key (expected a number > 0)"), std::string::npos) << k;
}

TEST(Deck, ConsistencyBetweenKeys) {
  EXPECT_NE(error_of(replace(kGood, "lower: [0.0]", "lower: [0.0, 0.0]")).find("mesh.lower: expected 1 entries"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "cells: [100]", "cells: [100]\n  block_cells: [30]"))
                .find("mesh.block_cells: expected a divisor of mesh.cells"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "upper: [1.0]", "upper: [-1.0]")).find("expected upper > lower"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "{rho: 1.0, p: 1.0}", "{rho: 1.0, T: 300, p: 1.0}"))
                .find("give exactly one of 'rho' and 'T' (got both)"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kGood) + "boundary: {x_lower: periodic}\n").find("periodic must be set on both"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kGood) + "boundary: {x_lower: inflow}\n").find("inflow needs the section"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kGood) + "  regions: [{shape: box, state: {rho: 1, p: 1}}]\n")
                .find("initial.regions[0].lower: missing required key for shape 'box'"),
            std::string::npos);
}

TEST(Deck, MalformedYamlNamesLine) {
  const std::string e = error_of("problem: {t_end: 0.2\nmesh: [\n");
  EXPECT_NE(e.find("deck.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

TEST(Deck, ShockStateFollowsRankineHugoniot) {
  gs::Deck deck = gs::Deck::from_string(
      std::string(kGood) + "  shock: {mach: 2.0, position: 0.3}\n", "deck.yaml");
  const auto cfg = gs::make_run_config(deck);
  ASSERT_EQ(cfg.initial.regions.size(), 1u);
  // gamma 1.4, M 2: p2/p1 = 4.5, rho2/rho1 = 8/3.
  EXPECT_NEAR(cfg.initial.regions[0].state.gas.p, 4.5, 1e-12);
  EXPECT_NEAR(cfg.initial.regions[0].state.gas.rho, 8.0 / 3.0, 1e-12);
}

// docs/deck_keys.md is generated from the schema; it must be current.
TEST(Deck, KeyReferenceIsCurrent) {
  std::ifstream in(std::string(GRAINSHOCK_SOURCE_DIR) + "/docs/deck_keys.md");
  ASSERT_TRUE(in) << "docs/deck_keys.md missing: regenerate with build/bin/grainshock --keys > docs/deck_keys.md";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), gs::deck_reference_markdown())
      << "docs/deck_keys.md is stale: regenerate with build/bin/grainshock --keys > docs/deck_keys.md";
}

TEST(Deck, GranularInputErrors) {
  const std::string gran = std::string(kGood) + "granular:\n  bins:\n    - {diameter: 1.0e-5, density: 2500}\n";
  // A valid granular deck resolves with its defaults.
  gs::Deck deck = gs::Deck::from_string(gran + "  terms: {drag: false}\n", "deck.yaml");
  const auto cfg = gs::make_run_config(deck);
  EXPECT_EQ(cfg.granular.bins.n, 1);
  EXPECT_FALSE(cfg.granular.drag);
  EXPECT_TRUE(cfg.granular.heat_transfer);
  EXPECT_DOUBLE_EQ(cfg.granular.bins.mat[0].restitution, 0.9);
  // Volume fractions summing to the packing limit or beyond.
  const std::string packed = replace(gran, "{rho: 1.0, p: 1.0}", "{rho: 1.0, p: 1.0, bins: [{alpha: 0.7}]}");
  EXPECT_NE(error_of(packed).find("expected less than the packing limit 0.65"), std::string::npos) << error_of(packed);
  // A state listing the wrong number of bins.
  const std::string two = replace(gran, "{rho: 1.0, p: 1.0}", "{rho: 1.0, p: 1.0, bins: [{alpha: 0.1}, {alpha: 0.1}]}");
  EXPECT_NE(error_of(two).find("initial.state.bins: expected 1 entries (one per granular.bins entry), got 2"),
            std::string::npos)
      << error_of(two);
  // Unknown key inside a bin, bad range, missing required key.
  EXPECT_NE(error_of(replace(gran, "density: 2500", "densty: 2500")).find("did you mean 'density'?"), std::string::npos);
  EXPECT_NE(error_of(replace(gran, "diameter: 1.0e-5", "diameter: -1")).find("granular.bins[0].diameter: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(error_of(replace(gran, "diameter: 1.0e-5, ", "")).find("granular.bins[0].diameter: missing required key"),
            std::string::npos);
  std::string many = std::string(kGood) + "granular:\n  bins:\n";
  for (int l = 0; l < 17; ++l) many += "    - {diameter: 1.0e-5, density: 2500}\n";
  EXPECT_NE(error_of(many).find("expected at most 16 bins, got 17"), std::string::npos) << error_of(many);
  EXPECT_NE(error_of(gran + "  restitution: 0.9\n").find("granular.restitution: unknown key"), std::string::npos);
}
