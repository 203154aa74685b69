#pragma once
// The Strang-split source step on every interior cell: loads the cell's
// mixture state, applies one half of the split (integrate_sources_half:
// drag/heat S_qD and pseudo-thermal S_Theta in the order of that half), and
// stores it back. NB fixes the bin count at compile time (0: the run-time
// count; the solver dispatches with with_bin_count), which sizes the cell,
// the frozen state and the drag system to the run's bins.
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <string>

#include "grainshock/core/unroll.hpp"
#include "grainshock/mesh/cell_policy.hpp"

#include "grainshock/physics/coupling/cell_state.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/coupling/source_half_of_masses.hpp"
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
    MixtureCellOf<NB> c;
    load_cell(b, k, j, i, c);
    gas::IdealGas cell_gas = eos;
    coupling::GasTransport transport = model.transport;
    double pr13 = prandtl_cbrt;
    if (vars.multigas()) {
      cell_gas_of_mixture(c, b, k, j, i, cell_gas, transport);
      pr13 = coupling::gas_prandtl_cbrt(transport, cell_gas);
    }
    coupling::integrate_sources_half(c, model.bins.mat, cell_gas, transport, model.switches, vars.dim, dt,
                                     pte_first, pr13);
    store_cell(b, k, j, i, c);
  }

  // The host's rows (parallel_for_row_chunks), NB fixed and one gas: the
  // coefficients of the first sub-step (K_gm and h_m, with their pow) of
  // kLaneChunk cells on the vector lanes, every cell of the chunk on a lane
  // (as in VectorisedWholeRows: libmvec's pow must not meet libm's in one
  // run), then the integration: on the lanes too (integrate_on_lanes) with
  // the coupled drag, else (pairwise drag) cell by cell.
  void chunk(const int b, const int k, const int j, const int i0, const int ihi) const {
    bool materials = true;  // as a deck's: what the lanes take for granted
    for (int l = 0; l < NB; ++l)
      materials = materials && model.bins.mat[l].density > 0.0 && model.bins.mat[l].diameter > 0.0;
    if (!materials) {
      for (int i = i0; i < std::min(i0 + kLaneChunk, ihi); ++i) (*this)(b, k, j, i);
    } else if (vars.dim == 1) {
      chunk_of_dim<1>(b, k, j, i0, ihi);
    } else if (vars.dim == 2) {
      chunk_of_dim<2>(b, k, j, i0, ihi);
    } else {
      chunk_of_dim<3>(b, k, j, i0, ihi);
    }
  }

  template <int DIM>
  void chunk_of_dim(const int b, const int k, const int j, const int i0, const int ihi) const {
    static_assert(NB > 0, "the chunks are for a fixed bin count");
    const int last = ihi - 1;
    const auto row = [&](int var) { return &U(b, var, k, j, 0); };
    const double* gas_mass = row(vars.gas_density());
    const double *gas_momentum[DIM], *bin_mass[NB], *bin_momentum[NB][DIM];
    for (int d = 0; d < DIM; ++d) {
      gas_momentum[d] = row(vars.gas_momentum(d));
      for (int l = 0; l < NB; ++l) bin_momentum[l][d] = row(vars.bin_momentum(l, d));
    }
    for (int l = 0; l < NB; ++l) bin_mass[l] = row(vars.bin_density(l));
    // A local copy: the lanes' stores then cannot alias it, so its loads
    // and tests leave the loop.
    BinMaterial mat[NB];
    for (int l = 0; l < NB; ++l) mat[l] = model.bins.mat[l];
    double K_gm[NB][kLaneChunk], h[NB][kLaneChunk], voidage[kLaneChunk];
    const int n = std::min(kLaneChunk, ihi - i0);
    // A chunk of gas alone (a tube's driver section) takes no pow: its K and
    // h are 0 and its voidage factor goes unused, as on the lanes.
    bool bins_present = false;
    for (int lane = 0; lane < n; ++lane)
      for (int l = 0; l < NB; ++l)
        bins_present = bins_present || bin_mass[l][i0 + lane] > coupling::kBinPresenceFloor * mat[l].density;
    const coupling::SourceSwitches& sw = model.switches;
    const bool on_lanes = sw.drag_scheme == coupling::DragScheme::Coupled && dt > 0.0;
    // Without a bin the half step changes nothing on the lanes (with PTE
    // off it still moves an absent bin's PTE to its internal energy).
    if (on_lanes && !bins_present && sw.pte) return;
    if (!bins_present) {
      for (int lane = 0; lane < kLaneChunk; ++lane) {
        voidage[lane] = 1.0;
        for (int l = 0; l < NB; ++l) K_gm[l][lane] = h[l][lane] = 0.0;
      }
    } else if (ergun_only(bin_mass, mat, i0, last)) {
      lane_coefficients<DIM, true>(gas_mass, gas_momentum, bin_mass, bin_momentum, mat, i0, last, K_gm, h, voidage);
    } else {
      lane_coefficients<DIM, false>(gas_mass, gas_momentum, bin_mass, bin_momentum, mat, i0, last, K_gm, h, voidage);
    }
    if (on_lanes) {
      if (pte_first)
        integrate_on_lanes<DIM, true>(b, k, j, i0, n, mat, K_gm, h, voidage);
      else
        integrate_on_lanes<DIM, false>(b, k, j, i0, n, mat, K_gm, h, voidage);
      return;
    }
    for (int lane = 0; lane < n; ++lane) {
      const int i = i0 + lane;
      MixtureCellOf<NB> c;
      load_cell(b, k, j, i, c);
      coupling::SourceCoefficientsOf<NB> coef;
      coupling::freeze_state_but_voidage(c, model.bins.mat, vars.dim, coef.f);
      coef.f.voidage_factor = voidage[lane];
      for (int l = 0; l < NB; ++l) {
        coef.K_gm[l] = K_gm[l][lane];
        coef.h[l] = h[l][lane];
      }
      coupling::sources_half_update(c, coef, model.bins.mat, eos, model.transport, model.switches, dt, pte_first);
      store_cell(b, k, j, i, c);
    }
  }

  // The half step of the cells i0 .. i0 + n - 1 on the vector lanes
  // (coupling/source_half_of_masses.hpp), with the lanes' coefficients; the
  // lanes past the row's end repeat its last cell, and are not stored.
  template <int DIM, bool PTE_FIRST>
  GS_FLATTEN void integrate_on_lanes(const int b, const int k, const int j, const int i0, const int n,
                          const BinMaterial (&mat)[NB], const double (&K_gm)[NB][kLaneChunk],
                          const double (&h)[NB][kLaneChunk], const double (&voidage)[kLaneChunk]) const {
    const coupling::SourceLaneParameters prm = coupling::lane_parameters_of(model.switches, model.transport, eos, dt);
    const auto row = [&](int var) { return &U(b, var, k, j, 0); };
    double *gas_mass = row(vars.gas_density()), *gas_energy = row(vars.gas_energy()), *gas_momentum[DIM];
    double *bin_mass[NB], *bin_momentum[NB][DIM], *bin_pte[NB], *bin_internal[NB];
    for (int d = 0; d < DIM; ++d) gas_momentum[d] = row(vars.gas_momentum(d));
    for (int l = 0; l < NB; ++l) {
      bin_mass[l] = row(vars.bin_density(l));
      bin_pte[l] = row(vars.bin_pte(l));
      bin_internal[l] = row(vars.bin_internal(l));
      for (int d = 0; d < DIM; ++d) bin_momentum[l][d] = row(vars.bin_momentum(l, d));
    }
    coupling::SourceCellsOfMasses<NB, DIM, kLaneChunk> cells;
    const int last = i0 + n - 1;
    for (int lane = 0; lane < kLaneChunk; ++lane) {
      const int i = i0 + lane < last ? i0 + lane : last;
      cells.m_g[lane] = gas_mass[i];
      cells.E_g[lane] = gas_energy[i];
      for (int d = 0; d < DIM; ++d) cells.p_g[d][lane] = gas_momentum[d][i];
      for (int l = 0; l < NB; ++l) {
        cells.m[l][lane] = bin_mass[l][i];
        cells.pte[l][lane] = bin_pte[l][i];
        cells.e[l][lane] = bin_internal[l][i];
        for (int d = 0; d < DIM; ++d) cells.p[l][d][lane] = bin_momentum[l][d][i];
      }
    }
    GS_VECTOR_LOOP
    for (int lane = 0; lane < kLaneChunk; ++lane)
      cells.template update<PTE_FIRST>(lane, K_gm, h, voidage, mat, prm);
    for (int lane = 0; lane < n; ++lane) {
      const int i = i0 + lane;
      gas_energy[i] = cells.E_g[lane];
      for (int d = 0; d < DIM; ++d) gas_momentum[d][i] = cells.p_g[d][lane];
      for (int l = 0; l < NB; ++l) {
        bin_pte[l][i] = cells.pte[l][lane];
        bin_internal[l][i] = cells.e[l][lane];
        for (int d = 0; d < DIM; ++d) bin_momentum[l][d][i] = cells.p[l][d][lane];
      }
    }
  }

  // Whether every lane of the chunk (those past `last` repeating it) has
  // alpha_g < 0.8, as gas_bin_coefficients_of_masses computes it: a packed
  // bed's chunk then takes the Ergun drag alone, without Wen-Yu's two pow
  // (the same values: Gidaspow's switch selects Ergun there).
  bool ergun_only(const double* const (&bin_mass)[NB], const BinMaterial (&mat)[NB], const int i0,
                  const int last) const {
    for (int lane = 0; lane < kLaneChunk; ++lane) {  // a dilute chunk stops at its first cell
      const int i = i0 + lane < last ? i0 + lane : last;
      double alpha_t = 0.0;
      for (int l = 0; l < NB; ++l) alpha_t += granular::detail::nonneg(bin_mass[l][i] / mat[l].density);
      if (!(granular::rdf_gas_fraction(alpha_t) < granular::kGidaspowAlphaSwitch)) return false;
    }
    return true;
  }

  // K_gm, h_m and the voidage factor of the cells i0 .. i0 + kLaneChunk - 1
  // (those past `last` repeat it), one cell per vector lane.
  template <int DIM, bool ERGUN_ONLY>
  void lane_coefficients(const double* gas_mass, const double* const (&gas_momentum)[DIM],
                         const double* const (&bin_mass)[NB], const double* const (&bin_momentum)[NB][DIM],
                         const BinMaterial (&mat)[NB], const int i0, const int last, double (&K_gm)[NB][kLaneChunk],
                         double (&h)[NB][kLaneChunk], double (&voidage)[kLaneChunk]) const {
    const coupling::GasTransport transport = model.transport;
    const coupling::SourceSwitches switches = model.switches;
    const double pr13 = prandtl_cbrt;
    GS_VECTOR_LOOP
    for (int lane = 0; lane < kLaneChunk; ++lane) {
      const int i = i0 + lane < last ? i0 + lane : last;
      double m_g = gas_mass[i], p_g[DIM], m[NB], p[NB][DIM];
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) p_g[d] = gas_momentum[d][i];
      GS_UNROLL
      for (int l = 0; l < NB; ++l) {
        m[l] = bin_mass[l][i];
        GS_UNROLL
        for (int d = 0; d < DIM; ++d) p[l][d] = bin_momentum[l][d][i];
      }
      double K[NB], hl[NB];
      coupling::gas_bin_coefficients_of_masses<NB, DIM, ERGUN_ONLY>(m_g, p_g, m, p, mat, transport, switches, pr13,
                                                                    K, hl, voidage[lane]);
      GS_UNROLL
      for (int l = 0; l < NB; ++l) {
        K_gm[l][lane] = K[l];
        h[l][lane] = hl[l];
      }
    }
  }

  KOKKOS_INLINE_FUNCTION void load_cell(const int b, const int k, const int j, const int i, MixtureCellOf<NB>& c) const {
    const int nbins = bin_count();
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
  }

  KOKKOS_INLINE_FUNCTION void store_cell(const int b, const int k, const int j, const int i,
                                         const MixtureCellOf<NB>& c) const {
    for (int d = 0; d < vars.dim; ++d) U(b, vars.gas_momentum(d), k, j, i) = c.gas.momentum[d];
    U(b, vars.gas_energy(), k, j, i) = c.gas.energy;
    for (int l = 0; l < bin_count(); ++l) {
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

// One half of the Strang-split sources on `cells` (src/physics/source_kernels.cpp).
void granular_sources(const std::string& name, const CellRange& cells, const FieldView& U, const VariableLayout& vars,
                      const gas::IdealGas& eos, const gas::SpeciesSet& species, const SourceModel& model, double dt,
                      bool before_transport);

}  // namespace grainshock
