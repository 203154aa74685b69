#include "grainshock/problems/initial_conditions.hpp"

#include "grainshock/mesh/block_reduction.hpp"

#include <string>

#include "grainshock/core/error.hpp"
#include "grainshock/mesh/cell_policy.hpp"

namespace grainshock {

void paint_initial_state(const FieldView& U, const BlockGrid& g, const BlockGeometry& geom, const VariableLayout& vars,
                         const gas::SpeciesSet& species, const BinSet& bins, const InitialCondition& ic) {
  Kokkos::View<Region*> regions("regions", ic.regions.size());
  auto host = Kokkos::create_mirror_view(regions);
  for (size_t r = 0; r < ic.regions.size(); ++r) {
    host(r) = ic.regions[r];
    const double volume = sum_in_block_order("problems::region_volume", g, PaintedVolume{geom, host(r), g.dim});
    if (!host(r).deposit) {
      // Regions given by state are checked against the root cells when the
      // deck is read; on a refined mesh only here, on the cells built.
      if (!(volume > 0))
        throw RunError("initial.regions[" + std::to_string(r) +
                       "]: the region covers no cell centre of the refined mesh (it lies outside the domain or "
                       "between cell centres); move it, enlarge it, or refine the mesh around it (mesh.refine)");
      continue;
    }
    if (!(volume > 0))
      throw RunError("initial.regions: the charge of " + std::to_string(host(r).energy) +
                     " J covers no cell centre of the mesh (it is smaller than one cell or outside the "
                     "domain); enlarge it or refine the mesh around it (mesh.refine)");
    host(r).energy_density = host(r).energy / volume;
  }
  Kokkos::deep_copy(regions, host);
  Kokkos::parallel_for("problems::paint_initial_state", all_cells(g),
                       PaintInitialState{U, g, geom, vars, species, bins, ic.background, regions, ic.hydrostatic});
}

}  // namespace grainshock
