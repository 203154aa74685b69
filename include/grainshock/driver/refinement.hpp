#pragma once
// Where the mesh refines: the deck's refinement zones turned into block
// tree flags.
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/mesh/block_tree.hpp"
#include "grainshock/mesh/mesh.hpp"

namespace grainshock {

// Per block of `mesh`: +1 where a zone asks for a finer level than the
// block's, 0 elsewhere.
std::vector<int> zone_refinement_flags(const Mesh& mesh, const RefinementConfig& refinement);

// The root tree refined until every block meets the deck's zones.
BlockTree initial_tree(const RunConfig& config);

}  // namespace grainshock
