#pragma once
// Decks shared by the one-level and the AMR verification tests: the
// translating alpha jumps of the pressure-equilibrium tests (two bins at the
// gas velocity, uniform p and T) and the periodic shear layer of the
// conservation tests. `mesh` holds the deck's mesh and boundary lines.
#include <string>

namespace grainshock::testing {

inline const char* const kEquilibriumBins =
    "granular:\n"
    "  bins:\n"
    "    - {diameter: 50.0e-6, density: 2500.0, cv: 800.0}\n"
    "    - {diameter: 200.0e-6, density: 1000.0, cv: 1500.0}\n";

// 1D: boxes of both bins and of bin 2 alone moving at 10 m/s.
inline std::string translating_jumps_1d_deck(const std::string& mesh) {
  return std::string("problem: {t_end: 1.0}\n") + mesh + kEquilibriumBins +
         "initial:\n"
         "  state: {T: 300.0, p: 1.0e5, u: 10.0}\n"
         "  regions:\n"
         "    - {shape: box, lower: [0.2], upper: [0.6], state: {T: 300.0, p: 1.0e5, u: 10.0,"
         " bins: [{alpha: 0.2, u: 10.0}, {alpha: 0.1, u: 10.0}]}}\n"
         "    - {shape: box, lower: [0.5], upper: [0.8], state: {T: 300.0, p: 1.0e5, u: 10.0,"
         " bins: [{alpha: 0.0}, {alpha: 0.35, u: 10.0}]}}\n";
}

// 2D: discs of both bins and of bin 2 alone moving at (10, 10) m/s.
inline std::string translating_discs_2d_deck(const std::string& mesh) {
  return std::string("problem: {t_end: 1.0}\n") + mesh + kEquilibriumBins +
         "initial:\n"
         "  state: {T: 300.0, p: 1.0e5, u: 10.0, v: 10.0}\n"
         "  regions:\n"
         "    - {shape: sphere, center: [0.5, 0.5], radius: 0.3, state: {T: 300.0, p: 1.0e5, u: 10.0,"
         " v: 10.0, bins: [{alpha: 0.2, u: 10.0, v: 10.0}, {alpha: 0.1, u: 10.0, v: 10.0}]}}\n"
         "    - {shape: sphere, center: [0.4, 0.6], radius: 0.12, state: {T: 300.0, p: 1.0e5, u: 10.0,"
         " v: 10.0, bins: [{alpha: 0.0}, {alpha: 0.4, u: 10.0, v: 10.0}]}}\n";
}

// The initial section of the periodic shear layer with a dense disc.
inline const char* const kShearLayerInitial =
    "initial:\n"
    "  state: {rho: 1.0, p: 2.5, u: -0.5}\n"
    "  regions:\n"
    "    - {shape: box, lower: [0, 0.25], upper: [1, 0.75], state: {rho: 2.0, p: 2.5, u: 0.5, v: 0.05}}\n"
    "    - {shape: sphere, center: [0.3, 0.4], radius: 0.1, state: {rho: 4.0, p: 10.0}}\n";

}  // namespace grainshock::testing
