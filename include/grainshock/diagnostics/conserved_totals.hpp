#pragma once
// Volume integrals of every conserved component over the interior cells
// of the whole mesh (all ranks; the same bits on any rank count).
#include <Kokkos_Core.hpp>
#include <vector>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

struct ConservedTotalsKernel {
  using value_type = double[];
  using size_type = int;
  FieldView U;
  BlockGeometry geom;
  int value_count;  // number of components, read by Kokkos for array reductions

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, value_type sum) const {
    const double vol = geom.cell_volume(b, i);
    for (int c = 0; c < value_count; ++c) sum[c] += U(b, c, k, j, i) * vol;
  }
  KOKKOS_INLINE_FUNCTION void init(value_type sum) const {
    for (int c = 0; c < value_count; ++c) sum[c] = 0;
  }
  // Kokkos 4 calls the plain join; Kokkos 3.4 looks for the volatile one.
  KOKKOS_INLINE_FUNCTION void join(value_type dst, const value_type src) const { join_into(dst, src); }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type dst, const volatile value_type src) const {
    join_into(dst, src);
  }
  template <class Dst, class Src>
  KOKKOS_INLINE_FUNCTION void join_into(Dst dst, Src src) const {
    for (int c = 0; c < value_count; ++c) dst[c] += src[c];
  }
};

std::vector<double> conserved_totals(const FieldView& U, const BlockGrid& grid, const BlockGeometry& geom, int ncomp);

}  // namespace grainshock
