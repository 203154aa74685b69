#pragma once
// Storage for all blocks of a rank: one View per quantity, indexed
// (block, component, k, j, i), LayoutRight so i is contiguous and every
// component of every block is its own contiguous plane.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

using FieldView = Kokkos::View<double*****, Kokkos::LayoutRight>;

// The start of row (b, c, k, j): a kernel that indexes it by i alone (and
// by i +- a stride for its neighbours along j or k) gives GCC's vectoriser
// the unit-stride form it recognises; View's own five-index form along a
// row of faces ends in gathers and scatters.
KOKKOS_FORCEINLINE_FUNCTION double* row_of(const FieldView& v, const int b, const int c, const int k, const int j) {
  return &v(b, c, k, j, 0);
}

// The distance in doubles between neighbours along dir (0: i, 1: j, 2: k).
KOKKOS_FORCEINLINE_FUNCTION long neighbour_stride(const FieldView& v, const int dir) {
  return dir == 0 ? 1L : dir == 1 ? static_cast<long>(v.stride_3()) : static_cast<long>(v.stride_2());
}

struct SolutionFields {
  FieldView U;        // conserved state
  FieldView U0;       // state at the start of the step
  FieldView Uacc;     // accumulator for multi-stage schemes that need it (RK4)
  FieldView dU;       // right-hand side of the last stage
  FieldView W;        // primitives, ghosts included
  FieldView flux[3];  // face fluxes per direction; face i is the lower face of cell i
  FieldView C;        // cell closures (granular runs only; empty otherwise)
  FieldView A[3];     // face quantities per direction (granular runs only)

  void allocate(const BlockGrid& grid, const VariableLayout& layout, bool need_accumulator);
  // Doubles per cell (ghosts included) that allocate() reserves.
  static long long components_per_cell(int dim, const VariableLayout& layout, bool need_accumulator);
  // Doubles actually held by the views (for tests of the estimate).
  long long allocated_doubles() const;
};

FieldView make_field(const char* label, const BlockGrid& grid, int ncomp);

}  // namespace grainshock
