#pragma once
// The force budget of every bin (thesis Table 3.1 / 5.1, Fig. 5.13-5.14):
// the acceleration each momentum term gives the bin's grains in the current
// state, per direction. The hyperbolic terms are the solver's own discrete
// operators run one at a time into an empty right-hand side (so with the
// advection of momentum they add up to the bin's momentum rate of the
// transport step); drag and hindrance are the rates K (v_other - v_l) of
// the frozen coefficients the drag step starts from. Written with the
// snapshots where output.force_budget is on; runs without it pay nothing.
#include <Kokkos_Core.hpp>

#include "grainshock/physics/coupling/cell_state.hpp"
#include "grainshock/physics/coupling/source_kernel.hpp"
#include "grainshock/physics/coupling/source_terms.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

enum class ForceTerm : int { Drag = 0, Lift, Archimedes, Stress, Hindrance, Gravity };
constexpr int kForceTerms = 6;
// Snapshot names: binN.accel_<name>_<axis>.
inline const char* force_term_name(int t) {
  static const char* names[kForceTerms] = {"drag", "lift", "archimedes", "stress", "hindrance", "gravity"};
  return names[t];
}

// Component of term t, bin l, direction d in the budget field.
KOKKOS_INLINE_FUNCTION int force_budget_component(int t, int l, int d, const VariableLayout& v) {
  return (t * v.nbins + l) * v.dim + d;
}

// Copies the bin momentum rates of a right-hand side (dU) into term t of the
// budget, as momentum rates for now (to_acceleration divides).
struct TakeBinMomentumRates {
  FieldView dU, B;
  VariableLayout vars;
  int term;
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    for (int l = 0; l < vars.nbins; ++l)
      for (int d = 0; d < vars.dim; ++d)
        B(b, force_budget_component(term, l, d, vars), k, j, i) = dU(b, vars.bin_momentum(l, d), k, j, i);
  }
};

// Face fluxes holding only the bins' intergranular-stress part of their
// normal momentum flux along DIR (the face pressure the AUSM flux carries,
// as the face kernel stored it), everything else zero.
template <int DIR>
struct StressOnlyFlux {
  FieldView A, F;
  VariableLayout vars;
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    for (int c = 0; c < vars.num_conserved(); ++c) F(b, c, k, j, i) = 0.0;
    for (int l = 0; l < vars.nbins; ++l)
      F(b, vars.bin_momentum(l, DIR), k, j, i) = A(b, vars.face_bin_pressure(l), k, j, i);
  }
};

// Gas-bin drag and bin-bin hindrance momentum rates K (v_other - v_l), with
// the coefficients the drag step freezes (physics/coupling/source_terms.hpp).
struct DragRates {
  FieldView U, B;
  VariableLayout vars;
  BinSet bins;
  coupling::GasTransport transport;
  coupling::SourceSwitches switches;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    MixtureCell c;
    c.nbins = vars.nbins;
    c.gas.alpha_rho = U(b, vars.gas_density(), k, j, i);
    for (int d = 0; d < vars.dim; ++d) c.gas.momentum[d] = U(b, vars.gas_momentum(d), k, j, i);
    for (int l = 0; l < vars.nbins; ++l) {
      c.bin[l].alpha_rho = U(b, vars.bin_density(l), k, j, i);
      for (int d = 0; d < vars.dim; ++d) c.bin[l].momentum[d] = U(b, vars.bin_momentum(l, d), k, j, i);
    }
    coupling::FrozenState f;
    const BinMaterial* mat = bins.mat;
    coupling::freeze_state(c, mat, vars.dim, f);
    for (int l = 0; l < vars.nbins; ++l) {
      double drag[3] = {0, 0, 0}, hindrance[3] = {0, 0, 0};
      if (f.present[l]) {
        if (switches.drag && f.gas) {
          const double K = coupling::gas_bin_drag_coefficient(f, mat, transport, l);
          for (int d = 0; d < vars.dim; ++d) drag[d] = K * (f.v_g[d] - f.v[l][d]);
        }
        if (switches.bin_drag)
          for (int m = 0; m < vars.nbins; ++m) {
            if (m == l || !f.present[m]) continue;
            const double K = coupling::bin_bin_drag_coefficient(f, mat, switches, l, m);
            for (int d = 0; d < vars.dim; ++d) hindrance[d] += K * (f.v[m][d] - f.v[l][d]);
          }
      }
      for (int d = 0; d < vars.dim; ++d) {
        B(b, force_budget_component(static_cast<int>(ForceTerm::Drag), l, d, vars), k, j, i) = drag[d];
        B(b, force_budget_component(static_cast<int>(ForceTerm::Hindrance), l, d, vars), k, j, i) = hindrance[d];
      }
    }
  }
};

// Momentum rates to accelerations: divided by the bin's alpha rho; zero
// where the bin is absent (below coupling::bin_present).
struct RatesToAccelerations {
  FieldView U, B;
  VariableLayout vars;
  BinSet bins;
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    for (int l = 0; l < vars.nbins; ++l) {
      BinCell cell;
      cell.alpha_rho = U(b, vars.bin_density(l), k, j, i);
      const bool present = coupling::bin_present(cell, bins.mat[l]);
      for (int t = 0; t < kForceTerms; ++t)
        for (int d = 0; d < vars.dim; ++d) {
          double& a = B(b, force_budget_component(t, l, d, vars), k, j, i);
          a = present ? a / cell.alpha_rho : 0.0;
        }
    }
  }
};

}  // namespace grainshock
