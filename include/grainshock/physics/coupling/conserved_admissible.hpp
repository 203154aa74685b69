#pragma once
// Whether one cell's conserved state is one the solver can run from: gas
// alpha rho > 0 and p > 0, every bin alpha rho >= 0, PTE >= 0 and internal
// energy > 0 where present, and the solids below the packing limit; with
// several gases every partial density in [0, alpha_g rho_g] (they sum to at
// most that) and alpha_g/(gamma-1) > 0. The
// check AMR prolongation falls back on (mesh/prolongation.hpp,
// KeepAdmissible), reading the conserved variables in place.
#include <Kokkos_Core.hpp>

#include "grainshock/physics/coupling/granular_model.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/granular/max_packing.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

struct ConservedStateAdmissible {
  VariableLayout vars;
  gas::IdealGas eos;
  BinSet bins;
  double alpha_max_single = 0.65;
  granular::PackingTable<> packing = packing_table_of(bins, alpha_max_single);

  KOKKOS_INLINE_FUNCTION bool operator()(const FieldView& U, int b, int k, int j, int i) const {
    double alpha[granular::kMaxBins], alpha_s = 0;
    for (int l = 0; l < vars.nbins; ++l) {
      const double arho = U(b, vars.bin_density(l), k, j, i);
      if (!(arho >= 0.0)) return false;
      alpha[l] = arho / bins.mat[l].density;
      alpha_s += alpha[l];
      if (arho > 0.0 && (!(U(b, vars.bin_pte(l), k, j, i) >= 0.0) || !(U(b, vars.bin_internal(l), k, j, i) > 0.0)))
        return false;
    }
    if (vars.nbins > 0 && !(alpha_s < granular::yu_standish_max_packing(packing, alpha)))
      return false;
    const double alpha_g = 1.0 - alpha_s;
    const double arho_g = U(b, vars.gas_density(), k, j, i);
    if (!(arho_g > 0.0) || !(alpha_g > 0.0)) return false;
    double kinetic = 0;
    for (int dd = 0; dd < vars.dim; ++dd) {
      const double m = U(b, vars.gas_momentum(dd), k, j, i);
      kinetic += 0.5 * m * m / arho_g;
    }
    if (!vars.multigas())
      return eos.pressure(arho_g / alpha_g, kinetic / alpha_g, U(b, vars.gas_energy(), k, j, i) / alpha_g) > 0.0;
    double partial_sum = 0;
    for (int s = 1; s < vars.nspecies; ++s) {
      const double partial = U(b, vars.gas_species_density(s), k, j, i);
      if (!(partial >= 0.0)) return false;
      partial_sum += partial;
    }
    const double factor = U(b, vars.gas_energy_factor(), k, j, i);
    return partial_sum <= arho_g && factor > 0.0 && (U(b, vars.gas_energy(), k, j, i) - kinetic) / factor > 0.0;
  }
};

}  // namespace grainshock
