#pragma once
// What a run is about to do, printed once at start-up: version, backend and
// threads, mesh, particle bins, output directory and deck.
#include <string>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"

namespace grainshock {

// Needs Kokkos initialised (it names the backend and its thread count).
std::string startup_banner(const RunConfig& cfg, const Deck& deck);

}  // namespace grainshock
