#pragma once
// The Strang-split source step on every interior cell: loads the cell's
// mixture state, applies one half of the split (integrate_sources_half:
// drag/heat S_qD and pseudo-thermal S_Theta in the order of that half), and
// stores it back.
#include <Kokkos_Core.hpp>

#include "grainshock/physics/coupling/cell_state.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/coupling/source_terms.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

struct SourceModel {
  BinSet bins;
  coupling::GasTransport transport;
  coupling::SourceSwitches switches;
};

struct GranularSources {
  FieldView U;
  VariableLayout vars;
  gas::IdealGas eos;
  SourceModel model;
  double dt;
  bool pte_first;  // S_Theta then S_qD (before the transport step), else the reverse

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    MixtureCell c;
    c.nbins = vars.nbins;
    c.gas.alpha_rho = U(b, vars.gas_density(), k, j, i);
    for (int d = 0; d < vars.dim; ++d) c.gas.momentum[d] = U(b, vars.gas_momentum(d), k, j, i);
    c.gas.energy = U(b, vars.gas_energy(), k, j, i);
    for (int l = 0; l < vars.nbins; ++l) {
      BinCell& bin = c.bin[l];
      bin.alpha_rho = U(b, vars.bin_density(l), k, j, i);
      for (int d = 0; d < vars.dim; ++d) bin.momentum[d] = U(b, vars.bin_momentum(l, d), k, j, i);
      bin.pte = U(b, vars.bin_pte(l), k, j, i);
      bin.internal = U(b, vars.bin_internal(l), k, j, i);
    }
    coupling::integrate_sources_half(c, model.bins.mat, eos, model.transport, model.switches, vars.dim, dt,
                                     pte_first);
    for (int d = 0; d < vars.dim; ++d) U(b, vars.gas_momentum(d), k, j, i) = c.gas.momentum[d];
    U(b, vars.gas_energy(), k, j, i) = c.gas.energy;
    for (int l = 0; l < vars.nbins; ++l) {
      const BinCell& bin = c.bin[l];
      for (int d = 0; d < vars.dim; ++d) U(b, vars.bin_momentum(l, d), k, j, i) = bin.momentum[d];
      U(b, vars.bin_pte(l), k, j, i) = bin.pte;
      U(b, vars.bin_internal(l), k, j, i) = bin.internal;
    }
  }
};

}  // namespace grainshock
