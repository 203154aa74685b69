#include "grainshock/diagnostics/conserved_totals.hpp"

#include "grainshock/mesh/cell_policy.hpp"

namespace grainshock {

std::vector<double> conserved_totals(const FieldView& U, const BlockGrid& g, const BlockGeometry& geom, int ncomp) {
  std::vector<double> sums(ncomp, 0.0);
  Kokkos::parallel_reduce("diagnostics::conserved_totals", interior_cells(g), ConservedTotalsKernel{U, geom, ncomp}, sums.data());
  return sums;
}

}  // namespace grainshock
