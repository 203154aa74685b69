#pragma once
// Primitive recovery of the species part of the gas state (runs with
// several gases), shared by the gas-only and the multiphase kernels.
#include <Kokkos_Core.hpp>

#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock::gas {

// The gas' 1/(gamma-1) of a cell with several species, and its mass
// fractions into W: the advected alpha_g/(gamma-1) over alpha_g, or (the
// conservative formulation) the mixture value of the mass fractions.
KOKKOS_INLINE_FUNCTION double multigas_primitives(const FieldView& U, const FieldView& W, const VariableLayout& vars,
                                                  const SpeciesSet& species, double alpha_g, int b, int k, int j,
                                                  int i) {
  const double inv_arho = 1.0 / U(b, vars.gas_density(), k, j, i);
  double extra[kMaxSpecies], Y[kMaxSpecies];
  for (int s = 1; s < vars.nspecies; ++s) {
    extra[s - 1] = U(b, vars.gas_species_density(s), k, j, i) * inv_arho;
    W(b, vars.prim_mass_fraction(s), k, j, i) = extra[s - 1];
  }
  double factor;
  if (species.conservative_energy_factor) {
    complete_mass_fractions(vars.nspecies, extra, Y);
    factor = mixture_energy_factor(species, Y);
  } else {
    factor = U(b, vars.gas_energy_factor(), k, j, i) / alpha_g;
  }
  W(b, vars.prim_energy_factor(), k, j, i) = factor;
  return factor;
}

}  // namespace grainshock::gas
