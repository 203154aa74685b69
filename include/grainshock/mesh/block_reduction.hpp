#pragma once
// Sums (and maxima) over the interior cells of the whole mesh whose value
// does not depend on how the blocks are spread over ranks and threads: each
// block is reduced on its own, cells in a fixed order, and the blocks'
// partial results are joined in global slot order on every rank. So a
// history row, a total or a charge's volume comes out bit for bit the same
// on 1 or 4 ranks, with 1 or 2 threads. Used for diagnostics and set-up,
// not in the step (a block is one thread's work here).
#include <Kokkos_Core.hpp>
#include <string>
#include <vector>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock {

// REDUCER: an array reduction functor as Kokkos takes it: value_count,
// init(double*), join(double* dst, const double* src) and
// operator()(b, k, j, i, double* value).
template <class Reducer>
struct ReduceEachBlock {
  Reducer f;
  Kokkos::View<double**, Kokkos::LayoutRight> partial;  // (block, value)
  BlockGrid g;
  KOKKOS_INLINE_FUNCTION void operator()(const int b) const {
    double* v = &partial(b, 0);
    f.init(v);
    for (int k = g.ghosts(2); k < g.ghosts(2) + g.cells[2]; ++k)
      for (int j = g.ghosts(1); j < g.ghosts(1) + g.cells[1]; ++j)
        for (int i = g.ghosts(0); i < g.ghosts(0) + g.cells[0]; ++i) f(b, k, j, i, v);
  }
};

template <class Reducer>
std::vector<double> reduce_in_block_order(const char* label, const BlockGrid& g, const Reducer& f) {
  const int n = f.value_count, nb = g.num_blocks();
  Kokkos::View<double**, Kokkos::LayoutRight> partial(std::string(label), nb, n > 0 ? n : 1);
  Kokkos::parallel_for(label, Kokkos::RangePolicy<>(0, nb), ReduceEachBlock<Reducer>{f, partial, g});
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partial);
  const std::vector<double> all =
      Communicator::all_gather(std::vector<double>(h.data(), h.data() + static_cast<size_t>(nb) * n));
  std::vector<double> total(n > 0 ? n : 1);
  f.init(total.data());
  for (size_t at = 0; at + n <= all.size() && n > 0; at += n) f.join(total.data(), all.data() + at);
  total.resize(n);
  return total;
}

// A scalar sum functor (operator()(b, k, j, i, double&)) as an array reducer of one value.
template <class Scalar>
struct ScalarSum {
  Scalar f;
  int value_count = 1;
  KOKKOS_INLINE_FUNCTION void init(double* v) const { v[0] = 0.0; }
  KOKKOS_INLINE_FUNCTION void join(double* dst, const double* src) const { dst[0] += src[0]; }
  KOKKOS_INLINE_FUNCTION void operator()(int b, int k, int j, int i, double* v) const { f(b, k, j, i, v[0]); }
};

template <class Scalar>
double sum_in_block_order(const char* label, const BlockGrid& g, const Scalar& f) {
  return reduce_in_block_order(label, g, ScalarSum<Scalar>{f}).at(0);
}

}  // namespace grainshock
