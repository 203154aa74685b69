#pragma once
// Explicit Runge-Kutta schemes written as a sequence of linear combinations
// out = a*x + b*out + c*dt*dU over interior cells, so one kernel serves all.
#include <Kokkos_Core.hpp>

#include "grainshock/state/fields.hpp"

namespace grainshock {

enum class Integrator : int { SspRk3 = 0, Rk4 = 1 };

struct LinearCombination {
  FieldView out, x, dU;
  double a, b, c_dt;
  int ncomp;

  // One component (parallel_for_components vectorises its rows).
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int blk, const int c, const int k, const int j, const int i) const {
    double* o = row_of(out, blk, c, k, j);
    o[i] = a * row_of(x, blk, c, k, j)[i] + b * o[i] + c_dt * row_of(dU, blk, c, k, j)[i];
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int blk, const int k, const int j, const int i) const {
    for (int c = 0; c < ncomp; ++c) (*this)(blk, c, k, j, i);
  }
};

inline int num_stages(Integrator s) { return s == Integrator::SspRk3 ? 3 : 4; }

}  // namespace grainshock
