// The source step's launch: GranularSources with the bin count fixed (1-8
// bins, one gas) on the host's row chunks, which put the whole half step on
// the vector lanes; several gases, more bins or a device take the cell
// kernel. In a file of its own, as mixture_cell_kernels.cpp, to keep the
// driver's compile short.
#include "grainshock/physics/coupling/source_kernel.hpp"
#include "grainshock/physics/granular/bin_count.hpp"

namespace grainshock {

void granular_sources(const std::string& name, const CellRange& cells, const FieldView& U, const VariableLayout& vars,
                      const gas::IdealGas& eos, const gas::SpeciesSet& species, const SourceModel& model, double dt,
                      bool before_transport) {
  with_bin_count<8>(vars.nbins, [&](auto nb) {
    constexpr int NB = decltype(nb)::value;
    const GranularSources<NB> sources{U, vars, eos, species, model, dt, before_transport};
    if constexpr (NB > 0) {
      if (!vars.multigas()) {
        parallel_for_row_chunks(name, cells, sources);
        return;
      }
    }
    Kokkos::parallel_for(name, cell_policy(cells), sources);
  });
}

}  // namespace grainshock
