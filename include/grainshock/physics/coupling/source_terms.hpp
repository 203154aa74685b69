#pragma once
// Strang-split source integrators of the gas + polydisperse granular model
// (dissertation 4.3, eq. 4.24-4.50, with the corrections listed in docs/model.md):
//   S^{2 dt} = S_qD^dt( S_Theta^dt( S_qD^dt( S_Theta^dt(U) ) ) )   (4.29)
// integrate_drag_heat is S_qD (drag, bin-bin drag, convective heat),
// integrate_pte is S_Theta (viscous damping, slip production and collisional
// dissipation of the pseudo-thermal energy). Both act on one cell and are
// pure device functions. Mass (every alpha rho) is never changed.
//
// Coefficients (K_gm, K_lm, h_m, xi_slip, c_gamma, g0) are evaluated once
// from the state at the start of each sub-step and frozen over it.
//
// Energy. The total energy of a cell is
//   E_tot = alpha_g rho_g E_g + sum_l [ |p_l|^2/(2 alpha_l rho_l)   (granular kinetic)
//                                     + alpha_l rho_l E_l            (PTE)
//                                     + alpha_l rho_l e_l ]          (internal).
// The granular kinetic energy is not stored, so it is balanced against the
// gas energy: each sub-step changes the stored energies by exactly minus the
// change in granular kinetic energy and E_tot is conserved to round-off.
//   S_qD:  gas E    += sum_m Delta e_gm - sum_m Delta KE_m            (4.41)
//          bin e_m  -= Delta e_gm                                     (4.42)
//          (Delta KE_m includes the bin-bin drag; the kinetic energy that
//          drag dissipates - gas-bin and bin-bin alike - stays in the gas
//          as internal energy, as 4.41 has it.)
//   S_Theta: gas E  += phi_visc - phi_slip  (integrated)              (4.50)
//          bin PTE   = 3/2 alpha rho Theta_new                        (4.48)
//          bin e    += gamma (integrated)                             (4.49)
//
// Floors. A bin takes part only if alpha rho > kBinPresenceFloor * rho_mat
// (i.e. alpha > 1e-12): below that its velocity p/(alpha rho) is noise from
// the transport step and it carries no meaningful mass; it is left exactly as
// it is (mass, momentum, PTE, internal). The gas takes part only if
// alpha_g rho_g > kGasMassFloor. Every other division is by a mass above its
// floor, by a heat capacity > 0, or by a sum that contains one.

#include <Kokkos_Core.hpp>

#include <cmath>

#include "grainshock/physics/coupling/cell_state.hpp"
#include "grainshock/physics/coupling/drag_update.hpp"
#include "grainshock/physics/coupling/heat_update.hpp"
#include "grainshock/physics/coupling/pte_update.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/granular/bin_arrays.hpp"
#include "grainshock/physics/granular/drag.hpp"
#include "grainshock/physics/granular/heat_transfer.hpp"
#include "grainshock/physics/granular/pair_restitution.hpp"
#include "grainshock/physics/granular/pte_terms.hpp"
#include "grainshock/physics/granular/radial_distribution.hpp"

namespace grainshock {
namespace coupling {

using gas::IdealGas;

// How the drag of several phases is combined (see drag_update.hpp).
//   Coupled: one backward-Euler solve of all pairs together; reduces to the
//     corrected 4.33/4.35 for one pair; order-free; dt -> inf gives the
//     common velocity. Default.
//   PairwiseSequential: the corrected 4.33/4.35 applied pair by pair, each
//     with the current velocities and the frozen K, in the fixed order
//     gas-bin 0, gas-bin 1, ..., gas-bin M-1, then bin-bin (0,1), (0,2), ...,
//     (0,M-1), (1,2), ..., (M-2,M-1) (absent bins skipped). Also conservative
//     and never overshoots, but order dependent, and for M >= 2 one sub-step
//     with dt -> inf does not reach the common velocity.
enum class DragScheme : int { Coupled = 0, PairwiseSequential = 1 };

struct SourceSwitches {
  bool drag = true, bin_drag = true, heat_transfer = true, pte = true;
  // Additions to the requested interface (defaults are the thesis model):
  DragScheme drag_scheme = DragScheme::Coupled;
  granular::RdfModel rdf = granular::RdfModel::Lebowitz;  // g0 in K_lm, xi_slip, c_gamma
};

struct GasTransport {
  double viscosity = 1.8e-5;  // Pa s
  double conductivity = 0.026;  // W/(m K)
  double cp = 0.0;  // J/(kg K); <= 0 means gamma R/(gamma - 1) from the EOS
};

// Relative presence floor of a bin: alpha rho > kBinPresenceFloor * rho_mat.
constexpr double kBinPresenceFloor = 1e-12;
// Gas presence floor (kg/m^3); far below any gas in the scenes (the explosion
// background, 10 Pa argon at 100 K, is ~4e-4 kg/m^3), so it acts only on a
// corrupted or vacuum state.
constexpr double kGasMassFloor = 1e-20;
// Slip production may take at most this fraction of the gas internal energy
// in one sub-step (summed over bins). Never active for a physical dt (the
// draw is ~alpha rho Theta, tiny against p/(gamma-1)); it keeps the gas
// pressure positive for absurd dt (e.g. dt -> inf with drag_dt_for_slip = 0).
constexpr double kSlipGasEnergyFraction = 0.5;

KOKKOS_INLINE_FUNCTION double gas_cv(const IdealGas& eos) {
  return eos.R / (eos.gamma - 1.0);
}
KOKKOS_INLINE_FUNCTION double gas_cp(const GasTransport& tr,
                                     const IdealGas& eos) {
  return tr.cp > 0.0 ? tr.cp : eos.gamma * eos.R / (eos.gamma - 1.0);
}

KOKKOS_FORCEINLINE_FUNCTION bool bin_present(const BinCell& b,
                                        const BinMaterial& m) {
  return (m.density > 0.0) & (m.diameter > 0.0) & (b.alpha_rho > kBinPresenceFloor * m.density);
}
KOKKOS_FORCEINLINE_FUNCTION bool gas_present(const GasCell& g) {
  return g.alpha_rho > kGasMassFloor;
}

// Gas kinetic and internal energy per volume (first `dim` components).
KOKKOS_INLINE_FUNCTION double gas_kinetic_energy(const GasCell& g, int dim) {
  double p2 = 0.0;
  for (int c = 0; c < dim; ++c) p2 += g.momentum[c] * g.momentum[c];
  return 0.5 * p2 / g.alpha_rho;
}
KOKKOS_INLINE_FUNCTION double gas_internal_energy(const GasCell& g, int dim) {
  return g.energy - gas_kinetic_energy(g, dim);
}

KOKKOS_INLINE_FUNCTION int clamp_dim(int dim) {
  return dim < 1 ? 1 : (dim > 3 ? 3 : dim);
}
KOKKOS_INLINE_FUNCTION int clamp_nbins(int n) {
  return n < 0 ? 0 : (n > granular::kMaxBins ? granular::kMaxBins : n);
}
// The bins a cell holds: NB when fixed at compile time (so loops over bins
// unroll), else the cell's run-time count.
template <int NB>
KOKKOS_INLINE_FUNCTION int cell_bin_count(const MixtureCellOf<NB>& c) {
  if constexpr (NB > 0) {
    return NB;
  } else {
    return clamp_nbins(c.nbins);
  }
}

// Pr^(1/3) of Gunn's Nusselt number, Pr = cp mu/lambda. The same for every
// bin of a cell, and for a whole run with one gas: the source kernel takes
// it once.
KOKKOS_INLINE_FUNCTION double gas_prandtl_cbrt(const GasTransport& tr,
                                               const IdealGas& eos) {
  return granular::prandtl_cbrt(gas_cp(tr, eos) * tr.viscosity /
                                tr.conductivity);
}

// Primitive quantities the coefficients need, taken once at the start of a
// sub-step (the "state 0" of 4.33-4.47). The per-bin arrays are sized to NB
// (bin_capacity) and set by freeze_state for the cell's bins only.
template <int NB>
struct FrozenStateOf {
  int nbins = NB, dim = 1;
  bool gas = false;
  double m_g = 0.0;      // alpha_g rho_g
  double alpha_g = 1.0;  // 1 - sum alpha_l, floored at kAlphaGasFloor
  double rho_g = 0.0;    // gas material density
  double voidage_factor = 1.0;  // Gidaspow's alpha_g^2.65, once per cell
  double v_g[3] = {0.0, 0.0, 0.0};
  bool present[bin_capacity<NB>];
  double alpha[bin_capacity<NB>];
  double d[bin_capacity<NB>];
  double v[bin_capacity<NB>][3];
  double sum_a_over_d = 0.0;  // sum_q alpha_q/d_q (for g0)

  KOKKOS_INLINE_FUNCTION int count() const {
    if constexpr (NB > 0) {
      return NB;
    } else {
      return nbins;
    }
  }
};
using FrozenState = FrozenStateOf<0>;

// The velocities of the frozen state (zero beyond dim, and for an absent
// bin or gas): all that S_qD changes of it.
template <int NB>
KOKKOS_FORCEINLINE_FUNCTION void freeze_velocities(const MixtureCellOf<NB>& c, FrozenStateOf<NB>& f) {
  for_each_bin_of<NB>(f.count(), [&](const int l) {
    GS_UNROLL
    for (int k = 0; k < 3; ++k)
      f.v[l][k] = (f.present[l] & (k < f.dim)) ? c.bin[l].momentum[k] / c.bin[l].alpha_rho : 0.0;
  });
  GS_UNROLL
  for (int k = 0; k < 3; ++k) f.v_g[k] = (f.gas & (k < f.dim)) ? c.gas.momentum[k] / f.m_g : 0.0;
}

// All of the frozen state but Gidaspow's voidage factor (a pow), for a
// caller that has it already.
template <int NB>
KOKKOS_FORCEINLINE_FUNCTION void freeze_state_but_voidage(const MixtureCellOf<NB>& c, const BinMaterial* mat,
                                                          int dim, FrozenStateOf<NB>& f) {
  f.nbins = cell_bin_count(c);
  f.dim = clamp_dim(dim);
  double alpha_t = 0.0, sum_a_over_d = 0.0;
  for_each_bin_of<NB>(f.count(), [&](const int l) {
    const double rho = mat[l].density;
    const double a_rho = granular::detail::nonneg(c.bin[l].alpha_rho / rho);
    const double a = rho > 0.0 ? a_rho : 0.0;
    f.alpha[l] = a;
    f.d[l] = mat[l].diameter;
    alpha_t += a;
    const double a_over_d = a / f.d[l];
    sum_a_over_d += f.d[l] > 0.0 ? a_over_d : 0.0;
    f.present[l] = bin_present(c.bin[l], mat[l]);
  });
  f.sum_a_over_d = sum_a_over_d;
  f.alpha_g = granular::rdf_gas_fraction(alpha_t);
  f.gas = gas_present(c.gas);
  f.m_g = c.gas.alpha_rho;
  f.rho_g = f.gas ? f.m_g / f.alpha_g : 0.0;
  freeze_velocities(c, f);
}

template <int NB>
KOKKOS_FORCEINLINE_FUNCTION void freeze_state(const MixtureCellOf<NB>& c, const BinMaterial* mat, int dim,
                                              FrozenStateOf<NB>& f) {
  freeze_state_but_voidage(c, mat, dim, f);
  f.voidage_factor = granular::gidaspow_voidage_factor(f.alpha_g);
}

KOKKOS_INLINE_FUNCTION double slip_speed(const double* a, const double* b,
                                         int dim) {
  double s = 0.0;
  for (int k = 0; k < dim; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return sqrt(s);
}
// Over all three components (those beyond dim are 0 in a frozen state, so
// this is the sum over dim), on arrays: a loop over cells can then keep the
// frozen state in registers.
KOKKOS_FORCEINLINE_FUNCTION double slip_speed(const double (&a)[3], const double (&b)[3]) {
  double s = 0.0;
  GS_UNROLL
  for (int k = 0; k < 3; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return sqrt(s);
}

// Frozen coefficients. The bins must be present and (for the gas ones) the
// gas too; the closures are those of include/grainshock/physics/granular.
// The gas-bin slips are summed over all three components (slip_speed on
// arrays).
// Gidaspow K_gm (3.39-3.42, corrected Cd switch).
template <int NB>
KOKKOS_FORCEINLINE_FUNCTION double gas_bin_drag_coefficient(
    const FrozenStateOf<NB>& f, const BinMaterial* mat, const GasTransport& tr,
    int l) {
  return granular::gidaspow_exchange_coefficient(
      f.alpha_g, f.voidage_factor, f.alpha[l], f.rho_g, tr.viscosity, mat[l].diameter,
      slip_speed(f.v_g, f.v[l]));
}
// Syamlal K_lm (5.3, with the leading factor 3 that 3.46 lacks); C_fr = 0, no
// Gera term; e_lm from granular/pair_restitution.hpp.
template <int NB>
KOKKOS_INLINE_FUNCTION double bin_bin_drag_coefficient(
    const FrozenStateOf<NB>& f, const BinMaterial* mat, const SourceSwitches& sw,
    int l, int m) {
  const double g0 = granular::radial_distribution(
      sw.rdf, f.alpha_g, f.sum_a_over_d, mat[l].diameter, mat[m].diameter);
  return granular::syamlal_drag_coefficient(
      f.alpha[l], mat[l].density, mat[l].diameter, f.alpha[m], mat[m].density,
      mat[m].diameter, g0, granular::pair_restitution(mat[l].restitution, mat[m].restitution),
      slip_speed(f.v[l], f.v[m], f.dim));
}
// Gunn h_m (3.50-3.53), Re of 3.53 with the gas material density,
// pr13 = gas_prandtl_cbrt(tr, eos).
template <int NB>
KOKKOS_FORCEINLINE_FUNCTION double gas_bin_heat_coefficient(
    const FrozenStateOf<NB>& f, const BinMaterial* mat, const GasTransport& tr,
    double pr13, int l) {
  const double re = granular::particle_reynolds(
      f.rho_g, slip_speed(f.v_g, f.v[l]), mat[l].diameter,
      tr.viscosity);
  return granular::gunn_heat_transfer_coefficient_of_pr13(
      f.alpha_g, f.alpha[l], tr.conductivity, mat[l].diameter, re, pr13);
}
KOKKOS_INLINE_FUNCTION double gas_bin_heat_coefficient(
    const FrozenState& f, const BinMaterial* mat, const IdealGas& eos,
    const GasTransport& tr, int l) {
  return gas_bin_heat_coefficient(f, mat, tr, gas_prandtl_cbrt(tr, eos), l);
}

// The frozen state of a sub-step and the gas-bin coefficients taken from it:
// Gidaspow K_gm and Gunn h_m of every present bin (0 for an absent bin, or
// without gas; h also 0 with heat transfer off). S_Theta changes no mass or
// momentum, so an S_qD after it uses these very coefficients; an S_Theta
// after S_qD needs only the new velocities and K_gm (refresh_after_drag).
template <int NB>
struct SourceCoefficientsOf {
  FrozenStateOf<NB> f;
  double K_gm[bin_capacity<NB>];
  double h[bin_capacity<NB>];
};

template <int NB>
KOKKOS_FORCEINLINE_FUNCTION double frozen_gas_bin_drag(const FrozenStateOf<NB>& f, const BinMaterial* mat,
                                                  const GasTransport& tr, int l) {
  const double K = gas_bin_drag_coefficient(f, mat, tr, l);
  return (f.gas & f.present[l]) ? K : 0.0;
}

struct GasBinCoefficients {
  double K_gm, h;
};
template <int NB>
KOKKOS_FORCEINLINE_FUNCTION GasBinCoefficients gas_bin_coefficients(const FrozenStateOf<NB>& f, const BinMaterial* mat,
                                                               const GasTransport& tr, const SourceSwitches& sw,
                                                               double pr13, int l) {
  const double h = gas_bin_heat_coefficient(f, mat, tr, pr13, l);
  return {frozen_gas_bin_drag(f, mat, tr, l), (sw.heat_transfer & f.gas & f.present[l]) ? h : 0.0};
}

template <int NB>
KOKKOS_INLINE_FUNCTION void gas_bin_coefficients(const MixtureCellOf<NB>& c, const BinMaterial* mat,
                                                 const GasTransport& tr, const SourceSwitches& sw, int dim,
                                                 double pr13, SourceCoefficientsOf<NB>& k) {
  freeze_state(c, mat, dim, k.f);
  for (int l = 0; l < k.f.count(); ++l) {
    const GasBinCoefficients gb = gas_bin_coefficients(k.f, mat, tr, sw, pr13, l);
    k.K_gm[l] = gb.K_gm;
    k.h[l] = gb.h;
  }
}

// gas_bin_coefficients of the state freeze_state would take, from a cell's
// masses m and momenta p alone and in scalars: what the host's source rows
// put on the vector lanes, where GCC keeps no frozen-state struct in
// registers. The same arithmetic in the same order (SourceBinCount tests
// the two against each other). Every bin's density and diameter must be
// positive (a deck's are), which spares the lanes those tests. ERGUN_ONLY:
// the caller knows alpha_g < 0.8 in the cell (a dense chunk), so the
// Wen-Yu branch and its voidage factor (1 there) are left out.
template <int NB, int DIM, bool ERGUN_ONLY = false>
KOKKOS_FORCEINLINE_FUNCTION void gas_bin_coefficients_of_masses(double m_g, const double (&p_g)[DIM],
                                                                const double (&m)[NB], const double (&p)[NB][DIM],
                                                                const BinMaterial* mat, const GasTransport& tr,
                                                                const SourceSwitches& sw, double pr13,
                                                                double (&K_gm)[NB], double (&h)[NB],
                                                                double& voidage_factor) {
  double alpha[NB], alpha_t = 0.0;
  bool present[NB];
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    const double rho = mat[l].density;
    alpha[l] = granular::detail::nonneg(m[l] / rho);
    alpha_t += alpha[l];
    present[l] = m[l] > kBinPresenceFloor * rho;
  }
  const double alpha_g = granular::rdf_gas_fraction(alpha_t);
  voidage_factor = ERGUN_ONLY ? 1.0 : granular::gidaspow_voidage_factor(alpha_g);
  const bool gas = m_g > kGasMassFloor;
  const double rho_g = gas ? m_g / alpha_g : 0.0;
  double v_g[3] = {0.0, 0.0, 0.0};
  GS_UNROLL
  for (int k = 0; k < DIM; ++k) v_g[k] = gas ? p_g[k] / m_g : 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    double v[3] = {0.0, 0.0, 0.0};
    GS_UNROLL
    for (int k = 0; k < DIM; ++k) v[k] = present[l] ? p[l][k] / m[l] : 0.0;
    const double slip = slip_speed(v_g, v);
    double K;
    if constexpr (ERGUN_ONLY)
      K = granular::ergun_exchange_coefficient(alpha_g, alpha[l], rho_g, tr.viscosity, mat[l].diameter, slip);
    else
      K = granular::gidaspow_exchange_coefficient(alpha_g, voidage_factor, alpha[l], rho_g, tr.viscosity,
                                                  mat[l].diameter, slip);
    K_gm[l] = (gas & present[l]) ? K : 0.0;
    const double re = granular::particle_reynolds(rho_g, slip, mat[l].diameter, tr.viscosity);
    const double hl = granular::gunn_heat_transfer_coefficient_of_pr13(alpha_g, alpha[l], tr.conductivity,
                                                                       mat[l].diameter, re, pr13);
    h[l] = (sw.heat_transfer & gas & present[l]) ? hl : 0.0;
  }
}

// After S_qD: the new velocities and the K_gm they give (masses, and so
// everything else of the frozen state, are unchanged).
template <int NB>
KOKKOS_INLINE_FUNCTION void refresh_after_drag(const MixtureCellOf<NB>& c, const BinMaterial* mat,
                                               const GasTransport& tr, SourceCoefficientsOf<NB>& k) {
  freeze_velocities(c, k.f);
  for (int l = 0; l < k.f.count(); ++l) k.K_gm[l] = frozen_gas_bin_drag(k.f, mat, tr, l);
}

// ------------------------------------------------------------- S_qD parts --

// Drag, gas-bin (4.33-4.34) and bin-bin (4.35-4.36), with the gas-energy
// update of 4.41 (minus the change of granular kinetic energy). K from the
// frozen state f; the scheme per sw.drag_scheme. Returns the change of the
// gas total energy.
template <int NB>
KOKKOS_INLINE_FUNCTION double drag_update(MixtureCellOf<NB>& c, const FrozenStateOf<NB>& f,
                                          const double* K_gm, const BinMaterial* mat,
                                          const SourceSwitches& sw, double dt) {
  const bool gas_in = sw.drag && f.gas;
  const bool bins_in = sw.bin_drag;
  if (!gas_in && !bins_in) return 0.0;
  const int dim = f.dim;
  constexpr int N = bin_capacity<NB> + 1;
  int bin_of[N];  // node -> bin index, -1 for the gas
  double m[N], p[N][3], p_old[N][3], w[N][N];
  int n = 0;
  if (gas_in) {
    bin_of[n] = -1;
    m[n] = c.gas.alpha_rho;
    for (int k = 0; k < 3; ++k) p[n][k] = c.gas.momentum[k];
    ++n;
  }
  for (int l = 0; l < f.count(); ++l) {
    if (!f.present[l]) continue;
    bin_of[n] = l;
    m[n] = c.bin[l].alpha_rho;
    for (int k = 0; k < 3; ++k) p[n][k] = c.bin[l].momentum[k];
    ++n;
  }
  if (n < 2) return 0.0;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) p_old[i][k] = p[i][k];
    for (int j = 0; j < n; ++j) w[i][j] = 0.0;
  }
  bool any = false;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      double K = 0.0;
      if (bin_of[i] < 0)
        K = K_gm[bin_of[j]];
      else if (bins_in)
        K = bin_bin_drag_coefficient(f, mat, sw, bin_of[i], bin_of[j]);
      const double wij = exchange_weight(K, dt);
      w[i][j] = w[j][i] = wij;
      any = any || wij > 0.0;
    }
  }
  if (!any) return 0.0;

  if (sw.drag_scheme == DragScheme::PairwiseSequential) {
    // Gas-bin pairs first (node 0 is the gas when present), then bin-bin
    // pairs in lexicographic bin order (nodes are in bin order).
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (w[i][j] > 0.0) drag_pair_update(m[i], p[i], m[j], p[j], w[i][j], dim);
  } else {
    coupled_drag_update(n, m, p, w, dim);
  }

  // Write back; 4.41: the gas pays for the kinetic energy the bins gain.
  double dke_bins = 0.0;
  for (int i = 0; i < n; ++i) {
    const int l = bin_of[i];
    if (l < 0) {
      for (int k = 0; k < dim; ++k) c.gas.momentum[k] = p[i][k];
    } else {
      double s = 0.0;
      for (int k = 0; k < dim; ++k) {
        s += (p[i][k] - p_old[i][k]) * (p[i][k] + p_old[i][k]);
        c.bin[l].momentum[k] = p[i][k];
      }
      dke_bins += 0.5 * s / m[i];
    }
  }
  c.gas.energy -= dke_bins;
  return -dke_bins;
}

// Convective heat exchange gas <-> bin l, eq. 4.37-4.38, 4.41-4.42, with the
// frozen h[l]. Pairs are applied one after the other in bin order, each with
// the current temperatures (the gas temperature after the drag heating and
// the earlier pairs): each pair update is exact for its two-phase problem and
// never reverses a temperature difference, so the sequence is stable for any
// dt. (Summing all pairs from state 0, as 4.41 literally does, can drive the
// gas temperature below every bin's when h xi_e dt >~ 1 with several bins.)
// A bin with cv <= 0 is skipped, and so is the whole exchange if the gas
// internal energy is not positive (no gas temperature).
template <int NB>
KOKKOS_INLINE_FUNCTION void heat_transfer_update(MixtureCellOf<NB>& c,
                                                 const FrozenStateOf<NB>& f,
                                                 const BinMaterial* mat,
                                                 const IdealGas& eos,
                                                 const double* h, double dt) {
  if (!f.gas) return;
  const double C_g = c.gas.alpha_rho * gas_cv(eos);
  for (int l = 0; l < f.count(); ++l) {
    if (!f.present[l] || !(mat[l].cv > 0.0) || !(h[l] > 0.0)) continue;
    const double E_g = gas_internal_energy(c.gas, f.dim);
    if (!(E_g > 0.0)) return;
    const double C_l = c.bin[l].alpha_rho * mat[l].cv;
    const double dE =
        heat_pair_exchange(E_g, C_g, c.bin[l].internal, C_l, h[l], dt);
    c.gas.energy += dE;
    c.bin[l].internal -= dE;
  }
}

// S_qD^dt (4.29): drag (4.33-4.36), heat (4.37-4.38), energy (4.39-4.42).
// All K and h are evaluated from the incoming state. (Gravity is in the
// hyperbolic right-hand side: coupling/gravity_force.hpp.)
// pr13 = gas_prandtl_cbrt(tr, eos), which the caller may take once per run.
// With the coefficients k of the incoming state.
template <int NB>
KOKKOS_INLINE_FUNCTION void drag_heat_update(MixtureCellOf<NB>& c, const SourceCoefficientsOf<NB>& k,
                                             const BinMaterial* mat, const IdealGas& eos, const SourceSwitches& sw,
                                             double dt) {
  if (!(dt > 0.0)) return;
  drag_update(c, k.f, k.K_gm, mat, sw, dt);
  if (sw.heat_transfer && k.f.gas) heat_transfer_update(c, k.f, mat, eos, k.h, dt);
}
template <int NB>
KOKKOS_INLINE_FUNCTION void integrate_drag_heat(MixtureCellOf<NB>& c,
                                                const BinMaterial* mat,
                                                const IdealGas& eos,
                                                const GasTransport& tr,
                                                const SourceSwitches& sw,
                                                int dim, double dt,
                                                double pr13) {
  if (!(dt > 0.0)) return;
  SourceCoefficientsOf<NB> k;
  gas_bin_coefficients(c, mat, tr, sw, dim, pr13, k);
  drag_heat_update(c, k, mat, eos, sw, dt);
}
template <int NB>
KOKKOS_INLINE_FUNCTION void integrate_drag_heat(MixtureCellOf<NB>& c,
                                                const BinMaterial* mat,
                                                const IdealGas& eos,
                                                const GasTransport& tr,
                                                const SourceSwitches& sw,
                                                int dim, double dt) {
  integrate_drag_heat(c, mat, eos, tr, sw, dim, dt, gas_prandtl_cbrt(tr, eos));
}

// ----------------------------------------------------------- S_Theta parts --

// "Zero granular temperature" option (thesis 5.3.4.4, Theta_l = 0): the PTE
// of every bin is kept at zero. Whatever PTE a bin holds on entry (from the
// transport step, or the initial state) is moved to that bin's internal
// energy - the limit of instantaneous inelastic dissipation - so the total
// energy is unchanged. No slip production is drawn from the gas (that energy
// stays in the gas, which already holds the drag dissipation) and there is
// nothing for viscous damping to act on.
template <int NB>
KOKKOS_INLINE_FUNCTION void zero_granular_temperature(MixtureCellOf<NB>& c) {
  const int nb = cell_bin_count(c);
  for (int l = 0; l < nb; ++l) {
    c.bin[l].internal += c.bin[l].pte;
    c.bin[l].pte = 0.0;
  }
}

// S_Theta^dt (4.43-4.50). Per present bin, with Theta0 = PTE/(3/2 alpha rho):
//   Theta*  = pte_viscous_update   (4.43 corrected)   energy -> gas
//   Theta** = pte_slip_update      (4.44 corrected, xi_slip of 4.45 with the
//             mean-square-slip factor 1/(K xi_D drag_dt_for_slip + 1))
//                                                      energy <- gas
//   Theta   = pte_collision_update (4.46-4.47)         energy -> bin internal
// K_gm (Gidaspow), g0_ll, xi_slip and c_gamma from the incoming state. The
// slip factor models the decay of the slip during the drag sub-step that
// follows; pass drag_dt_for_slip = 0 for the instantaneous slip (it is
// treated as 0 when sw.drag is off: nothing relaxes the slip).
// K_gm is evaluated (for the viscous damping and the slip factor) whether or
// not sw.drag is on: viscous damping is a PTE term, switched by sw.pte.
// A negative PTE on entry (truncation error of the transport step) is
// treated as Theta0 = 0 and the deficit is taken from the bin's internal
// energy, so the total stays exact. Without gas only the collisional step acts.
// With the frozen state and K_gm of k (the incoming state's).
template <int NB>
KOKKOS_INLINE_FUNCTION void pte_update(MixtureCellOf<NB>& c, const SourceCoefficientsOf<NB>& k,
                                       const BinMaterial* mat, const GasTransport& tr, const SourceSwitches& sw,
                                       double dt, double drag_dt_for_slip) {
  if (!sw.pte) {
    zero_granular_temperature(c);
    return;
  }
  if (!(dt > 0.0)) return;
  const FrozenStateOf<NB>& f = k.f;
  const double dt_drag =
      (sw.drag && drag_dt_for_slip > 0.0) ? drag_dt_for_slip : 0.0;
  constexpr int M = bin_capacity<NB>;
  double pte1[M] = {}, pte2[M] = {}, g0_own[M] = {}, e_visc_sum = 0.0, e_slip_sum = 0.0;
  for (int l = 0; l < f.count(); ++l) {
    if (!f.present[l]) continue;
    BinCell& b = c.bin[l];
    const double ar = b.alpha_rho;
    if (!(b.pte >= 0.0)) {  // negative (or NaN) PTE: deficit to internal
      if (b.pte < 0.0) b.internal += b.pte;
      b.pte = 0.0;
    }
    const double pte0 = b.pte;
    g0_own[l] = granular::radial_distribution(sw.rdf, f.alpha_g, f.sum_a_over_d, mat[l].diameter,
                                              mat[l].diameter);
    const double K = k.K_gm[l];
    double xi = 0.0;
    if (f.gas) {
      const double g0 = g0_own[l];
      const double slip = slip_speed(f.v_g, f.v[l], f.dim);
      xi = granular::pte_slip_coefficient(f.alpha[l], tr.viscosity, slip, g0,
                                          mat[l].diameter, mat[l].density) *
           slip_mean_square_factor(K, 1.0 / f.m_g + 1.0 / ar, dt_drag);
    }
    // Viscous damping.
    const double e_visc = pte0 * pte_viscous_loss_fraction(K, ar, dt);
    pte1[l] = pte0 - e_visc;
    // Slip production.
    pte2[l] = pte1[l];
    if (xi > 0.0) {
      const double th1 = pte1[l] / (1.5 * ar);
      const double th2 = pte_slip_update(th1, xi, ar, dt);
      const double p2 = 1.5 * ar * th2;
      if (p2 > pte1[l]) pte2[l] = p2;
    }
    e_visc_sum += e_visc;
    e_slip_sum += pte2[l] - pte1[l];
  }
  // Gas positivity guard on the slip draw (see kSlipGasEnergyFraction).
  double scale = 1.0;
  if (f.gas && e_slip_sum > 0.0) {
    const double avail =
        kSlipGasEnergyFraction *
        granular::detail::nonneg(gas_internal_energy(c.gas, f.dim) + e_visc_sum);
    if (e_slip_sum > avail) scale = avail / e_slip_sum;
  }
  double dE_gas = 0.0;
  for (int l = 0; l < f.count(); ++l) {
    if (!f.present[l]) continue;
    BinCell& b = c.bin[l];
    const double ar = b.alpha_rho;
    const double pte0 = b.pte;
    if (scale < 1.0) pte2[l] = pte1[l] + scale * (pte2[l] - pte1[l]);
    // Collisional dissipation.
    const double g0 = g0_own[l];
    const double cg = granular::pte_collisional_dissipation_coefficient(
        f.alpha[l], mat[l].density, mat[l].diameter, g0, mat[l].restitution);
    const double th3 = pte_collision_update(pte2[l] / (1.5 * ar), cg, ar, dt);
    double pte3 = 1.5 * ar * th3;
    if (pte3 > pte2[l]) pte3 = pte2[l];
    dE_gas += (pte0 - pte1[l]) - (pte2[l] - pte1[l]);  // +phi_visc - phi_slip
    b.internal += pte2[l] - pte3;                      // +gamma
    b.pte = pte3;
  }
  c.gas.energy += dE_gas;
}
template <int NB>
KOKKOS_INLINE_FUNCTION void integrate_pte(MixtureCellOf<NB>& c, const BinMaterial* mat, const IdealGas& eos,
                                          const GasTransport& tr, const SourceSwitches& sw, int dim, double dt,
                                          double drag_dt_for_slip) {
  SourceCoefficientsOf<NB> k;
  if (sw.pte && dt > 0.0) gas_bin_coefficients(c, mat, tr, sw, dim, gas_prandtl_cbrt(tr, eos), k);
  pte_update(c, k, mat, tr, sw, dt, drag_dt_for_slip);
}

// One half of the solver's symmetric Strang split (S_Theta S_qD | H |
// S_qD S_Theta, each half over dt): before transport S_Theta sees the slip
// that the S_qD after it relaxes, and averages |dv|^2 over that drag step
// (4.45); after transport S_qD comes first and S_Theta takes the relaxed slip
// as it is. (Eq. 4.29 as printed, S_qD S_Theta S_qD S_Theta, is two Lie steps
// and first order in the splitting.)
// pr13 = gas_prandtl_cbrt(tr, eos).
// With the coefficients k of the incoming state (gas_bin_coefficients),
// which S_Theta and S_qD share before transport.
template <int NB>
KOKKOS_INLINE_FUNCTION void sources_half_update(MixtureCellOf<NB>& c, SourceCoefficientsOf<NB>& k,
                                                const BinMaterial* mat, const IdealGas& eos, const GasTransport& tr,
                                                const SourceSwitches& sw, double dt, bool before_transport) {
  if (!(dt > 0.0)) {
    if (!sw.pte) zero_granular_temperature(c);
    return;
  }
  if (before_transport) {
    pte_update(c, k, mat, tr, sw, dt, dt);
    drag_heat_update(c, k, mat, eos, sw, dt);
  } else {
    drag_heat_update(c, k, mat, eos, sw, dt);
    if (sw.pte) refresh_after_drag(c, mat, tr, k);
    pte_update(c, k, mat, tr, sw, dt, 0.0);
  }
}
template <int NB>
KOKKOS_INLINE_FUNCTION void integrate_sources_half(MixtureCellOf<NB>& c, const BinMaterial* mat, const IdealGas& eos,
                                                   const GasTransport& tr, const SourceSwitches& sw, int dim,
                                                   double dt, bool before_transport, double pr13) {
  SourceCoefficientsOf<NB> k;
  gas_bin_coefficients(c, mat, tr, sw, dim, pr13, k);
  sources_half_update(c, k, mat, eos, tr, sw, dt, before_transport);
}
template <int NB>
KOKKOS_INLINE_FUNCTION void integrate_sources_half(MixtureCellOf<NB>& c, const BinMaterial* mat, const IdealGas& eos,
                                                   const GasTransport& tr, const SourceSwitches& sw, int dim,
                                                   double dt, bool before_transport) {
  integrate_sources_half(c, mat, eos, tr, sw, dim, dt, before_transport, gas_prandtl_cbrt(tr, eos));
}

}  // namespace coupling
}  // namespace grainshock
