#pragma once
// Largest signal rate sum_d (|u_d| + c)/dx_d over interior cells, of the gas
// (sound speed) and of every present bin (mixture compaction speed plus the
// speed of the dense-packing dissipation F, granular/ausm_flux.hpp); the
// time step is cfl / rate. A cell that fails the admissibility check
// (numerics/admissibility.hpp) reports the largest double so the driver
// stops with an error.
#include <Kokkos_Core.hpp>
#include <cfloat>
#include <cmath>
#include <string>

#include "grainshock/core/unroll.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/numerics/admissibility.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/granular/ausm_flux.hpp"
#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

constexpr double kNonPhysicalRate = DBL_MAX;

struct MaxSignalRate {
  FieldView W, C;
  VariableLayout vars;
  BlockGeometry geom;
  gas::IdealGas eos;
  granular::DensePacking dense;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, double& rate) const {
    int bin;
    if (first_violation(W, C, vars, b, k, j, i, bin) != Violation::None) {
      rate = kNonPhysicalRate;
      return;
    }
    gas::IdealGas cell_gas = eos;
    if (vars.multigas()) cell_gas.gamma = 1.0 + 1.0 / W(b, vars.prim_energy_factor(), k, j, i);
    const double c = cell_gas.sound_speed(W(b, vars.prim_density(), k, j, i), W(b, vars.prim_pressure(), k, j, i));
    double r = 0;
    for (int d = 0; d < vars.dim; ++d) r += (std::fabs(W(b, vars.prim_velocity(d), k, j, i)) + c) / geom.dx(b, d);
    double alpha_solid = 0;
    for (int l = 0; l < vars.nbins; ++l) alpha_solid += W(b, vars.prim_alpha(l), k, j, i);
    for (int l = 0; l < vars.nbins; ++l) {
      if (!(W(b, vars.prim_alpha(l), k, j, i) > 0.0)) continue;
      const double c_s = C(b, vars.closure_compaction_speed(), k, j, i);
      const double alpha_max = C(b, vars.closure_alpha_max(), k, j, i);
      double rb = 0;
      for (int d = 0; d < vars.dim; ++d) {
        const double u = std::fabs(W(b, vars.prim_bin_velocity(l, d), k, j, i));
        const double lambda_F = granular::dense_packing_speed(c_s, u, alpha_solid, alpha_max, dense);
        rb += (u + c_s + lambda_F) / geom.dx(b, d);
      }
      r = rb > r ? rb : r;
    }
    // An overflowing rate (finite states, absurd speeds) counts as non-physical too.
    if (!(r < kNonPhysicalRate)) r = kNonPhysicalRate;
    if (r > rate) rate = r;
  }
};

// Bins present, one gas: MaxSignalRate's rate and its admissibility test
// (first_violation's, in full) with the dimension and bin count fixed and
// no branches, so that a row of cells reduces on the vector lanes
// (parallel_max_vectorised). Same arithmetic in the same order, so the
// same rate (BinCount tests the two against each other).
template <int DIM, int NB>
struct GranularSignalRate {
  FieldView W, C;
  VariableLayout vars;
  BlockGeometry geom;
  gas::IdealGas eos;
  granular::DensePacking dense;

  KOKKOS_FORCEINLINE_FUNCTION double at(const FieldView& V, int q, int b, int k, int j, int i) const {
    return row_of(V, b, q, k, j)[i];
  }

  KOKKOS_FORCEINLINE_FUNCTION double operator()(const int b, const int k, const int j, const int i) const {
    const double rho = at(W, vars.prim_density(), b, k, j, i), p = at(W, vars.prim_pressure(), b, k, j, i);
    bool admissible = (rho > 0.0) & (p > 0.0) & finite_number(rho) & finite_number(p);
    const double c = eos.sound_speed(rho > 0.0 ? rho : 1.0, p > 0.0 ? p : 1.0);
    double r = 0;
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      const double u = at(W, vars.prim_velocity(d), b, k, j, i);
      admissible = admissible & finite_number(u);
      r += (std::fabs(u) + c) / geom.dx(b, d);
    }
    double alpha_solid = 0;
    bool any_present = false;
    granular::for_each_bin_of<NB>(NB, [&](const int l) {
      const double alpha = at(W, vars.prim_alpha(l), b, k, j, i);
      const bool present = alpha > 0.0;
      bool own = true;  // an absent bin has no velocity, Theta or T of its own
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) own = own & finite_number(at(W, vars.prim_bin_velocity(l, d), b, k, j, i));
      const double theta = at(W, vars.prim_theta(l), b, k, j, i), T = at(W, vars.prim_temperature(l), b, k, j, i);
      own = own & (theta >= 0.0) & finite_number(theta) & (T > 0.0) & finite_number(T);
      admissible = admissible & (alpha >= 0.0) & finite_number(alpha) & (own | !present);
      alpha_solid += alpha;
      any_present = any_present | present;
    });
    const double c_s = at(C, vars.closure_compaction_speed(), b, k, j, i);
    const double alpha_max = at(C, vars.closure_alpha_max(), b, k, j, i);
    admissible = admissible & (alpha_solid < 1.0) & (((c_s >= 0.0) & finite_number(c_s)) | !any_present);
    granular::for_each_bin_of<NB>(NB, [&](const int l) {
      double rb = 0;
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) {
        const double u = std::fabs(at(W, vars.prim_bin_velocity(l, d), b, k, j, i));
        const double lambda_F = granular::dense_packing_speed(c_s, u, alpha_solid, alpha_max, dense);
        rb += (u + c_s + lambda_F) / geom.dx(b, d);
      }
      r = (at(W, vars.prim_alpha(l), b, k, j, i) > 0.0) & (rb > r) ? rb : r;
    });
    return admissible & (r < kNonPhysicalRate) ? r : kNonPhysicalRate;
  }
};

// One gas, no bins: the same rate (and the same admissibility test, of rho,
// p and the velocity) with a fixed dimension and no branches, so that a
// row of cells reduces on the CPU's vector lanes (parallel_max_vectorised).
template <int DIM>
struct OneGasSignalRate {
  FieldView W;
  BlockGeometry geom;
  gas::IdealGas eos;

  KOKKOS_FORCEINLINE_FUNCTION double operator()(const int b, const int k, const int j, const int i) const {
    const double rho = row_of(W, b, 0, k, j)[i], p = row_of(W, b, DIM + 1, k, j)[i];
    bool admissible = rho > 0.0 && p > 0.0 && finite_number(rho) && finite_number(p);
    const double c = eos.sound_speed(rho > 0.0 ? rho : 1.0, p > 0.0 ? p : 1.0);
    double r = 0;
    for (int d = 0; d < DIM; ++d) {
      const double u = row_of(W, b, 1 + d, k, j)[i];
      admissible = admissible && finite_number(u);
      r += ((u < 0.0 ? -u : u) + c) / geom.dx(b, d);
    }
    return admissible && r < kNonPhysicalRate ? r : kNonPhysicalRate;
  }
};

// The largest rate over `cells` of a run with bins: GranularSignalRate for
// one gas and 1-8 bins, else MaxSignalRate (src/physics/mixture_cell_kernels.cpp).
double granular_signal_rate(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& C,
                            const VariableLayout& vars, const BlockGeometry& geom, const gas::IdealGas& eos,
                            const granular::DensePacking& dense);

}  // namespace grainshock
