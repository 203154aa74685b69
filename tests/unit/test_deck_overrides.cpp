// Command-line overrides reach every key of a deck: list entries, whole
// lists and sections as YAML flow values, scalars for one-entry lists, with
// the deck's validation and messages (issue: users' side, item 3).
#include <gtest/gtest.h>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/core/error.hpp"
#include "grainshock/io/output_dir.hpp"

namespace gs = grainshock;

namespace {

const char* kTwoBins =
    "problem: {name: cloud, t_end: 1e-4}\n"
    "mesh: {dim: 1, cells: [100], lower: [0], upper: [1]}\n"
    "granular:\n"
    "  bins:\n"
    "    - {name: coal, diameter: 10e-6, density: 1300}\n"
    "    - {name: rock, diameter: 40e-6, density: 2700}\n"
    "initial:\n"
    "  state: {T: 300, p: 1e5}\n"
    "  regions:\n"
    "    - {shape: box, lower: [0.4], upper: [0.6],\n"
    "       state: {T: 300, p: 1e5, bins: [{alpha: 1e-3}, {alpha: 1e-3}]}}\n";

gs::RunConfig config_with(const std::vector<std::string>& overrides) {
  gs::Deck deck = gs::Deck::from_string(kTwoBins, "deck.yaml", overrides);
  return gs::make_run_config(deck);
}

std::string error_with(const std::vector<std::string>& overrides) {
  try {
    config_with(overrides);
  } catch (const gs::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DeckOverrides, ListEntriesAndTheirKeys) {
  const auto cfg = config_with({"granular.bins[1].diameter=80e-6", "initial.regions[0].state.p=2e5",
                                "initial.regions[0].state.bins[1].alpha=5e-3", "mesh.cells[0]=200"});
  EXPECT_DOUBLE_EQ(cfg.granular.bins.mat[1].diameter, 80e-6);
  EXPECT_DOUBLE_EQ(cfg.granular.bins.mat[0].diameter, 10e-6);
  EXPECT_DOUBLE_EQ(cfg.initial.regions[0].state.gas.p, 2e5);
  EXPECT_DOUBLE_EQ(cfg.initial.regions[0].state.bin[1].alpha, 5e-3);
  EXPECT_EQ(cfg.grid.total_cells(0), 200);
}

TEST(DeckOverrides, WholeListsAndSectionsAsFlowValues) {
  const auto cfg = config_with({"granular.bins=[{diameter: 20e-6, density: 1000}, {diameter: 30e-6, density: 2000}]",
                                "initial.state={T: 250, p: 2e5}", "mesh.cells=[50]"});
  EXPECT_DOUBLE_EQ(cfg.granular.bins.mat[0].diameter, 20e-6);
  EXPECT_DOUBLE_EQ(cfg.granular.bins.mat[1].density, 2000);
  EXPECT_DOUBLE_EQ(cfg.initial.background.gas.p, 2e5);
  EXPECT_EQ(cfg.grid.total_cells(0), 50);
}

TEST(DeckOverrides, AScalarStandsForAOneEntryList) {
  EXPECT_EQ(config_with({"mesh.cells=100", "mesh.block_cells=25"}).grid.blocks[0], 4);
  // In the deck too; and in 2D the length check still applies.
  gs::Deck deck = gs::Deck::from_string(std::string(kTwoBins) + "numerics: {cfl: 0.4}\n", "deck.yaml",
                                        {"mesh.lower=0", "mesh.upper=2"});
  EXPECT_DOUBLE_EQ(gs::make_run_config(deck).grid.upper[0], 2.0);
  EXPECT_NE(error_with({"mesh.dim=2", "mesh.cells=100"}).find("mesh.cells: expected 2 entries"), std::string::npos);
}

TEST(DeckOverrides, ErrorsNameTheOverrideAndTheEntry) {
  auto has = [](const std::string& e, const std::string& text) {
    EXPECT_NE(e.find(text), std::string::npos) << e;
  };
  has(error_with({"granular.bins[1].diameter=abc"}),
      "command line override 'granular.bins[1].diameter=abc': granular.bins[1].diameter: expected a number > 0");
  has(error_with({"granular.bins[5].diameter=1e-5"}),
      "'granular.bins' has 2 entries in the deck; expected an index below 2");
  has(error_with({"granular.bins[0].diamter=1e-5"}), "unknown key; did you mean 'granular.bins[].diameter'?");
  has(error_with({"granular.bins[x].diameter=1"}), "expected a key path such as");
  has(error_with({"problem.name[0]=x"}), "unknown key");
  has(error_with({"mesh.cells[0]=abc"}), "mesh.cells[0]: expected a list of 1-3 integers");
  has(error_with({"granular.bins=[{diameter: 1e-5}]"}), "granular.bins[0].density: missing required key");
}

TEST(OutputDirTemplate, TimestampNameAndDeckKeys) {
  auto lookup = [](const std::string& key) -> std::string {
    if (key == "granular.bins[0].diameter") return "8e-05";
    if (key == "name") return "case/1";
    throw std::invalid_argument(key);
  };
  EXPECT_EQ(gs::expand_output_dir("out/{name}-{granular.bins[0].diameter}", lookup), "out/case_1-8e-05");
  const std::string stamped = gs::expand_output_dir("out/{timestamp}", lookup);
  EXPECT_EQ(stamped.size(), std::string("out/20261216-120000").size()) << stamped;
  EXPECT_EQ(gs::expand_output_dir("plain/dir", lookup), "plain/dir");
  // Through the deck: an unknown key is an input error on output.dir.
  try {
    config_with({"output.dir=out/{granular.bins[9].diameter}"});
    ADD_FAILURE();
  } catch (const gs::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output.dir: the template names '{granular.bins[9].diameter}'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(config_with({"output.dir=o/{name}-{granular.bins[1].diameter}"}).output.dir, "o/cloud-40e-6");
}
