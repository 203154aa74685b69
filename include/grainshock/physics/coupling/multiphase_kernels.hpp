#pragma once
// Kernels of a granular run (bins present): cell closures and the clip of
// negative bin mass (primitive recovery: mixture_primitives.hpp; the
// non-conservative terms of eq. 4.2-4.7: nonconservative_terms.hpp; the
// AUSM+-up bin fluxes: bin_face_flux.hpp; lift: lift_force.hpp). A gas-only
// run launches none of them.
#include <Kokkos_Core.hpp>
#include <cmath>
#include <string>

#include "grainshock/core/unroll.hpp"
#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/physics/coupling/granular_model.hpp"
#include "grainshock/physics/coupling/mixture_primitives.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/coupling/nonconservative_terms.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/gas/species_primitives.hpp"
#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/physics/granular/ausm_flux.hpp"
#include "grainshock/physics/granular/compaction_speed.hpp"
#include "grainshock/physics/granular/friction.hpp"
#include "grainshock/physics/granular/max_packing.hpp"
#include "grainshock/physics/granular/radial_distribution.hpp"
#include "grainshock/physics/granular/solids_pressure.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

// Per cell, from W: mixture packing limit (Yu-Standish), mixture compaction
// speed (3.29), and each bin's solids pressure (3.13) and friction (3.22).
// Pair terms use the pair restitution e_lm (granular/pair_restitution.hpp);
// the mixture compaction speed its alpha rho-weighted mean.
template <int NB = 0>
struct GranularClosures {
  FieldView W, C;
  VariableLayout vars;
  GranularModel model;
  granular::PackingTable<bin_capacity<NB>> packing =
      packing_table_of<bin_capacity<NB>>(model.bins, model.alpha_max_single);

  // f(l) for every bin: unrolled with NB fixed, a plain loop otherwise
  // (unrolling a loop of run-time count made the closures 3x slower).
  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION void for_each_bin(F&& f) const {
    if constexpr (NB > 0) {
      GS_UNROLL
      for (int l = 0; l < NB; ++l) f(l);
    } else {
      for (int l = 0; l < vars.nbins; ++l) f(l);
    }
  }

  // On row pointers and branch-free: 1.6x faster than with early returns.
  // The compaction speed's cbrt is libmvec's on the vector lanes
  // (core/vector_math.hpp), so the solver launches this with
  // parallel_for_vectorised_whole_rows: no cell in a scalar remainder.
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    constexpr int kBins = bin_capacity<NB>;
    const int n = NB > 0 ? NB : vars.nbins;
    double alpha[kBins], rho[kBins], d[kBins], theta[kBins], e[kBins];
    double alpha_t = 0;
    for_each_bin([&](const int l) {
      alpha[l] = row_of(W, b, vars.prim_alpha(l), k, j)[i];
      rho[l] = model.bins.mat[l].density;
      d[l] = model.bins.mat[l].diameter;
      theta[l] = row_of(W, b, vars.prim_theta(l), k, j)[i];
      e[l] = model.bins.mat[l].restitution;
      alpha_t += alpha[l] > 0.0 ? alpha[l] : 0.0;
    });
    const double alpha_max = granular::yu_standish_max_packing<NB>(packing, alpha, n);
    const double e_mix = granular::mixture_restitution(alpha, rho, e, n, model.bins.mat[0].restitution);
    row_of(C, b, vars.closure_alpha_max(), k, j)[i] = alpha_max;
    double c_s = granular::mixture_compaction_speed(alpha, rho, theta, n, e_mix, alpha_max, model.friction);
    for_each_bin([&](const int l) {
      const double p_s = granular::solids_pressure_poly<NB>(l, alpha, rho, d, theta, n, e, model.rdf);
      row_of(C, b, vars.closure_solids_pressure(l), k, j)[i] = p_s;
      row_of(C, b, vars.closure_friction_pressure(l), k, j)[i] =
          granular::friction_pressure(alpha[l], alpha_t, alpha_max, model.friction);
      // With very different sizes one bin's own pressure can be far stiffer
      // than the mixture average of eq. 3.29/3.35 says (an 80:1 size ratio gives
      // ~67 m/s against a mixture 8 m/s, and a growing oscillation in that
      // bin); the shared speed is at least every bin's own adiabatic speed
      // c_l^2 = Theta_l (A_l + 2/3 A_l^2), A_l = p_s,l / (alpha_l rho_l Theta_l).
      const double arho_theta = alpha[l] * rho[l] * theta[l];
      const bool own_speed = (alpha[l] > kAbsentAlpha) & (arho_theta > 0.0);
      const double A = p_s / (own_speed ? arho_theta : 1.0);
      const double c2 = theta[l] * (A + (2.0 / 3.0) * A * A);
      c_s = own_speed & (c2 > c_s * c_s) ? sqrt(c2) : c_s;
    });
    row_of(C, b, vars.closure_compaction_speed(), k, j)[i] = c_s;
  }
};

// The closures on `cells`, by the instance with the run's bin count fixed
// (1-8 bins, every cell on the vector lanes), else the run-time one
// (src/physics/mixture_cell_kernels.cpp).
void granular_closures(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& C,
                       const VariableLayout& vars, const GranularModel& model);

// A bin whose alpha rho went negative in a stage (only seen at the sharp
// edge of a cloud next to a vacuum of that bin, at the 1e-12 level of the
// neighbouring values) is emptied: its mass is set to zero and its momentum
// and energies handed to the gas, so total momentum and energy are kept. The
// removed mass (negative, so adding it back) is summed so the run reports it
// (history column solid.clipped_mass) instead of hiding it.
struct ClipNegativeBinMass {
  FieldView U;
  VariableLayout vars;
  BlockGeometry geom;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, double& clipped) const {
    for (int l = 0; l < vars.nbins; ++l) {
      const double arho = U(b, vars.bin_density(l), k, j, i);
      if (arho >= 0.0) continue;
      clipped -= arho * geom.cell_volume(b, i);
      U(b, vars.bin_density(l), k, j, i) = 0.0;
      // The bin's momentum and energies go to the gas, so that only the mass
      // (counted in `clipped`) is changed by the clip.
      for (int d = 0; d < vars.dim; ++d) {
        U(b, vars.gas_momentum(d), k, j, i) += U(b, vars.bin_momentum(l, d), k, j, i);
        U(b, vars.bin_momentum(l, d), k, j, i) = 0.0;
      }
      U(b, vars.gas_energy(), k, j, i) += U(b, vars.bin_pte(l), k, j, i) + U(b, vars.bin_internal(l), k, j, i);
      U(b, vars.bin_pte(l), k, j, i) = 0.0;
      U(b, vars.bin_internal(l), k, j, i) = 0.0;
    }
  }
};

// The clip by rows on the host: each bin's row of masses is scanned on the
// vector lanes for a value that is not >= 0 (negative or NaN, as the cell
// kernel's test), and only a row that has one is clipped cell by cell. The
// rows of (b, k) in tasks of kRowsPerTask, as parallel_for_rows.
struct ClipNegativeBinMassRows {
  ClipNegativeBinMass cell;
  int jlo, jhi, ilo, ihi;
  void operator()(const int b, const int k, const int task, double& clipped) const {
    const int j_end = jlo + (task + 1) * kRowsPerTask < jhi ? jlo + (task + 1) * kRowsPerTask : jhi;
    for (int j = jlo + task * kRowsPerTask; j < j_end; ++j) {
      double bad = 0;
      for (int l = 0; l < cell.vars.nbins; ++l) {
        const double* m = row_of(cell.U, b, cell.vars.bin_density(l), k, j);
#if defined(_OPENMP)
#pragma omp simd reduction(+ : bad)
#endif
        for (int i = ilo; i < ihi; ++i) bad += m[i] >= 0.0 ? 0.0 : 1.0;
      }
      if (bad > 0.0)
        for (int i = ilo; i < ihi; ++i) cell(b, k, j, i, clipped);
    }
  }
};

// The clip over `cells`; returns the mass it added (summed in this rank's
// order: it only reports). Rows on the host, a cell per thread on devices.
inline double clip_negative_bin_mass(const std::string& name, const CellRange& r, const FieldView& U,
                                     const VariableLayout& vars, const BlockGeometry& geom) {
  double clipped = 0;
  const ClipNegativeBinMass cell{U, vars, geom};
  if constexpr (kHostCells) {
    using Tasks = Kokkos::MDRangePolicy<Kokkos::Rank<3, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;
    Kokkos::parallel_reduce(name, Tasks({r.lo[0], r.lo[1], 0}, {r.hi[0], r.hi[1], row_tasks(r)}, {1, 1, 1}),
                            ClipNegativeBinMassRows{cell, r.lo[2], r.hi[2], r.lo[3], r.hi[3]}, clipped);
  } else {
    Kokkos::parallel_reduce(name, cell_policy(r), cell, clipped);
  }
  return clipped;
}

}  // namespace grainshock
