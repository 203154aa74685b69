// Input that yaml-cpp or the schema alone would let through silently, or
// that used to end in a crash or an endless run: each refused with the
// file, line and key (issue: hardening).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/core/error.hpp"
#include "tests/support/deck_errors.hpp"

namespace gs = grainshock;

namespace {

const char* const kGood = grainshock::testing::kMinimalDeck1d;

const char* kGood2d =
    "problem: {t_end: 0.2}\n"
    "mesh: {dim: 2, cells: [16, 8], block_cells: [8, 4], lower: [0, 0], upper: [1, 0.5]}\n"
    "initial:\n"
    "  state: {rho: 1.0, p: 1.0}\n";

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return grainshock::testing::deck_error(yaml, overrides);
}

#define EXPECT_ERROR(yaml_or_error, text)                                         \
  do {                                                                            \
    const std::string e_ = (yaml_or_error);                                       \
    EXPECT_NE(e_.find(text), std::string::npos) << "message: '" << e_ << "'";     \
  } while (0)

}  // namespace

TEST(DeckHardening, DuplicateKeysAreRefusedWithBothLines) {
  const std::string e = error_of(std::string(kGood) + "gas: {gamma: 1.4}\ngas:\n  gamma: 1.3\n");
  EXPECT_ERROR(e, "deck.yaml:10: gas: duplicate key (first given at line 9)");
  EXPECT_ERROR(error_of(std::string(kGood) + "numerics: {cfl: 0.5, cfl: 0.9}\n"),
               "numerics.cfl: duplicate key");
  // In a list element.
  EXPECT_ERROR(error_of(std::string(kGood) +
                        "  regions: [{shape: box, shape: sphere, lower: [0], upper: [1], state: {rho: 1, p: 1}}]\n"),
               "initial.regions[0].shape: duplicate key");
}

TEST(DeckHardening, SecondDocumentAndNonScalarKeysAreInputErrors) {
  EXPECT_ERROR(error_of(std::string(kGood) + "---\nproblem: {t_end: 5}\n"),
               "deck.yaml:10: a second YAML document (after '---')");
  // A leading document marker alone is one document, and fine.
  EXPECT_EQ(error_of(std::string("---\n") + kGood), "");
  EXPECT_ERROR(error_of(std::string(kGood) + "? [a, b]\n: 1\n"), "deck.yaml:9: expected a plain key");
  EXPECT_ERROR(error_of(std::string(kGood) + "gas: {? {x: 1} : 2}\n"), "gas: expected a plain key");
}

TEST(DeckHardening, OverrideListElementErrorsNameTheOverride) {
  const std::string e = error_of(kGood, {"mesh.cells=[1, abc]"});
  EXPECT_ERROR(e, "command line override 'mesh.cells=[1, abc]': mesh.cells[1]");
  EXPECT_EQ(e.find("deck.yaml:1"), std::string::npos) << e;
}

TEST(DeckHardening, HiddenBoundsAreStatedInTheMessage) {
  EXPECT_ERROR(error_of(kGood, {"initial.state.u=1e308"}),
               "initial.state.u: expected a number, finite and of magnitude at most 1e300, got '1e308'");
  EXPECT_ERROR(error_of(kGood, {"initial.state.u=.nan"}), "finite and of magnitude at most 1e300, got '.nan'");
  EXPECT_ERROR(error_of(kGood, {"mesh.lower=[-1e305]"}), "mesh.lower[0]: expected a list of 1-3 numbers, finite and");
  // A stated bound is named alongside the hidden one.
  EXPECT_ERROR(error_of(kGood, {"initial.state.p=.inf"}),
               "initial.state.p: expected a number > 0, finite and of magnitude at most 1e300, got '.inf'");
  EXPECT_ERROR(error_of(kGood, {"initial.state.p=-5"}), "initial.state.p: expected a number > 0, got '-5'");
}

TEST(DeckHardening, DeckFilesThatAreNotDecks) {
  const auto dir = std::filesystem::temp_directory_path() / ("gs_deck_dir_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  try {
    gs::Deck::load(dir.string());
    ADD_FAILURE() << "a directory was read as a deck";
  } catch (const gs::InputError& e) {
    EXPECT_ERROR(std::string(e.what()), "is a directory");
  }
  std::filesystem::remove_all(dir);
  try {
    gs::Deck::load("/dev/zero");  // endless: must stop at the size cap
    ADD_FAILURE() << "/dev/zero was read as a deck";
  } catch (const gs::InputError& e) {
    EXPECT_ERROR(std::string(e.what()), "the deck is larger than 16 MiB");
  }
}

TEST(DeckHardening, MeshSizesThatOverflowInt) {
  // 131072^2 cells in 2^2-cell blocks: 2^32 blocks, which wrapped to 0 in 32 bits.
  EXPECT_ERROR(error_of(kGood2d, {"mesh.cells=[131072, 131072]", "mesh.block_cells=[2, 2]"}),
               "mesh.block_cells: expected at most 2147483647 blocks, got 4294967296");
  EXPECT_ERROR(error_of(kGood2d, {"mesh.cells=[131072, 131072]", "mesh.block_cells=[131072, 131072]"}),
               "cells per block including ghosts");
}

TEST(DeckHardening, RegionsAndShocksThatPaintNothing) {
  const std::string base = std::string(kGood2d) + "  regions:\n    - ";
  auto with_region = [&](const std::string& r) { return error_of(base + r + "\n"); };
  EXPECT_ERROR(with_region("{shape: box, lower: [0.5, 0.4], upper: [0.2, 0.5], state: {rho: 2, p: 1}}"),
               "initial.regions[0].upper: expected upper > lower in every dimension (dimension 0");
  EXPECT_ERROR(with_region("{shape: box, lower: [2, 0], upper: [3, 1], state: {rho: 2, p: 1}}"),
               "initial.regions[0]: the region covers no cell centre");
  EXPECT_ERROR(with_region("{shape: sphere, center: [5, 5], radius: 1, state: {rho: 2, p: 1}}"),
               "covers no cell centre");
  // Between cell centres (dx = 1/16): no centre in [0.0, 0.01).
  EXPECT_ERROR(with_region("{shape: box, lower: [0.0, 0.0], upper: [0.01, 0.5], state: {rho: 2, p: 1}}"),
               "covers no cell centre");
  EXPECT_ERROR(with_region("{shape: halfspace, axis: y, side: above, position: 0.6, state: {rho: 2, p: 1}}"),
               "covers no cell centre");
  // A sphere centred outside but reaching in is fine; so is a tiny sphere on a centre.
  EXPECT_EQ(with_region("{shape: sphere, center: [-0.1, 0.25], radius: 0.2, state: {rho: 2, p: 1}}"), "");
  EXPECT_EQ(with_region("{shape: sphere, center: [0.03125, 0.03125], radius: 0.001, state: {rho: 2, p: 1}}"), "");
  const std::string shock = std::string(kGood2d) + "  shock: {mach: 2, position: 1.5}\n";
  EXPECT_ERROR(error_of(shock), "initial.shock.position: expected a position inside the domain along x (0 < position < 1), got 1.5");
  EXPECT_ERROR(error_of(shock, {"initial.shock.axis=y", "initial.shock.position=0.7"}), "along y (0 < position < 0.5)");
}

TEST(DeckHardening, StepAndOutputBoundsThatNeverEnd) {
  EXPECT_ERROR(error_of(kGood, {"numerics.cfl=1e-300"}), "numerics.cfl: expected a number >= 0.01 and <= 1");
  EXPECT_ERROR(error_of(kGood, {"numerics.dt_max=1e-300"}), "numerics.dt_max: expected a bound that allows");
  EXPECT_ERROR(error_of(kGood, {"output.dt=1e-300"}), "output.dt: expected at most 100000 snapshots");
  EXPECT_EQ(error_of(kGood, {"numerics.dt_max=1e-6", "output.dt=1e-4"}), "");
}

TEST(DeckHardening, OutputNamesMustBeSafeFileNames) {
  EXPECT_ERROR(error_of(kGood, {"problem.name=<&\"x"}), "problem.name: expected a name of 1 to 200 letters");
  EXPECT_ERROR(error_of(kGood, {"problem.name=''"}), "problem.name: expected a name");
  EXPECT_ERROR(error_of(kGood, {"problem.name=.hidden"}), "not starting with '.'");
  EXPECT_ERROR(error_of(kGood, {"problem.name=" + std::string(201, 'a')}), "problem.name: expected a name");
  EXPECT_ERROR(error_of(kGood, {"output.basename=a/b"}), "output.basename: expected a name");
  EXPECT_ERROR(error_of(kGood, {"output.dir=out/" + std::string(256, 'd')}), "output.dir: expected a directory path");
  EXPECT_EQ(error_of(kGood, {"problem.name=case-1.5_b+c"}), "");
}

TEST(DeckHardening, AnUnclosedBracketIsReportedWhereItOpens) {
  const std::string e = error_of("problem: {t_end: 0.1}\nmesh:\n  dim: [1\n  cells: [100]\n");
  EXPECT_ERROR(e, "deck.yaml:3: not valid YAML: a bracket opened on this line is not closed");
  // A bracket inside a quoted string or a comment is not one.
  const std::string q = error_of("problem: {t_end: 0.1, name: 'a[b'}  # [x\nmesh:\n  dim: 1\n   cells: [100]\n");
  EXPECT_ERROR(q, "deck.yaml:4: not valid YAML: illegal map value");
}
