#pragma once
// The bin count as a compile-time constant for the common counts: a kernel
// templated on NB (0: read the count at run time) unrolls its loops over
// bins and sizes nothing to the 16-bin maximum. with_bin_count<MAX>(n, f)
// calls f(std::integral_constant<int, NB>) with NB = n for n = 1..MAX, else
// NB = 0. Measured on the closures (the Yu-Standish packing, the pair sums
// of the solids pressure and the compaction speed): 1.36x with two bins;
// the bin face fluxes, which vectorise only with a fixed count, take
// MAX = 8.
#include <type_traits>

namespace grainshock {

template <int MAX = 4, class F>
void with_bin_count(const int n, F&& f) {
  static_assert(MAX >= 0, "a count of bins");
  if constexpr (MAX == 0) {
    f(std::integral_constant<int, 0>{});
  } else {
    if (n == MAX) return f(std::integral_constant<int, MAX>{});
    with_bin_count<MAX - 1>(n, static_cast<F&&>(f));
  }
}

}  // namespace grainshock
