#include "grainshock/diagnostics/conserved_totals.hpp"

#include "grainshock/mesh/block_reduction.hpp"

namespace grainshock {

std::vector<double> conserved_totals(const FieldView& U, const BlockGrid& g, const BlockGeometry& geom, int ncomp) {
  return reduce_in_block_order("diagnostics::conserved_totals", g, ConservedTotalsKernel{U, geom, ncomp});
}

}  // namespace grainshock
