#pragma once
// The bin count as a compile-time constant for the common counts: a kernel
// templated on NB (0: read the count at run time) unrolls its loops over
// bins and sizes nothing to the 16-bin maximum. with_bin_count(n, f) calls
// f(std::integral_constant<int, NB>) with NB = n for n = 1..4, else NB = 0.
// Measured on the closures (the Yu-Standish packing, the pair sums of the
// solids pressure and the compaction speed): 1.36x with two bins.
#include <type_traits>

namespace grainshock {

template <class F>
void with_bin_count(const int n, F&& f) {
  switch (n) {
    case 1: f(std::integral_constant<int, 1>{}); break;
    case 2: f(std::integral_constant<int, 2>{}); break;
    case 3: f(std::integral_constant<int, 3>{}); break;
    case 4: f(std::integral_constant<int, 4>{}); break;
    default: f(std::integral_constant<int, 0>{}); break;
  }
}

}  // namespace grainshock
