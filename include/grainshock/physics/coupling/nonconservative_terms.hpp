#pragma once
// The non-conservative terms of eq. 4.2-4.6 added to dU on interior cells:
// -alpha_g grad p_g (gas momentum), -p_g div(sum alpha_m u_m) (gas energy),
// -alpha_l grad p_g (bin momentum), -p_s,l div u_l (PTE; p_s without
// friction). The face values come from the face kernels (A per direction).
// CURVILINEAR: the divergences along r are area-weighted (mesh/geometry.hpp);
// the gradient keeps its planar form, which is exact in every geometry.
// DIM and NB fixed (> 0) give the same arithmetic with the loops unrolled,
// for parallel_for_vectorised; DIM = NB = 0 read both at run time.
#include <Kokkos_Core.hpp>
#include <string>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

template <bool CURVILINEAR = false, int DIM = 0, int NB = 0>
struct NonConservativeTerms {
  static_assert((DIM == 0) == (NB == 0), "fix both counts or neither");
  FieldView W, C, A0, A1, A2, dU;
  VariableLayout vars;
  BlockGeometry geom;

  KOKKOS_FORCEINLINE_FUNCTION int dims() const {
    if constexpr (DIM > 0) {
      return DIM;
    } else {
      return vars.dim;
    }
  }
  KOKKOS_FORCEINLINE_FUNCTION int bins() const {
    if constexpr (NB > 0) {
      return NB;
    } else {
      return vars.nbins;
    }
  }

  KOKKOS_FORCEINLINE_FUNCTION const FieldView& faces(int d) const { return d == 0 ? A0 : d == 1 ? A1 : A2; }

  // Difference along d of face quantity q across cell i (upper minus lower face).
  KOKKOS_FORCEINLINE_FUNCTION double face_difference(int q, int d, int b, int k, int j, int i) const {
    const FieldView& A = faces(d);
    const double* a = row_of(A, b, q, k, j);
    return a[i + neighbour_stride(A, d)] - a[i];
  }

  // Divergence along d of face quantity q.
  KOKKOS_FORCEINLINE_FUNCTION double divergence(int q, int d, int b, int k, int j, int i) const {
    if (CURVILINEAR && d == 0) {
      const double* a = row_of(A0, b, q, k, j);
      return geom.r_divergence(b, i, a[i], a[i + 1]);
    }
    return face_difference(q, d, b, k, j, i) / geom.dx(b, d);
  }

  KOKKOS_FORCEINLINE_FUNCTION double& rate(int c, int b, int k, int j, int i) const { return row_of(dU, b, c, k, j)[i]; }

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    double alpha_s = 0;
    for (int l = 0; l < bins(); ++l) alpha_s += row_of(W, b, vars.prim_alpha(l), k, j)[i];
    const double alpha_g = 1.0 - alpha_s;
    const double p_g = row_of(W, b, vars.prim_pressure(), k, j)[i];
    double grad_p[3] = {0, 0, 0}, div_alpha_u = 0;
    for (int d = 0; d < dims(); ++d) {
      grad_p[d] = face_difference(vars.face_gas_pressure(), d, b, k, j, i) / geom.dx(b, d);
      div_alpha_u += divergence(vars.face_alpha_velocity(), d, b, k, j, i);
    }
    for (int d = 0; d < dims(); ++d) rate(vars.gas_momentum(d), b, k, j, i) -= alpha_g * grad_p[d];
    rate(vars.gas_energy(), b, k, j, i) -= p_g * div_alpha_u;
    for (int l = 0; l < bins(); ++l) {
      const double alpha = row_of(W, b, vars.prim_alpha(l), k, j)[i];
      double div_u = 0;
      for (int d = 0; d < dims(); ++d) {
        rate(vars.bin_momentum(l, d), b, k, j, i) -= alpha * grad_p[d];
        div_u += divergence(vars.face_bin_velocity(l), d, b, k, j, i);
      }
      rate(vars.bin_pte(l), b, k, j, i) -= row_of(C, b, vars.closure_solids_pressure(l), k, j)[i] * div_u;
    }
  }
};

// The terms on `cells`, by the instance with the run's dimension and bin
// count fixed (1-8 bins), else the run-time one.
void nonconservative_terms(const std::string& name, const CellRange& cells, bool curvilinear, const FieldView& W,
                           const FieldView& C, const FieldView& A0, const FieldView& A1, const FieldView& A2,
                           const FieldView& dU, const VariableLayout& vars, const BlockGeometry& geom);

}  // namespace grainshock
