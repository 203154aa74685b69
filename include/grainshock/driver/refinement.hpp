#pragma once
// Where the mesh refines: the deck's refinement zones turned into block
// tree flags.
#include <array>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/mesh/block_tree.hpp"
#include "grainshock/mesh/mesh.hpp"

namespace grainshock {

// Per block, per criterion: the indicator over the block (offset 13) and
// over its cells within the buffer of each face, edge and corner
// (mesh/refinement_indicator.hpp), on the host.
using BlockIndicators = std::vector<std::array<double, 27>>;

// Per block: +1 where a criterion exceeds its refine threshold in the block
// or in the buffer of a neighbour facing it (and the block is below the
// criterion's max_level), or a zone asks for a finer level; -1 where every
// criterion is below its derefine threshold there or the block is finer
// than its max_level, and no zone holds the block at its level; 0 otherwise.
std::vector<int> adaptation_flags(const Mesh& mesh, const RefinementConfig& refinement,
                                  const std::vector<BlockIndicators>& per_criterion);

// The root tree refined until every block meets the deck's zones (host
// only: no device memory, so the memory estimate can use it).
BlockTree initial_tree(const RunConfig& config);

}  // namespace grainshock
