#pragma once
// Primitive description of a mixture state (what decks give) and its
// conversion to the conserved layout.
#include <Kokkos_Core.hpp>

#include "grainshock/physics/coupling/cell_state.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

// The largest conserved vector a cell can have: 3D gas with kMaxSpecies
// species + kMaxBins bins.
constexpr int kMaxConserved = 5 + gas::kMaxSpecies + 6 * granular::kMaxBins;

struct BinPrimitive {
  double alpha = 0, u[3] = {0, 0, 0}, theta = 0, T = 300;
};

struct MixturePrimitive {
  gas::GasPrimitive gas;  // rho is the gas material density rho_g
  double mass_fraction[gas::kMaxSpecies] = {1.0};  // of every gas species, the default (0) included
  BinPrimitive bin[granular::kMaxBins];
};

// The bins of a run: their count and materials, captured by value in kernels.
struct BinSet {
  int n = 0;
  BinMaterial mat[granular::kMaxBins];
};

KOKKOS_INLINE_FUNCTION double solids_fraction(const MixturePrimitive& w, int nbins) {
  double a = 0;
  for (int l = 0; l < nbins; ++l) a += w.bin[l].alpha;
  return a;
}

// Conserved components of `w` in the order of `vars` into out[0..num_conserved).
KOKKOS_INLINE_FUNCTION void mixture_to_conserved(const MixturePrimitive& w, const VariableLayout& vars,
                                                 const BinSet& bins, const gas::SpeciesSet& species, double* out) {
  const double alpha_g = 1.0 - solids_fraction(w, vars.nbins);
  double v2 = 0;
  for (int d = 0; d < vars.dim; ++d) v2 += w.gas.u[d] * w.gas.u[d];
  const double arho_g = alpha_g * w.gas.rho;
  out[vars.gas_density()] = arho_g;
  for (int d = 0; d < vars.dim; ++d) out[vars.gas_momentum(d)] = arho_g * w.gas.u[d];
  if (vars.multigas()) {
    const double factor = gas::mixture_energy_factor(species, w.mass_fraction);
    out[vars.gas_energy()] = alpha_g * (w.gas.p * factor + 0.5 * w.gas.rho * v2);
    for (int s = 1; s < vars.nspecies; ++s) out[vars.gas_species_density(s)] = arho_g * w.mass_fraction[s];
    out[vars.gas_energy_factor()] = alpha_g * factor;
  } else {
    out[vars.gas_energy()] = alpha_g * species.species_gas(0).energy_per_volume(w.gas.rho, v2, w.gas.p);
  }
  for (int l = 0; l < vars.nbins; ++l) {
    const BinPrimitive& b = w.bin[l];
    const double arho = b.alpha * bins.mat[l].density;
    out[vars.bin_density(l)] = arho;
    for (int d = 0; d < vars.dim; ++d) out[vars.bin_momentum(l, d)] = arho * b.u[d];
    out[vars.bin_pte(l)] = arho * 1.5 * b.theta;
    out[vars.bin_internal(l)] = arho * bins.mat[l].cv * b.T;
  }
}

}  // namespace grainshock
