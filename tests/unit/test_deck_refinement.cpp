// Deck validation of block AMR (mesh.max_level, mesh.refine, mesh.adapt):
// each bad deck is refused naming the key and what was expected; good ones
// resolve to the zones and criteria they give.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/deck_errors.hpp"

namespace gs = grainshock;
using gs::testing::deck_error;

namespace {

const std::string kAmr =
    "problem: {t_end: 0.2}\n"
    "mesh:\n"
    "  dim: 2\n  cells: [32, 16]\n  block_cells: [8, 8]\n  lower: [0, 0]\n  upper: [2, 1]\n  max_level: 2\n"
    "  refine: [{shape: box, lower: [0, 0], upper: [2, 0.1], level: 2}]\n"
    "  adapt:\n"
    "    every: 3\n"
    "    criteria:\n"
    "      - {field: gas.rho, method: loehner, refine: 0.3, derefine: 0.1}\n"
    "      - {field: gas.p, method: gradient, refine: 100.0}\n"
    "initial:\n  state: {rho: 1.0, p: 1.0}\n";

}  // namespace

TEST(DeckRefinement, AGoodDeckResolvesZonesAndCriteria) {
  ASSERT_EQ(deck_error(kAmr), "");
  const auto cfg = gs::testing::run_config(kAmr);
  EXPECT_EQ(cfg.refinement.max_level, 2);
  ASSERT_EQ(cfg.refinement.zones.size(), 1u);
  EXPECT_EQ(cfg.refinement.zones[0].level, 2);
  EXPECT_EQ(cfg.refinement.every, 3);
  EXPECT_EQ(cfg.refinement.buffer, 2);
  ASSERT_EQ(cfg.refinement.criteria.size(), 2u);
  EXPECT_EQ(cfg.refinement.criteria[0].method, gs::IndicatorMethod::Loehner);
  EXPECT_EQ(cfg.refinement.criteria[1].method, gs::IndicatorMethod::Gradient);
  EXPECT_DOUBLE_EQ(cfg.refinement.criteria[1].derefine, 50.0);  // default: half the refine threshold
  EXPECT_EQ(cfg.refinement.criteria[0].max_level, 2);           // default: mesh.max_level
  const auto capped = gs::testing::run_config(kAmr, {"mesh.adapt.criteria[1].max_level=1"});
  EXPECT_EQ(capped.refinement.criteria[1].max_level, 1);
}

TEST(DeckRefinement, BadKeysAreRefusedWithWhatWasExpected) {
  auto has = [](const std::string& msg, const std::string& what) {
    return msg.find(what) != std::string::npos;
  };
  std::string e = deck_error(kAmr, {"mesh.block_cells=[5, 8]", "mesh.cells=[30, 16]"});
  EXPECT_TRUE(has(e, "mesh.block_cells") && has(e, "even number of cells per block")) << e;
  e = deck_error(kAmr, {"mesh.max_level=1"});
  EXPECT_TRUE(has(e, "mesh.refine[0].level") && has(e, "up to mesh.max_level = 1")) << e;
  e = deck_error(kAmr, {"mesh.max_level=0", "mesh.refine=[]"});
  EXPECT_TRUE(has(e, "mesh.adapt") && has(e, "mesh.max_level > 0")) << e;
  e = deck_error(kAmr, {"mesh.adapt.criteria=[{field: gas.T, refine: 1.0}]"});
  EXPECT_TRUE(has(e, "mesh.adapt.criteria[0].field") && has(e, "the deck has no particle bins")) << e;
  e = deck_error(kAmr, {"mesh.adapt.criteria=[{field: gas.rho, refine: 0.2, derefine: 0.3}]"});
  EXPECT_TRUE(has(e, "mesh.adapt.criteria[0].derefine") && has(e, "below the refine threshold")) << e;
  e = deck_error(kAmr, {"mesh.adapt.criteria=[{field: gas.rho, method: curvature, refine: 0.2}]"});
  EXPECT_TRUE(has(e, "mesh.adapt.criteria[0].method")) << e;
  e = deck_error(kAmr, {"mesh.adapt.criteria[0].max_level=3"});
  EXPECT_TRUE(has(e, "mesh.adapt.criteria[0].max_level") && has(e, "up to mesh.max_level = 2")) << e;
  e = deck_error(kAmr, {"mesh.adapt.criteria=[]"});
  EXPECT_TRUE(has(e, "mesh.adapt.criteria") && has(e, "at least one criterion")) << e;
  e = deck_error(kAmr, {"mesh.adapt.buffer=9"});
  EXPECT_TRUE(has(e, "mesh.adapt.buffer") && has(e, "at most the cells per block")) << e;
  e = deck_error(kAmr, {"mesh.refine=[{shape: box, lower: [0], upper: [1], level: 1}]"});
  EXPECT_TRUE(has(e, "mesh.refine[0].lower") && has(e, "2 entries")) << e;
  e = deck_error(kAmr, {"mesh.refine=[{shape: sphere, center: [0, 0], level: 1}]"});
  EXPECT_TRUE(has(e, "mesh.refine[0].radius")) << e;
  e = deck_error(kAmr, {"mesh.max_level=13"});
  EXPECT_TRUE(has(e, "mesh.max_level")) << e;
}

// A deck with bins knows their fields.
TEST(DeckRefinement, BinFieldsNeedTheBins) {
  const std::string bins = kAmr + "granular:\n  bins: [{diameter: 1.0e-5, density: 2500.0}]\n";
  EXPECT_EQ(deck_error(bins, {"mesh.adapt.criteria=[{field: bin1.alpha, method: value, refine: 1e-4}]"}), "");
  EXPECT_EQ(deck_error(bins, {"mesh.adapt.criteria=[{field: solid.alpha_total, refine: 0.3}]"}), "");
  const std::string e = deck_error(bins, {"mesh.adapt.criteria=[{field: bin2.alpha, refine: 1e-4}]"});
  EXPECT_NE(e.find("bin1.alpha .. bin1.alpha"), std::string::npos) << e;
}
