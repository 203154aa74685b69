#pragma once
// The message a deck (YAML text plus overrides) is refused with, for tests
// of deck validation; "" if it builds a run configuration.
#include <string>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/core/error.hpp"

namespace grainshock::testing {

// The smallest valid deck: 1D, 100 cells, one gas state.
inline const char* const kMinimalDeck1d =
    "problem: {t_end: 0.2}\n"
    "mesh:\n"
    "  dim: 1\n"
    "  cells: [100]\n"
    "  lower: [0.0]\n"
    "  upper: [1.0]\n"
    "initial:\n"
    "  state: {rho: 1.0, p: 1.0}\n";

// The run configuration of a deck given as text (InputError where refused).
inline RunConfig run_config(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  Deck deck = Deck::from_string(yaml, "deck.yaml", overrides);
  return make_run_config(deck);
}

inline std::string deck_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    Deck deck = Deck::from_string(yaml, "deck.yaml", overrides);
    make_run_config(deck);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace grainshock::testing
