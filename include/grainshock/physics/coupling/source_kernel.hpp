#pragma once
// The Strang-split source step on every interior cell: loads the cell's
// mixture state, applies one half of the split (integrate_sources_half:
// drag/heat S_qD and pseudo-thermal S_Theta in the order of that half), and
// stores it back. NB fixes the bin count at compile time (0: the run-time
// count; the solver dispatches with with_bin_count), which sizes the cell,
// the frozen state and the drag system to the run's bins.
#include <Kokkos_Core.hpp>

#include "grainshock/physics/coupling/cell_state.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/coupling/source_terms.hpp"
#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

struct SourceModel {
  BinSet bins;
  coupling::GasTransport transport;
  coupling::SourceSwitches switches;
};

template <int NB>
struct GranularSources {
  FieldView U;
  VariableLayout vars;
  gas::IdealGas eos;
  gas::SpeciesSet species;
  SourceModel model;
  double dt;
  bool pte_first;  // S_Theta then S_qD (before the transport step), else the reverse
  // Pr^(1/3) of the one gas, once per launch (several gases: per cell).
  double prandtl_cbrt = coupling::gas_prandtl_cbrt(model.transport, eos);

  KOKKOS_INLINE_FUNCTION int bin_count() const {
    if constexpr (NB > 0) {
      return NB;
    } else {
      return vars.nbins;
    }
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const int nbins = bin_count();
    MixtureCellOf<NB> c;
    c.nbins = nbins;
    c.gas.alpha_rho = U(b, vars.gas_density(), k, j, i);
    for (int d = 0; d < vars.dim; ++d) c.gas.momentum[d] = U(b, vars.gas_momentum(d), k, j, i);
    c.gas.energy = U(b, vars.gas_energy(), k, j, i);
    for (int l = 0; l < nbins; ++l) {
      BinCell& bin = c.bin[l];
      bin.alpha_rho = U(b, vars.bin_density(l), k, j, i);
      for (int d = 0; d < vars.dim; ++d) bin.momentum[d] = U(b, vars.bin_momentum(l, d), k, j, i);
      bin.pte = U(b, vars.bin_pte(l), k, j, i);
      bin.internal = U(b, vars.bin_internal(l), k, j, i);
    }
    gas::IdealGas cell_gas = eos;
    coupling::GasTransport transport = model.transport;
    double pr13 = prandtl_cbrt;
    if (vars.multigas()) {
      cell_gas_of_mixture(c, b, k, j, i, cell_gas, transport);
      pr13 = coupling::gas_prandtl_cbrt(transport, cell_gas);
    }
    coupling::integrate_sources_half(c, model.bins.mat, cell_gas, transport, model.switches, vars.dim, dt,
                                     pte_first, pr13);
    for (int d = 0; d < vars.dim; ++d) U(b, vars.gas_momentum(d), k, j, i) = c.gas.momentum[d];
    U(b, vars.gas_energy(), k, j, i) = c.gas.energy;
    for (int l = 0; l < nbins; ++l) {
      const BinCell& bin = c.bin[l];
      for (int d = 0; d < vars.dim; ++d) U(b, vars.bin_momentum(l, d), k, j, i) = bin.momentum[d];
      U(b, vars.bin_pte(l), k, j, i) = bin.pte;
      U(b, vars.bin_internal(l), k, j, i) = bin.internal;
    }
  }

  // Several gases: the cell's gamma (advected, or from the mass fractions in
  // the conservative formulation), R, viscosity and conductivity. The
  // sources move no gas volume or species, so these hold over the step.
  KOKKOS_INLINE_FUNCTION void cell_gas_of_mixture(const MixtureCellOf<NB>& c, int b, int k, int j, int i,
                                                  gas::IdealGas& cell_gas, coupling::GasTransport& transport) const {
    double alpha_s = 0;
    for (int l = 0; l < bin_count(); ++l) alpha_s += c.bin[l].alpha_rho / model.bins.mat[l].density;
    double extra[gas::kMaxSpecies], Y[gas::kMaxSpecies];
    for (int s = 1; s < vars.nspecies; ++s) extra[s - 1] = U(b, vars.gas_species_density(s), k, j, i) / c.gas.alpha_rho;
    gas::complete_mass_fractions(vars.nspecies, extra, Y);
    cell_gas = species.conservative_energy_factor
                   ? gas::mixture_gas(species, Y)
                   : gas::gas_with_energy_factor(species, Y, U(b, vars.gas_energy_factor(), k, j, i) / (1.0 - alpha_s));
    transport.viscosity = gas::wilke_mixture_property(species, Y, species.viscosity);
    transport.conductivity = gas::wilke_mixture_property(species, Y, species.conductivity);
    transport.cp = 0.0;  // from the cell's gamma and R
  }
};

}  // namespace grainshock
