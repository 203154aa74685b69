#pragma once
// The variable layout: which component of U holds which conserved quantity.
// Gas first (alpha_g rho_g, momentum per active dimension, total energy;
// with several gas species also alpha_g rho_g Y_s of species s = 1..n-1,
// species 0 being the rest, and the mixture's alpha_g/(gamma-1)), then each
// particle bin's fields contiguous: alpha rho, momentum, alpha rho E_pte
// (pseudo-thermal energy), alpha rho e (internal energy). Kernels read
// indices from this value type.
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

namespace grainshock {

struct VariableLayout {
  int dim = 1;
  int nbins = 0;
  int nspecies = 1;  // gas species; one gas adds no component
  bool force_budget = false;  // face quantities for the force budget (output.force_budget)

  KOKKOS_INLINE_FUNCTION bool multigas() const { return nspecies > 1; }

  // Conserved variables U.
  KOKKOS_INLINE_FUNCTION int gas_density() const { return 0; }
  KOKKOS_INLINE_FUNCTION int gas_momentum(int d) const { return 1 + d; }
  KOKKOS_INLINE_FUNCTION int gas_energy() const { return 1 + dim; }
  // Several gases (multigas()): partial density of species s >= 1, and
  // alpha_g/(gamma-1) of the mixture, advected in quasi-conservative form
  // (docs/model.md, "Several gases").
  KOKKOS_INLINE_FUNCTION int gas_species_density(int s) const { return 1 + dim + s; }
  KOKKOS_INLINE_FUNCTION int gas_energy_factor() const { return 1 + dim + nspecies; }
  KOKKOS_INLINE_FUNCTION int num_gas() const { return dim + 2 + (nspecies > 1 ? nspecies : 0); }
  KOKKOS_INLINE_FUNCTION int per_bin() const { return dim + 3; }
  KOKKOS_INLINE_FUNCTION int bin_density(int l) const { return num_gas() + l * per_bin(); }
  KOKKOS_INLINE_FUNCTION int bin_momentum(int l, int d) const { return bin_density(l) + 1 + d; }
  KOKKOS_INLINE_FUNCTION int bin_pte(int l) const { return bin_density(l) + 1 + dim; }
  KOKKOS_INLINE_FUNCTION int bin_internal(int l) const { return bin_density(l) + 2 + dim; }
  KOKKOS_INLINE_FUNCTION int num_conserved() const { return num_gas() + nbins * per_bin(); }

  // Primitive variables W: gas (rho_g, velocity, p; with several gases the
  // mass fractions Y_s, s >= 1, and 1/(gamma-1)), then per bin (alpha,
  // velocity, Theta, T).
  KOKKOS_INLINE_FUNCTION int prim_density() const { return 0; }
  KOKKOS_INLINE_FUNCTION int prim_velocity(int d) const { return 1 + d; }
  KOKKOS_INLINE_FUNCTION int prim_pressure() const { return 1 + dim; }
  KOKKOS_INLINE_FUNCTION int prim_mass_fraction(int s) const { return 1 + dim + s; }
  KOKKOS_INLINE_FUNCTION int prim_energy_factor() const { return 1 + dim + nspecies; }
  KOKKOS_INLINE_FUNCTION int prim_alpha(int l) const { return num_gas() + l * per_bin(); }
  KOKKOS_INLINE_FUNCTION int prim_bin_velocity(int l, int d) const { return prim_alpha(l) + 1 + d; }
  KOKKOS_INLINE_FUNCTION int prim_theta(int l) const { return prim_alpha(l) + 1 + dim; }
  KOKKOS_INLINE_FUNCTION int prim_temperature(int l) const { return prim_alpha(l) + 2 + dim; }
  KOKKOS_INLINE_FUNCTION int num_primitive() const { return num_gas() + nbins * per_bin(); }

  // Cell closures C (granular runs only): mixture compaction speed, mixture
  // packing limit, then per bin the solids pressure without and with friction.
  KOKKOS_INLINE_FUNCTION int closure_compaction_speed() const { return 0; }
  KOKKOS_INLINE_FUNCTION int closure_alpha_max() const { return 1; }
  KOKKOS_INLINE_FUNCTION int closure_solids_pressure(int l) const { return 2 + 2 * l; }
  KOKKOS_INLINE_FUNCTION int closure_friction_pressure(int l) const { return 3 + 2 * l; }
  KOKKOS_INLINE_FUNCTION int num_closures() const { return 2 + 2 * nbins; }

  // Face quantities per direction (granular runs and runs with several
  // gases only): interface gas pressure, sum of upwinded solids fractions,
  // sum of alpha u (= mdot/rho_s), the part of that sum the dense-packing
  // flux F carries (sum F/rho_s, the solids volume F moves, which displaces
  // as much gas), then each bin's upwinded normal velocity; last, with
  // several gases, the gas volume flux alpha_g u (the gas mass flux over its
  // upwind density), which advects 1/(gamma-1) (a gas-only run with several
  // gases holds only that one).
  KOKKOS_INLINE_FUNCTION int face_gas_pressure() const { return 0; }
  KOKKOS_INLINE_FUNCTION int face_alpha_solid() const { return 1; }
  KOKKOS_INLINE_FUNCTION int face_alpha_velocity() const { return 2; }
  KOKKOS_INLINE_FUNCTION int face_dense_volume_flux() const { return 3; }
  KOKKOS_INLINE_FUNCTION int face_bin_velocity(int l) const { return 4 + l; }
  KOKKOS_INLINE_FUNCTION int face_gas_volume_flux() const { return nbins > 0 ? 4 + nbins : 0; }
  // With output.force_budget only: each bin's intergranular-stress part of
  // its normal momentum flux (diagnostics/force_budget.hpp).
  KOKKOS_INLINE_FUNCTION int face_bin_pressure(int l) const {
    return (nbins > 0 ? 4 + nbins : 0) + (nspecies > 1 ? 1 : 0) + l;
  }
  KOKKOS_INLINE_FUNCTION int num_face() const {
    return (nbins > 0 ? 4 + nbins : 0) + (nspecies > 1 ? 1 : 0) + (force_budget ? nbins : 0);
  }
  // Whether the run needs the face quantities A at all.
  KOKKOS_INLINE_FUNCTION bool needs_face_quantities() const { return nbins > 0 || nspecies > 1; }

  std::vector<std::string> conserved_names() const;
};

}  // namespace grainshock
