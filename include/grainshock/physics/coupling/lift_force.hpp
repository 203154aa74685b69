#pragma once
// Magnus lift on every present bin (eq. 3.43), added to dU on interior
// cells: f_l = C_l alpha_l rho_g (v_g - v_l) x (curl v_g), the sign that
// gives eq. 5.1's f_y = C_l alpha rho_g (u_s - u_g)(dv_g/dx - du_g/dy). The
// gas takes -f_l, and its energy loses f_l . v_l, the work done on the bin,
// so mixture momentum and energy are unchanged. Central differences for the
// curl; 2D and 3D only. In r-z (x = r, y = z) the azimuthal vorticity
// du_r/dz - du_z/dr has no metric term, and (r, z, -theta) is right-handed,
// so the planar formula with omega_z = dv/dx - du/dy holds unchanged.
// DIM and NB fixed (> 0) give the same arithmetic with the loops unrolled,
// for parallel_for_vectorised; DIM = NB = 0 read both at run time.
#include <Kokkos_Core.hpp>
#include <string>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/physics/coupling/granular_model.hpp"
#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

KOKKOS_INLINE_FUNCTION void magnus_lift(double C_l, double alpha, double rho_g, const double slip[3],
                                        const double omega[3], double f[3]) {
  // slip = v_g - v_s
  const double c = C_l * alpha * rho_g;
  f[0] = c * (slip[1] * omega[2] - slip[2] * omega[1]);
  f[1] = c * (slip[2] * omega[0] - slip[0] * omega[2]);
  f[2] = c * (slip[0] * omega[1] - slip[1] * omega[0]);
}

template <int DIM = 0, int NB = 0>
struct LiftForce {
  static_assert((DIM == 0) == (NB == 0), "fix both counts or neither");
  FieldView W, dU;
  VariableLayout vars;
  BlockGeometry geom;
  double lift_coefficient;

  KOKKOS_FORCEINLINE_FUNCTION int dims() const {
    if constexpr (DIM > 0) {
      return DIM;
    } else {
      return vars.dim;
    }
  }

  // d(u_a)/d(x_c) of the gas, centred; components beyond dim are zero.
  KOKKOS_FORCEINLINE_FUNCTION double grad(int a, int c, int b, int k, int j, int i) const {
    if (a >= dims() || c >= dims()) return 0.0;
    const double* u = row_of(W, b, vars.prim_velocity(a), k, j);
    const long s = neighbour_stride(W, c);
    return (u[i + s] - u[i - s]) / (2.0 * geom.dx(b, c));
  }

  KOKKOS_FORCEINLINE_FUNCTION double& rate(int c, int b, int k, int j, int i) const { return row_of(dU, b, c, k, j)[i]; }

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    double ug[3] = {0, 0, 0};
    for (int d = 0; d < dims(); ++d) ug[d] = row_of(W, b, vars.prim_velocity(d), k, j)[i];
    const double omega[3] = {grad(2, 1, b, k, j, i) - grad(1, 2, b, k, j, i),
                             grad(0, 2, b, k, j, i) - grad(2, 0, b, k, j, i),
                             grad(1, 0, b, k, j, i) - grad(0, 1, b, k, j, i)};
    const double rho_g = row_of(W, b, vars.prim_density(), k, j)[i];
    // Branch-free: an absent bin's force is computed and selected away, so
    // that a row of cells can take the vector lanes.
    for_each_bin_of<NB>(vars.nbins, [&](const int l) {
      const double alpha = row_of(W, b, vars.prim_alpha(l), k, j)[i];
      const bool present = alpha > kAbsentAlpha;
      double a[3] = {0, 0, 0}, vs[3] = {0, 0, 0};
      for (int d = 0; d < dims(); ++d) {
        vs[d] = row_of(W, b, vars.prim_bin_velocity(l, d), k, j)[i];
        a[d] = ug[d] - vs[d];
      }
      double f[3];
      magnus_lift(lift_coefficient, alpha, rho_g, a, omega, f);
      double work = 0;
      for (int d = 0; d < dims(); ++d) {
        const double fd = present ? f[d] : 0.0;
        rate(vars.bin_momentum(l, d), b, k, j, i) += fd;
        rate(vars.gas_momentum(d), b, k, j, i) -= fd;
        work += fd * vs[d];
      }
      rate(vars.gas_energy(), b, k, j, i) -= work;
    });
  }
};

// The lift on `cells`, by the instance with the run's dimension (2 or 3)
// and bin count (1-8) fixed, else the run-time one.
void lift_force(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& dU,
                const VariableLayout& vars, const BlockGeometry& geom, double lift_coefficient);

}  // namespace grainshock
