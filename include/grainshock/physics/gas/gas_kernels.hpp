#pragma once
// Gas kernels over all blocks: primitive recovery and face fluxes.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/physics/gas/hllc.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock::gas {

// W = (rho, v, p) from U, ghosts included.
struct ConservedToPrimitive {
  FieldView U, W;
  VariableLayout vars;
  IdealGas eos;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const double rho = U(b, vars.gas_density(), k, j, i);
    const double inv_rho = 1.0 / rho;
    double kinetic = 0;
    W(b, vars.prim_density(), k, j, i) = rho;
    for (int d = 0; d < vars.dim; ++d) {
      const double m = U(b, vars.gas_momentum(d), k, j, i);
      W(b, vars.prim_velocity(d), k, j, i) = m * inv_rho;
      kinetic += 0.5 * m * m * inv_rho;
    }
    W(b, vars.prim_pressure(), k, j, i) = eos.pressure(rho, kinetic, U(b, vars.gas_energy(), k, j, i));
  }
};

// HLLC fluxes on the faces normal to DIR of every block. Face i is the lower
// face of cell i. Where a reconstructed density or pressure is not positive,
// the face falls back to first-order (cell) values: those are positive
// whenever the cells are, and HLLC with Einfeldt speeds keeps them so.
//
// MULTIPHASE (bins present, eq. 4.1-4.3): the fluxes are scaled by the gas
// fraction on the face, alpha_g = 1 - (sum of the bins' upwinded alpha, from
// the granular face kernel, which runs first), the pressure leaves the
// momentum flux (it enters as -alpha_g grad p, a non-conservative term) and
// the interface pressure is stored in A for that term. HLLC's star-region
// flux equals the physical flux of its interface state (it satisfies the
// jump conditions across each wave), so removing p* leaves rho* u*^2.
template <int DIR, bool MULTIPHASE = false>
struct GasFaceFlux {
  FieldView W, F, A;
  VariableLayout vars;
  IdealGas eos;
  MusclScheme muscl;
  Reconstruction reconstruction;

  KOKKOS_INLINE_FUNCTION void load(const int b, const int k, const int j, const int i, const int c,
                                   double v[4]) const {
    constexpr int di = DIR == 0, dj = DIR == 1, dk = DIR == 2;
    for (int s = 0; s < 4; ++s) {
      const int o = s - 2;
      v[s] = W(b, c, k + o * dk, j + o * dj, i + o * di);
    }
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    GasPrimitive L, R;
    const int np = vars.num_gas();  // gas primitives only; bins follow in W
    double left[5], right[5], first_left[5], first_right[5];
    bool positive = true;
    for (int c = 0; c < np; ++c) {
      double v[4];
      load(b, k, j, i, c, v);
      first_left[c] = v[1];
      first_right[c] = v[2];
      if (reconstruction == Reconstruction::Muscl) {
        left[c] = muscl.upper_face(v[0], v[1], v[2]);
        right[c] = muscl.lower_face(v[1], v[2], v[3]);
      } else {
        left[c] = v[1];
        right[c] = v[2];
      }
    }
    const int ip = vars.prim_pressure(), ir = vars.prim_density();
    positive = left[ir] > 0.0 && right[ir] > 0.0 && left[ip] > 0.0 && right[ip] > 0.0;
    const double* wl = positive ? left : first_left;
    const double* wr = positive ? right : first_right;
    L.rho = wl[ir];
    R.rho = wr[ir];
    L.p = wl[ip];
    R.p = wr[ip];
    for (int d = 0; d < vars.dim; ++d) {
      L.u[d] = wl[vars.prim_velocity(d)];
      R.u[d] = wr[vars.prim_velocity(d)];
    }
    GasFlux f;
    InterfaceState face;
    hllc_flux(eos, L, R, DIR, f, face);
    double scale = 1.0;
    if (MULTIPHASE) {
      scale = 1.0 - A(b, vars.face_alpha_solid(), k, j, i);
      f.momentum[DIR] -= face.p;
      A(b, vars.face_gas_pressure(), k, j, i) = face.p;
    }
    F(b, vars.gas_density(), k, j, i) = scale * f.mass;
    for (int d = 0; d < vars.dim; ++d) F(b, vars.gas_momentum(d), k, j, i) = scale * f.momentum[d];
    F(b, vars.gas_energy(), k, j, i) = scale * f.energy;
    if (MULTIPHASE) add_displacement_flux(A(b, vars.face_dense_volume_flux(), k, j, i), L, R, b, k, j, i);
  }

  // The dense-packing flux F moves solids volume phi = sum F_l/rho_l [m/s]
  // through the face with no velocity behind it; the same volume of gas
  // moves the other way, carrying its density, momentum and enthalpy from
  // the side it leaves (upwind of -phi). Without it, wherever F acts, solids
  // volume would change with no matching gas volume and a uniform p, u
  // state across an alpha gradient would not stay uniform (docs/model.md,
  // "Dense-packing flux and the gas").
  KOKKOS_INLINE_FUNCTION void add_displacement_flux(const double phi, const GasPrimitive& L, const GasPrimitive& R,
                                                    const int b, const int k, const int j, const int i) const {
    if (phi == 0.0) return;
    const GasPrimitive& G = phi < 0.0 ? L : R;
    double v2 = 0;
    for (int d = 0; d < vars.dim; ++d) v2 += G.u[d] * G.u[d];
    const double gas_volume_flux = -phi;
    F(b, vars.gas_density(), k, j, i) += gas_volume_flux * G.rho;
    for (int d = 0; d < vars.dim; ++d) F(b, vars.gas_momentum(d), k, j, i) += gas_volume_flux * G.rho * G.u[d];
    F(b, vars.gas_energy(), k, j, i) += gas_volume_flux * (eos.energy_per_volume(G.rho, v2, G.p) + G.p);
  }
};

}  // namespace grainshock::gas
