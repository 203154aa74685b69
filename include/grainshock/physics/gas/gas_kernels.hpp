#pragma once
// Gas kernels over all blocks: primitive recovery and face fluxes.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/physics/gas/hllc.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/gas/species_primitives.hpp"
#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock::gas {

// One gas: W = (rho, v, p) from U, ghosts included, with a fixed dimension
// so that rows vectorise (parallel_for_vectorised).
template <int DIM>
struct OneGasConservedToPrimitive {
  FieldView U, W;
  IdealGas eos;

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const double rho = row_of(U, b, 0, k, j)[i];
    const double inv_rho = 1.0 / rho;
    double kinetic = 0;
    row_of(W, b, 0, k, j)[i] = rho;
    for (int d = 0; d < DIM; ++d) {
      const double m = row_of(U, b, 1 + d, k, j)[i];
      row_of(W, b, 1 + d, k, j)[i] = m * inv_rho;
      kinetic += 0.5 * m * m * inv_rho;
    }
    row_of(W, b, DIM + 1, k, j)[i] = eos.pressure(rho, kinetic, row_of(U, b, DIM + 1, k, j)[i]);
  }
};

// Several species: W = (rho, v, p, mass fractions, 1/(gamma-1)) from U,
// ghosts included, p = rho e (gamma-1) with the cell's gamma. (One gas
// takes OneGasConservedToPrimitive.)
struct MultigasConservedToPrimitive {
  FieldView U, W;
  VariableLayout vars;
  SpeciesSet species;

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
    const double E = U(b, vars.gas_energy(), k, j, i);
    W(b, vars.prim_pressure(), k, j, i) = (E - kinetic) / multigas_primitives(U, W, vars, species, 1.0, b, k, j, i);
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
//
// Several species: each side's gamma from its reconstructed 1/(gamma-1);
// the partial densities and alpha_g/(gamma-1) move with the gas through the
// face from the side of HLLC's contact (the star state of a quantity q per
// unit mass is rho*_K q_K, so its flux is the mass flux times q_K). The gas
// volume flux (mass flux over rho_K) goes to A for the non-conservative
// part of the 1/(gamma-1) advection (GasEnergyFactorAdvection). MULTIGAS
// is a template flag so that one gas compiles none of it. The solver runs
// one gas through OneGasFaceFlux (one_gas_face_flux.hpp, vectorised); this
// kernel with MULTIGAS = false is that kernel's reference in the tests.
template <int DIR, bool MULTIPHASE = false, bool MULTIGAS = false>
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
    constexpr int kMaxGasPrimitives = MULTIGAS ? 5 + kMaxSpecies : 5;
    double left[kMaxGasPrimitives], right[kMaxGasPrimitives], first_left[kMaxGasPrimitives],
        first_right[kMaxGasPrimitives];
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
    if (MULTIGAS && reconstruction == Reconstruction::Muscl) reconstruct_partial_densities(b, k, j, i, left, right);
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
    IdealGas eosL = eos, eosR = eos;
    if (MULTIGAS) {
      eosL.gamma = 1.0 + 1.0 / wl[vars.prim_energy_factor()];
      eosR.gamma = 1.0 + 1.0 / wr[vars.prim_energy_factor()];
      hllc_flux(eosL, eosR, L, R, DIR, f, face);
    } else {
      hllc_flux(eos, L, R, DIR, f, face);
    }
    double scale = 1.0;
    if (MULTIPHASE) {
      scale = 1.0 - A(b, vars.face_alpha_solid(), k, j, i);
      f.momentum[DIR] -= face.p;
      A(b, vars.face_gas_pressure(), k, j, i) = face.p;
    }
    F(b, vars.gas_density(), k, j, i) = scale * f.mass;
    for (int d = 0; d < vars.dim; ++d) F(b, vars.gas_momentum(d), k, j, i) = scale * f.momentum[d];
    F(b, vars.gas_energy(), k, j, i) = scale * f.energy;
    if (MULTIGAS) {
      // Upwind by the contact: face.un is s* in the star region, and the
      // supersonic side's own velocity (of the same sign) otherwise.
      const double* up = face.un >= 0.0 ? wl : wr;
      const double volume_flux = scale * f.mass / up[ir];
      for (int sp = 1; sp < vars.nspecies; ++sp)
        F(b, vars.gas_species_density(sp), k, j, i) = scale * f.mass * up[vars.prim_mass_fraction(sp)];
      F(b, vars.gas_energy_factor(), k, j, i) = volume_flux * up[vars.prim_energy_factor()];
      A(b, vars.face_gas_volume_flux(), k, j, i) = volume_flux;
    }
    if (MULTIPHASE)
      add_displacement_flux(A(b, vars.face_dense_volume_flux(), k, j, i), L, R, wl, wr, eosL, eosR, b, k, j, i);
  }

  // Several species: the face density and mass fractions from the limited
  // reconstruction of each partial density rho Y_s (the default species'
  // rho - sum of the others), summed. Where rho R = sum rho Y_s R_s is
  // uniform (one temperature and pressure across a material interface) the
  // partial densities' slopes are proportional, every limiter (homogeneous
  // of degree one in its slopes) scales them alike, and rho R stays uniform
  // on the faces and so in the cells: the temperature does not wander where
  // the gases mix, and with it no spurious heat exchange with the grains.
  KOKKOS_INLINE_FUNCTION void reconstruct_partial_densities(const int b, const int k, const int j, const int i,
                                                            double* left, double* right) const {
    double rho[4], rest[4];
    load(b, k, j, i, vars.prim_density(), rho);
    for (int m = 0; m < 4; ++m) rest[m] = rho[m];
    double partial_left[kMaxSpecies], partial_right[kMaxSpecies];
    for (int sp = 1; sp < vars.nspecies; ++sp) {
      double q[4];
      load(b, k, j, i, vars.prim_mass_fraction(sp), q);
      for (int m = 0; m < 4; ++m) {
        q[m] *= rho[m];
        rest[m] -= q[m];
      }
      partial_left[sp] = muscl.upper_face(q[0], q[1], q[2]);
      partial_right[sp] = muscl.lower_face(q[1], q[2], q[3]);
    }
    double rho_left = muscl.upper_face(rest[0], rest[1], rest[2]);
    double rho_right = muscl.lower_face(rest[1], rest[2], rest[3]);
    for (int sp = 1; sp < vars.nspecies; ++sp) {
      rho_left += partial_left[sp];
      rho_right += partial_right[sp];
    }
    left[vars.prim_density()] = rho_left;
    right[vars.prim_density()] = rho_right;
    for (int sp = 1; sp < vars.nspecies; ++sp) {
      left[vars.prim_mass_fraction(sp)] = partial_left[sp] / rho_left;
      right[vars.prim_mass_fraction(sp)] = partial_right[sp] / rho_right;
    }
  }

  // The dense-packing flux F moves solids volume phi = sum F_l/rho_l [m/s]
  // through the face with no velocity behind it; the same volume of gas
  // moves the other way, carrying its density, momentum and enthalpy from
  // the side it leaves (upwind of -phi). Without it, wherever F acts, solids
  // volume would change with no matching gas volume and a uniform p, u
  // state across an alpha gradient would not stay uniform (docs/model.md,
  // "Dense-packing flux and the gas").
  KOKKOS_INLINE_FUNCTION void add_displacement_flux(const double phi, const GasPrimitive& L, const GasPrimitive& R,
                                                    const double* wl, const double* wr, const IdealGas& eosL,
                                                    const IdealGas& eosR, const int b, const int k, const int j,
                                                    const int i) const {
    if (phi == 0.0) return;
    const bool from_left = phi < 0.0;
    const GasPrimitive& G = from_left ? L : R;
    const IdealGas& eosG = from_left ? eosL : eosR;
    double v2 = 0;
    for (int d = 0; d < vars.dim; ++d) v2 += G.u[d] * G.u[d];
    const double gas_volume_flux = -phi;
    F(b, vars.gas_density(), k, j, i) += gas_volume_flux * G.rho;
    for (int d = 0; d < vars.dim; ++d) F(b, vars.gas_momentum(d), k, j, i) += gas_volume_flux * G.rho * G.u[d];
    F(b, vars.gas_energy(), k, j, i) += gas_volume_flux * (eosG.energy_per_volume(G.rho, v2, G.p) + G.p);
    if (MULTIGAS) {
      const double* w = from_left ? wl : wr;
      for (int sp = 1; sp < vars.nspecies; ++sp)
        F(b, vars.gas_species_density(sp), k, j, i) += gas_volume_flux * G.rho * w[vars.prim_mass_fraction(sp)];
      F(b, vars.gas_energy_factor(), k, j, i) += gas_volume_flux * w[vars.prim_energy_factor()];
      A(b, vars.face_gas_volume_flux(), k, j, i) += gas_volume_flux;
    }
  }
};

}  // namespace grainshock::gas
