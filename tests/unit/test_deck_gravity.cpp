// Deck validation of gravity and the hydrostatic initial gas: each bad deck
// is refused naming the key and what was expected; good ones resolve to the
// documented defaults.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/deck_errors.hpp"

namespace gs = grainshock;
using gs::testing::deck_error;

namespace {

const std::string kColumn =
    "problem: {t_end: 0.1}\n"
    "mesh: {dim: 2, cells: [4, 20], lower: [0.0, 1.0], upper: [0.1, 2.0]}\n"
    "boundary: {x_lower: periodic, x_upper: periodic, y_lower: reflecting, y_upper: reflecting}\n"
    "granular:\n  bins: [{diameter: 1.0e-5, density: 1300.0}]\n  terms: {gravity: true}\n  gravity: [0.0, -9.81]\n"
    "initial:\n  state: {T: 300.0, p: 1.0e5}\n";

}  // namespace

TEST(DeckGravity, HydrostaticGasIsTheDefaultUnderGravityReferencedAtTheFloor) {
  const auto on = gs::testing::run_config(kColumn);
  EXPECT_TRUE(on.initial.hydrostatic.on);
  EXPECT_EQ(on.initial.hydrostatic.reference[1], 1.0);  // mesh.lower
  EXPECT_EQ(on.initial.hydrostatic.g[1], -9.81);
  EXPECT_FALSE(gs::testing::run_config(kColumn, {"granular.terms.gravity=false"}).initial.hydrostatic.on);
  EXPECT_FALSE(gs::testing::run_config(kColumn, {"initial.hydrostatic=false"}).initial.hydrostatic.on);
  EXPECT_EQ(gs::testing::run_config(kColumn, {"initial.hydrostatic_reference=[0.0, 1.5]"}).initial.hydrostatic.reference[1], 1.5);
}

TEST(DeckGravity, HydrostaticGasRefusedWhereItCannotHold) {
  EXPECT_NE(deck_error(kColumn, {"granular.terms.gravity=false", "initial.hydrostatic=true"})
                .find("initial.hydrostatic: expected false: a hydrostatic gas needs granular.terms.gravity true"),
            std::string::npos);
  EXPECT_NE(deck_error(kColumn, {"boundary.y_lower=periodic", "boundary.y_upper=periodic"})
                .find("expected false: the mesh is periodic along y"),
            std::string::npos);
  EXPECT_EQ(deck_error(kColumn, {"boundary.y_lower=periodic", "boundary.y_upper=periodic", "initial.hydrostatic=false"}),
            "");
  EXPECT_NE(deck_error(kColumn, {"initial.hydrostatic_reference=[0.5]"})
                .find("initial.hydrostatic_reference: expected 2 entries (mesh.dim)"),
            std::string::npos);
  EXPECT_NE(deck_error(kColumn, {"initial.hydrostatic=false", "initial.hydrostatic_reference=[0.0, 1.5]"})
                .find("has no effect: initial.hydrostatic is false"),
            std::string::npos);
  EXPECT_NE(deck_error(kColumn, {"granular.gravity=[-9.81]"}).find("granular.gravity: expected 2 entries"),
            std::string::npos);
}
