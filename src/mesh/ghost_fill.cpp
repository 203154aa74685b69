#include "grainshock/mesh/ghost_fill.hpp"

#include "grainshock/mesh/cell_policy.hpp"

namespace grainshock {

void fill_ghosts(const FieldView& U, const Mesh& mesh, const GhostComponentRules& rules) {
  const BlockGrid& g = mesh.grid();
  FillGhostCells fill{U, g, mesh.boundary(), rules, mesh.geometry(), mesh.neighbors(), static_cast<int>(U.extent(1)),
                      false};
  Kokkos::parallel_for("mesh::fill_ghost_cells", all_cells(g), fill);
  if (!mesh.multilevel()) return;
  fill.prolong_pass = true;
  Kokkos::parallel_for("mesh::prolong_ghost_cells", all_cells(g), fill);
}

}  // namespace grainshock
