#include "grainshock/mesh/ghost_fill.hpp"

namespace grainshock {

void fill_ghosts(const FieldView& U, const Mesh& mesh, const GhostComponentRules& rules) {
  fill_ghosts(U, mesh, rules, AnyState{});
}

}  // namespace grainshock
