#pragma once
// AUSM+-up fluxes of every bin on the faces normal to DIR (face i = lower
// face of cell i), from MUSCL-reconstructed bin primitives and closures.
// Also records, per face, the sum of the bins' upwinded volume fractions
// (the gas takes alpha_g = 1 - that sum, eq. 4.1-4.3), the sum of alpha u
// = mdot/rho_s (gas energy, eq. 4.3), the dense-packing volume flux, and
// each bin's face velocity (PTE, 4.6).
//
// The dimension, reconstruction, limiter and bin count are template
// parameters (NB = 0: the count read at run time, for counts without an
// instance), the flux is branch-free (ausm_up_flux), and a row of faces runs
// on the CPU's vector lanes (parallel_for_vectorised), as the one-gas HLLC
// kernel does. NB > 0 gives the values of NB = 0 to rounding
// (tests/unit/test_bin_face_flux.cpp).
#include <Kokkos_Core.hpp>
#include <string>

#include "grainshock/core/unroll.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/physics/coupling/granular_model.hpp"
#include "grainshock/physics/granular/ausm_flux.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

// One quantity either side of a face: reconstructed (left, right) and the
// two cells' own values (the first-order fallback).
struct FaceValues {
  double left, right, cell_left, cell_right;
};

// The reconstructed value where every quantity of the bin is admissible,
// else the cell's.
KOKKOS_FORCEINLINE_FUNCTION double left_of(const FaceValues& q, bool reconstructed) {
  return reconstructed ? q.left : q.cell_left;
}
KOKKOS_FORCEINLINE_FUNCTION double right_of(const FaceValues& q, bool reconstructed) {
  return reconstructed ? q.right : q.cell_right;
}

// Minmod reaches its TVD bound next to an empty cell (the usual case at a
// bin's edge, and where Theta or friction vanish): the face value is then
// zero in exact arithmetic and comes out as +-1e-17 of the cell's value,
// the sign set by how the compiler contracted a*b+c (a vectorised row and a
// scalar one differ). A nonnegative quantity's face value within this
// fraction of its cell's value is read as zero: otherwise the face's
// first-order fallback, and AUSM's eps-sized sound speed where c_mix
// vanishes, would depend on the build.
constexpr double kFaceRoundoff = 1e-12;

// As a product, not a select: GCC merges a select here with the
// admissibility test into control flow and vectorises nothing.
KOKKOS_FORCEINLINE_FUNCTION double snapped_to_zero(double face, double cell) {
  return face * static_cast<double>(fabs(face) > kFaceRoundoff * fabs(cell));
}

// What the bins add up to on a face, for the gas and the non-conservative
// terms.
struct BinFaceSums {
  double alpha_face = 0, alpha_velocity = 0, dense_volume_flux = 0;
};

template <int DIM, int DIR, Reconstruction REC, Limiter LIM, int NB>
struct BinFaceFlux {
  static_assert(DIR < DIM, "faces normal to a direction the mesh has");
  // What the fluxes need of the model, sized to NB: in a row's local copy
  // of the functor the whole GranularModel (16 bins) would stay in memory,
  // and the vectoriser would reload the views' pointers after every store.
  static constexpr int kBins = NB > 0 ? NB : granular::kMaxBins;
  FieldView W, C, F, A;
  VariableLayout vars;
  LimitedMuscl<LIM> muscl;
  granular::DensePacking dense;
  double free_surface_alpha;
  // Bin 0's force-budget component of A, -1 without output.force_budget:
  // taken once here, since GCC does not vectorise the one-bin rows when the
  // index is formed from the layout inside the conditional store.
  int face_pressure_of_bin0;
  double density[kBins], heat_capacity[kBins];

  BinFaceFlux(const FieldView& W_, const FieldView& C_, const FieldView& F_, const FieldView& A_,
              const VariableLayout& vars_, const GranularModel& model, const LimitedMuscl<LIM>& muscl_)
      : W(W_), C(C_), F(F_), A(A_), vars(vars_), muscl(muscl_), dense(model.dense),
        free_surface_alpha(model.free_surface_alpha),
        face_pressure_of_bin0(vars_.force_budget ? vars_.face_bin_pressure(0) : -1) {
    for (int l = 0; l < kBins; ++l) {
      density[l] = model.bins.mat[l].density;
      heat_capacity[l] = model.bins.mat[l].cv;
    }
  }

  KOKKOS_FORCEINLINE_FUNCTION FaceValues face_values(const FieldView& V, int c, int b, int k, int j, int i,
                                                     long s) const {
    const double* v = row_of(V, b, c, k, j);
    FaceValues f;
    f.cell_left = v[i - s];
    f.cell_right = v[i];
    if constexpr (REC == Reconstruction::Muscl) {
      f.left = muscl.upper_face(v[i - 2 * s], f.cell_left, f.cell_right);
      f.right = muscl.lower_face(f.cell_left, f.cell_right, v[i + s]);
    } else {
      f.left = f.cell_left;
      f.right = f.cell_right;
    }
    return f;
  }

  // face_values of a quantity that cannot be negative.
  KOKKOS_FORCEINLINE_FUNCTION FaceValues nonnegative_face_values(const FieldView& V, int c, int b, int k, int j, int i,
                                                                 long s) const {
    FaceValues f = face_values(V, c, b, k, j, i, s);
    f.left = snapped_to_zero(f.left, f.cell_left);
    f.right = snapped_to_zero(f.right, f.cell_right);
    return f;
  }

  // Whether bin l's alpha varies by more than kEdgeAlphaRatio across the
  // face's four-cell stencil (an edge of the bin, or its absence). Selects,
  // not fmin/fmax: GCC vectorises no loop that calls those.
  KOKKOS_FORCEINLINE_FUNCTION bool bin_edge_in_stencil(int l, int b, int k, int j, int i, long s) const {
    const double* a = row_of(W, b, vars.prim_alpha(l), k, j);
    using granular::detail::dmax;
    using granular::detail::dmin;
    const double lo = dmin(dmin(a[i - 2 * s], a[i - s]), dmin(a[i], a[i + s]));
    const double hi = dmax(dmax(a[i - 2 * s], a[i - s]), dmax(a[i], a[i + s]));
    return !(lo * kEdgeAlphaRatio > hi);
  }

  // The cells' own values on both sides of the face where `cell` holds.
  KOKKOS_FORCEINLINE_FUNCTION static void take_cell_values_if(bool cell, FaceValues& q) {
    q.left = cell ? q.cell_left : q.left;
    q.right = cell ? q.cell_right : q.right;
  }

  KOKKOS_FORCEINLINE_FUNCTION void bin_flux(int l, const FaceValues& c_mix, const FaceValues& alpha_max,
                                            double at_l, double at_r, int b, int k, int j, int i, long s,
                                            BinFaceSums& sums) const {
    const FaceValues alpha = nonnegative_face_values(W, vars.prim_alpha(l), b, k, j, i, s);
    FaceValues theta = nonnegative_face_values(W, vars.prim_theta(l), b, k, j, i, s);
    FaceValues T = face_values(W, vars.prim_temperature(l), b, k, j, i, s);
    FaceValues ps = nonnegative_face_values(C, vars.closure_solids_pressure(l), b, k, j, i, s);
    FaceValues pf = nonnegative_face_values(C, vars.closure_friction_pressure(l), b, k, j, i, s);
    FaceValues c = c_mix;
    // At a bin's edge the cell next to the face can lose most of its mass
    // in a step; with Theta reconstructed apart from alpha the PTE it keeps
    // is then no longer a mean of its neighbours' and Theta ran away
    // (1e7 m^2/s^2 at the dense curtain's front). Cell values keep it one.
    // The compaction speed and the pressures, which follow from Theta and
    // alpha, take the same rule: reconstructed on their own, the speed
    // snapped to 0 on a face where the pressure stayed positive (a layer's
    // top under 0.32 mm cells: c 0 against the cell's 0.49 m/s, p 1.4 Pa),
    // and with u = 0 there AUSM's pressure diffusion (p_R - p_L)/(ar c12)
    // over c12 = eps moved the grains at 2.5e8 m/s.
    if constexpr (REC == Reconstruction::Muscl) {
      const bool edge = bin_edge_in_stencil(l, b, k, j, i, s);
      take_cell_values_if(edge, theta);
      take_cell_values_if(edge, T);
      take_cell_values_if(edge, ps);
      take_cell_values_if(edge, pf);
      take_cell_values_if(edge, c);
    }
    FaceValues u[DIM];
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) u[d] = face_values(W, vars.prim_bin_velocity(l, d), b, k, j, i, s);
    // A reconstructed state that is not admissible falls back to cell values.
    const bool ok = alpha.left >= 0.0 && alpha.right >= 0.0 && theta.left >= 0.0 && theta.right >= 0.0 &&
                    T.left > 0.0 && T.right > 0.0 && ps.left >= 0.0 && ps.right >= 0.0 && pf.left >= 0.0 &&
                    pf.right >= 0.0 && c.left >= 0.0 && c.right >= 0.0;
    const double rho_s = density[l], cv = heat_capacity[l];
    granular::AusmSide L, R;
    L.alpha = left_of(alpha, ok);
    R.alpha = right_of(alpha, ok);
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      L.u[d] = left_of(u[d], ok);
      R.u[d] = right_of(u[d], ok);
    }
    L.alpha_rho = L.alpha * rho_s;
    R.alpha_rho = R.alpha * rho_s;
    L.pte_specific = 1.5 * left_of(theta, ok);
    R.pte_specific = 1.5 * right_of(theta, ok);
    L.e_specific = cv * left_of(T, ok);
    R.e_specific = cv * right_of(T, ok);
    L.p_total = left_of(ps, ok) + left_of(pf, ok);
    R.p_total = right_of(ps, ok) + right_of(pf, ok);
    L.c_mix = left_of(c, ok);
    R.c_mix = right_of(c, ok);
    L.alpha_max = left_of(alpha_max, ok);
    R.alpha_max = right_of(alpha_max, ok);
    L.alpha_solid_total = at_l;
    R.alpha_solid_total = at_r;
    granular::AusmFaceFlux f;
    granular::ausm_up_flux(L, R, DIR, dense, f);
    // Free surface of a bin: AUSM's split pressure p1/2 ~ p_L/2 on a face
    // to a cell where the bin is (nearly) absent would accelerate that
    // cell's vanishing mass without bound (velocities of km/s, Theta 1e5 at
    // cloud and layer edges). Near such faces the pressure part of the
    // momentum flux fades to zero with the smaller alpha, the
    // free-surface condition p = 0 outside; the same p1/2 still acts on
    // both cells, so momentum stays conserved.
    const double a_min = granular::detail::dmin(alpha.cell_left, alpha.cell_right);
    const double a_fs = free_surface_alpha;
    const bool at_surface = a_min < a_fs;
    const double surface_share = at_surface ? granular::detail::nonneg(a_min) / a_fs : 1.0;
    f.momentum[DIR] = at_surface ? f.momentum[DIR] - (1.0 - surface_share) * f.p_face : f.momentum[DIR];
    if (face_pressure_of_bin0 >= 0) row_of(A, b, face_pressure_of_bin0 + l, k, j)[i] = surface_share * f.p_face;
    row_of(F, b, vars.bin_density(l), k, j)[i] = f.mass;
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) row_of(F, b, vars.bin_momentum(l, d), k, j)[i] = f.momentum[d];
    row_of(F, b, vars.bin_pte(l), k, j)[i] = f.pte;
    row_of(F, b, vars.bin_internal(l), k, j)[i] = f.internal;
    row_of(A, b, vars.face_bin_velocity(l), k, j)[i] = f.u_face;
    sums.alpha_face += f.alpha_face;
    sums.alpha_velocity += f.mass / rho_s;
    sums.dense_volume_flux += f.dissipation / rho_s;
  }

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const long s = neighbour_stride(W, DIR);
    const FaceValues c_mix = nonnegative_face_values(C, vars.closure_compaction_speed(), b, k, j, i, s);
    const FaceValues alpha_max = face_values(C, vars.closure_alpha_max(), b, k, j, i, s);
    double at_l = 0, at_r = 0;
    BinFaceSums sums;
    if constexpr (NB > 0) {
      GS_UNROLL
      for (int l = 0; l < NB; ++l) {
        const double* a = row_of(W, b, vars.prim_alpha(l), k, j);
        at_l += a[i - s];
        at_r += a[i];
      }
      GS_UNROLL
      for (int l = 0; l < NB; ++l) bin_flux(l, c_mix, alpha_max, at_l, at_r, b, k, j, i, s, sums);
    } else {
      const int n = vars.nbins;
      for (int l = 0; l < n; ++l) {
        const double* a = row_of(W, b, vars.prim_alpha(l), k, j);
        at_l += a[i - s];
        at_r += a[i];
      }
      for (int l = 0; l < n; ++l) bin_flux(l, c_mix, alpha_max, at_l, at_r, b, k, j, i, s, sums);
    }
    row_of(A, b, vars.face_alpha_solid(), k, j)[i] = sums.alpha_face;
    row_of(A, b, vars.face_alpha_velocity(), k, j)[i] = sums.alpha_velocity;
    row_of(A, b, vars.face_dense_volume_flux(), k, j)[i] = sums.dense_volume_flux;
  }
};

// The bins' fluxes on the faces normal to dir in `faces`, by the instance
// for the run's dimension, reconstruction, limiter and bin count (1..8;
// more bins take the run-time count).
void bin_face_fluxes(const std::string& name, int dir, const CellRange& faces, const FieldView& W,
                     const FieldView& C, const FieldView& F, const FieldView& A, const VariableLayout& vars,
                     const GranularModel& model, Reconstruction reconstruction, const MusclScheme& muscl);

}  // namespace grainshock
