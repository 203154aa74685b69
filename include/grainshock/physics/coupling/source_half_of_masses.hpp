#pragma once
// One Strang half of the sources (sources_half_update in source_terms.hpp)
// on a cell held in scalars, NB bins and DIM fixed, one gas, the coupled
// drag: what the host's source rows put on the vector lanes, one cell per
// lane.
// - Every test that sends the cell kernel one way or another (a bin absent,
//   no gas, a negative PTE, the slip guard, the heat exchange's stop without
//   gas internal energy) is a select here.
// - The drag system always has the gas and all NB bins as nodes, an absent
//   one with no weight: the elimination adds exact zeros where the cell
//   kernel skips.
// So the arithmetic is the cell kernel's, in its order (SourceBinCount and
// SourceHalfOfMasses test the two against each other), but for libmvec's
// pow and expm1 and one case: where no pair exchanges, the kernel leaves
// the momenta, and here they go through the solve, which gives each
// m (p/m) within an ulp (a lone node's exactly: the momentum residual goes
// back to the heaviest node). A test of "some pair exchanges" is what GCC
// cannot vectorise with one bin (see drag_update_of_masses).
#include <Kokkos_Core.hpp>

#include <cfloat>

#include "grainshock/core/unroll.hpp"
#include "grainshock/physics/coupling/source_terms.hpp"

namespace grainshock {
namespace coupling {

// A cell's conserved quantities as the sources see them.
template <int NB, int DIM>
struct SourceCellOfMasses {
  double m_g, p_g[DIM], E_g;
  double m[NB], p[NB][DIM], pte[NB], e[NB];
};

// What the half step takes as given: the switches as factors (1 on, 0 off)
// and Lebowitz's or Carnahan-Starling's g0 as a weight, so that a loop over
// cells tests nothing that is the same in every cell (GCC 12 vectorises no
// select on a loop invariant).
struct SourceLaneParameters {
  double dt;
  double dt_drag_for_slip;  // before transport: dt with drag on, else 0
  double gas_drag_factor;   // sw.drag
  double bin_drag_factor;   // sw.bin_drag
  double carnahan_starling_weight;
  double mu_g, cv_g;
  // sw.pte. Off (the zero-granular-temperature variant) every bin's PTE
  // goes to its internal energy where S_Theta would act, and every S_Theta
  // term then acts on no PTE and no slip and gives exactly 0.
  double pte_factor;
};

inline SourceLaneParameters lane_parameters_of(const SourceSwitches& sw, const GasTransport& tr,
                                               const IdealGas& eos, double dt) {
  return {dt,
          sw.drag ? dt : 0.0,
          sw.drag ? 1.0 : 0.0,
          sw.bin_drag ? 1.0 : 0.0,
          sw.rdf == granular::RdfModel::CarnahanStarling ? 1.0 : 0.0,
          tr.viscosity,
          gas_cv(eos),
          sw.pte ? 1.0 : 0.0};
}

// sw.rdf's g0_lm from the frozen sums: both radial_distribution.hpp forms,
// weighted 0 or 1, so the chosen one exactly.
KOKKOS_FORCEINLINE_FUNCTION double weighted_g0(double cs_weight, double alpha_g, double sum_a_over_d, double d_l,
                                               double d_m) {
  return cs_weight * granular::carnahan_starling_g0(alpha_g, sum_a_over_d, d_l, d_m) +
         (1.0 - cs_weight) * granular::lebowitz_g0(alpha_g, sum_a_over_d, d_l, d_m);
}

// The frozen state of freeze_state_but_voidage, from the masses.
template <int NB, int DIM>
struct FrozenOfMasses {
  bool gas, present[NB];
  double alpha_g, rho_g, sum_a_over_d, alpha[NB];
  double v_g[3], v[NB][3];
};

template <int NB, int DIM>
KOKKOS_FORCEINLINE_FUNCTION void freeze_velocities_of_masses(const SourceCellOfMasses<NB, DIM>& c,
                                                             FrozenOfMasses<NB, DIM>& f) {
  GS_UNROLL
  for (int k = 0; k < 3; ++k) {
    f.v_g[k] = 0.0;
    GS_UNROLL
    for (int l = 0; l < NB; ++l) f.v[l][k] = 0.0;
  }
  GS_UNROLL
  for (int k = 0; k < DIM; ++k) {
    f.v_g[k] = f.gas ? c.p_g[k] / c.m_g : 0.0;
    GS_UNROLL
    for (int l = 0; l < NB; ++l) f.v[l][k] = f.present[l] ? c.p[l][k] / c.m[l] : 0.0;
  }
}

template <int NB, int DIM>
KOKKOS_FORCEINLINE_FUNCTION void freeze_state_of_masses(const SourceCellOfMasses<NB, DIM>& c, const BinMaterial* mat,
                                                        FrozenOfMasses<NB, DIM>& f) {
  double alpha_t = 0.0, sum_a_over_d = 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    const double a = granular::detail::nonneg(c.m[l] / mat[l].density);
    f.alpha[l] = a;
    alpha_t += a;
    sum_a_over_d += a / mat[l].diameter;
    f.present[l] = c.m[l] > kBinPresenceFloor * mat[l].density;
  }
  f.sum_a_over_d = sum_a_over_d;
  f.alpha_g = granular::rdf_gas_fraction(alpha_t);
  f.gas = c.m_g > kGasMassFloor;
  f.rho_g = f.gas ? c.m_g / f.alpha_g : 0.0;
  freeze_velocities_of_masses(c, f);
}

template <int DIM>
KOKKOS_FORCEINLINE_FUNCTION double gas_internal_energy_of_masses(double m_g, const double (&p_g)[DIM], double E_g) {
  double p2 = 0.0;
  GS_UNROLL
  for (int k = 0; k < DIM; ++k) p2 += p_g[k] * p_g[k];
  return E_g - 0.5 * p2 / m_g;
}

// S_Theta (pte_update) with the frozen f and K_gm.
template <int NB, int DIM>
KOKKOS_FORCEINLINE_FUNCTION void pte_update_of_masses(SourceCellOfMasses<NB, DIM>& c,
                                                      const FrozenOfMasses<NB, DIM>& f, const double (&K_gm)[NB],
                                                      const BinMaterial* mat, const SourceLaneParameters& prm,
                                                      double dt_drag) {
  const double dt = prm.dt;
  double pte1[NB], pte2[NB], g0_own[NB], e_visc_sum = 0.0, e_slip_sum = 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    const bool present = f.present[l];
    const double ar = present ? c.m[l] : 1.0;
    // (An absent bin's PTE that is not finite stays so with PTE off, where
    // the kernel zeroes it: garbage either way.)
    const double pte_raw = c.pte[l];
    const double pte_finite = granular::detail::dabs(pte_raw) <= DBL_MAX ? pte_raw : 0.0;
    c.e[l] += pte_finite * (1.0 - prm.pte_factor);
    const double pte_in = pte_finite * prm.pte_factor + (pte_raw - pte_finite) * prm.pte_factor;
    const bool repair = present & !(pte_in >= 0.0);
    c.e[l] = (repair & (pte_in < 0.0)) ? c.e[l] + pte_in : c.e[l];
    c.pte[l] = repair ? 0.0 : pte_in;
    // An absent bin computes from no PTE and no slip, which makes its terms
    // below exactly 0: the sums then take them with no select (GCC would
    // turn a test of a sum of one select into a select of tests).
    const double pte0 = present ? c.pte[l] : 0.0;
    const double d = mat[l].diameter;
    g0_own[l] = weighted_g0(prm.carnahan_starling_weight, f.alpha_g, f.sum_a_over_d, d, d);
    const double K = K_gm[l];
    const double slip = slip_speed(f.v_g, f.v[l]);
    const double m_g = f.gas ? c.m_g : 1.0;
    const double xi_gas = granular::pte_slip_coefficient(f.alpha[l], prm.mu_g, slip, g0_own[l], d, mat[l].density) *
                          slip_mean_square_factor(K, 1.0 / m_g + 1.0 / ar, dt_drag);
    const double xi = ((f.gas & present) ? xi_gas : 0.0) * prm.pte_factor;
    const double e_visc = pte0 * pte_viscous_loss_fraction(K, ar, dt);
    pte1[l] = pte0 - e_visc;
    const double th2 = pte_slip_update(pte1[l] / (1.5 * ar), xi, ar, dt);
    const double p2 = 1.5 * ar * th2;
    // Without slip (xi = 0) th2 is th1 clipped at 0: p2 is pte1 to rounding
    // or 0 for a negative pte1, so the kernel's test of xi > 0 is left out
    // (GCC vectorises no select of one test by another).
    pte2[l] = p2 > pte1[l] ? p2 : pte1[l];
    e_visc_sum += e_visc;
    e_slip_sum += pte2[l] - pte1[l];
  }
  // Gas positivity guard on the slip draw (kSlipGasEnergyFraction).
  const double m_g = f.gas ? c.m_g : 1.0;
  const double avail =
      kSlipGasEnergyFraction *
      granular::detail::nonneg(gas_internal_energy_of_masses<DIM>(m_g, c.p_g, c.E_g) + e_visc_sum);
  const double scale = (f.gas & (e_slip_sum > 0.0) & (e_slip_sum > avail)) ? avail / e_slip_sum : 1.0;
  double dE_gas = 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    const bool present = f.present[l];
    const double ar = present ? c.m[l] : 1.0;
    const double pte0 = present ? c.pte[l] : 0.0;
    const double p2 = scale < 1.0 ? pte1[l] + scale * (pte2[l] - pte1[l]) : pte2[l];
    const double cg = granular::pte_collisional_dissipation_coefficient(f.alpha[l], mat[l].density, mat[l].diameter,
                                                                        g0_own[l], mat[l].restitution);
    const double th3 = pte_collision_update(p2 / (1.5 * ar), cg, ar, dt);
    const double p3_free = 1.5 * ar * th3;
    const double p3 = p3_free > p2 ? p2 : p3_free;
    dE_gas += (pte0 - pte1[l]) - (p2 - pte1[l]);
    c.e[l] = present ? c.e[l] + (p2 - p3) : c.e[l];
    c.pte[l] = present ? p3 : c.pte[l];
  }
  c.E_g += dE_gas;
}

// S_qD's drag (drag_update, coupled): node 0 the gas, node 1 + l bin l.
template <int NB, int DIM>
KOKKOS_FORCEINLINE_FUNCTION void drag_update_of_masses(SourceCellOfMasses<NB, DIM>& c,
                                                       const FrozenOfMasses<NB, DIM>& f, const double (&K_gm)[NB],
                                                       const BinMaterial* mat, const SourceLaneParameters& prm) {
  constexpr int N = NB + 1;
  // The gas is a node whenever there is gas; with its drag off it has no
  // weight (the kernel leaves it out: see the file's head).
  const bool gas_in = f.gas;
  double m[N], w[N][N], b[N][DIM], p_old_sum[DIM];
  m[0] = gas_in ? c.m_g : 1.0;
  GS_UNROLL
  for (int k = 0; k < DIM; ++k) b[0][k] = gas_in ? c.p_g[k] : 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    m[l + 1] = f.present[l] ? c.m[l] : 1.0;
    GS_UNROLL
    for (int k = 0; k < DIM; ++k) b[l + 1][k] = f.present[l] ? c.p[l][k] : 0.0;
  }
  GS_UNROLL
  for (int i = 0; i < N; ++i) w[i][i] = 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    const double w_gl = (gas_in & f.present[l]) ? exchange_weight(K_gm[l] * prm.gas_drag_factor, prm.dt) : 0.0;
    w[0][l + 1] = w[l + 1][0] = w_gl;
  }
  // Pairs l < q as a square of fixed count: GCC leaves a triangle's
  // loops rolled.
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    GS_UNROLL
    for (int q = 0; q < NB; ++q) {
      if (q <= l) continue;
      const double g0 = weighted_g0(prm.carnahan_starling_weight, f.alpha_g, f.sum_a_over_d, mat[l].diameter,
                                    mat[q].diameter);
      const double K = granular::syamlal_drag_coefficient(
                           f.alpha[l], mat[l].density, mat[l].diameter, f.alpha[q], mat[q].density, mat[q].diameter,
                           g0, granular::pair_restitution(mat[l].restitution, mat[q].restitution),
                           slip_speed(f.v[l], f.v[q])) *
                       prm.bin_drag_factor;
      const double w_lq = (f.present[l] & f.present[q]) ? exchange_weight(K, prm.dt) : 0.0;
      w[l + 1][q + 1] = w[q + 1][l + 1] = w_lq;
    }
  }
  // coupled_drag_update's GTH elimination on all N nodes.
  // The round-off residual of momentum goes to the heaviest node, as in
  // coupled_drag_update: found among the cell's own masses, where a node
  // that takes no part is no gas (m_g below its floor) or an absent bin,
  // lighter than any present one. (The nodes' masses m, with 1 for such a
  // node, would be the same test as a select, which GCC does not
  // vectorise.)
  double s[N], D[N], v[N][DIM], heaviest_mass = c.m_g;
  double heaviest = 0.0;  // the node's index, in a double: the lanes' width
  GS_UNROLL
  for (int k = 0; k < DIM; ++k) p_old_sum[k] = 0.0;
  GS_UNROLL
  for (int i = 0; i < N; ++i) {
    s[i] = m[i];
    GS_UNROLL
    for (int k = 0; k < DIM; ++k) p_old_sum[k] += b[i][k];
    if (i > 0) {
      const bool heavier = c.m[i - 1] > heaviest_mass;
      heaviest = heavier ? double(i) : heaviest;
      heaviest_mass = heavier ? c.m[i - 1] : heaviest_mass;
    }
  }
  double p_old[N][DIM];
  GS_UNROLL
  for (int i = 0; i < N; ++i) {
    GS_UNROLL
    for (int k = 0; k < DIM; ++k) p_old[i][k] = b[i][k];
  }
  GS_UNROLL
  for (int k = 0; k < N; ++k) {
    double Dk = s[k];
    GS_UNROLL
    for (int j = k + 1; j < N; ++j) Dk += w[k][j];
    D[k] = Dk;
    GS_UNROLL
    for (int i = k + 1; i < N; ++i) {
      const double fk = w[i][k] / Dk;
      s[i] += fk * s[k];
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) b[i][d] += fk * b[k][d];
      GS_UNROLL
      for (int j = k + 1; j < N; ++j)
        if (j != i) w[i][j] += fk * w[k][j];
    }
  }
  GS_UNROLL
  for (int k = N - 1; k >= 0; --k) {
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      double num = b[k][d];
      GS_UNROLL
      for (int j = k + 1; j < N; ++j) num += w[k][j] * v[j][d];
      v[k][d] = num / D[k];
    }
  }
  double p_new[N][DIM], p_new_sum[DIM];
  GS_UNROLL
  for (int d = 0; d < DIM; ++d) p_new_sum[d] = 0.0;
  GS_UNROLL
  for (int i = 0; i < N; ++i) {
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      p_new[i][d] = m[i] * v[i][d];
      p_new_sum[d] += p_new[i][d];
    }
  }
  GS_UNROLL
  for (int i = 0; i < N; ++i) {
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) p_new[i][d] += heaviest == double(i) ? p_old_sum[d] - p_new_sum[d] : 0.0;
  }
  // Write back; 4.41: the gas pays for the kinetic energy the bins gain.
  // Whether or not some pair exchanged: with one bin that test is a
  // weight's select compared with 0, which GCC folds into a select of
  // tests and then does not vectorise (the file's head says what it costs).
  double dke_bins = 0.0;
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    // The gas's write-back in the first bin's pass: as a loop of its own it
    // is a one-pass loop in 1D, which GCC unswitches on gas_in (control
    // flow, not vectorised) before unrolling it.
    if (l == 0) {
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) c.p_g[d] = gas_in ? p_new[0][d] : c.p_g[d];
    }
    const bool moved = f.present[l];
    double sq = 0.0;
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      sq += (p_new[l + 1][d] - p_old[l + 1][d]) * (p_new[l + 1][d] + p_old[l + 1][d]);
      c.p[l][d] = moved ? p_new[l + 1][d] : c.p[l][d];
    }
    dke_bins += moved ? 0.5 * sq / m[l + 1] : 0.0;
  }
  c.E_g -= dke_bins;
}

// S_qD's heat exchange (heat_transfer_update); h is 0 wherever it is off.
template <int NB, int DIM>
KOKKOS_FORCEINLINE_FUNCTION void heat_update_of_masses(SourceCellOfMasses<NB, DIM>& c,
                                                       const FrozenOfMasses<NB, DIM>& f, const double (&h)[NB],
                                                       const BinMaterial* mat, const SourceLaneParameters& prm) {
  const double m_g = f.gas ? c.m_g : 1.0;
  const double C_g = m_g * prm.cv_g;
  // The kernel stops at the first pair that finds no gas internal energy;
  // here each pair tests it, and finds what the one before found, since
  // no pair changes the gas after a failed test.
  GS_UNROLL
  for (int l = 0; l < NB; ++l) {
    // C_l > 0 for a present bin is the cell kernel's cv > 0 (as a test of
    // the lane's value, see drag_update_of_masses).
    const double C_l_of_bin = c.m[l] * mat[l].cv;
    const double E_int = gas_internal_energy_of_masses<DIM>(m_g, c.p_g, c.E_g);
    const bool take = f.gas & f.present[l] & (C_l_of_bin > 0.0) & (h[l] > 0.0) & (E_int > 0.0);
    // A pair that takes no part exchanges with h = 0, i.e. exactly 0 (its
    // energies then change by an added 0, not by a select, which GCC would
    // carry into the next pair's test as a select of tests).
    // (With h = 0 a C_l of 0 gives y = NaN, no exchange either.)
    const double dE = heat_pair_exchange(E_int, C_g, c.e[l], C_l_of_bin, take ? h[l] : 0.0, prm.dt);
    c.E_g += dE;
    c.e[l] -= dE;
  }
}

// sources_half_update on the cell c, with the coefficients K_gm, h and the
// voidage factor of its incoming state (gas_bin_coefficients_of_masses).
// With the coupled drag (the caller's choice of path).
template <int NB, int DIM, bool PTE_FIRST>
KOKKOS_FORCEINLINE_FUNCTION void sources_half_update_of_masses(SourceCellOfMasses<NB, DIM>& c, double (&K_gm)[NB],
                                                               const double (&h)[NB], double voidage_factor,
                                                               const BinMaterial* mat,
                                                               const SourceLaneParameters& prm) {
  FrozenOfMasses<NB, DIM> f;
  freeze_state_of_masses(c, mat, f);
  if constexpr (PTE_FIRST) {
    pte_update_of_masses(c, f, K_gm, mat, prm, prm.dt_drag_for_slip);
    drag_update_of_masses(c, f, K_gm, mat, prm);
    heat_update_of_masses(c, f, h, mat, prm);
  } else {
    drag_update_of_masses(c, f, K_gm, mat, prm);
    heat_update_of_masses(c, f, h, mat, prm);
    freeze_velocities_of_masses(c, f);
    GS_UNROLL
    for (int l = 0; l < NB; ++l) {
      const double K = granular::gidaspow_exchange_coefficient(f.alpha_g, voidage_factor, f.alpha[l], f.rho_g,
                                                               prm.mu_g, mat[l].diameter, slip_speed(f.v_g, f.v[l]));
      K_gm[l] = (f.gas & f.present[l]) ? K : 0.0;
    }
    pte_update_of_masses(c, f, K_gm, mat, prm, 0.0);
  }
}

// L cells by quantity, so that a loop over them loads and stores whole
// vectors; update() takes one of them through the half step. (The cell in
// scalars is update's own: declared in the loop's body, `omp simd` would
// make it an array of L structs in memory.)
template <int NB, int DIM, int L>
struct SourceCellsOfMasses {
  double m_g[L], p_g[DIM][L], E_g[L];
  double m[NB][L], p[NB][DIM][L], pte[NB][L], e[NB][L];

  template <bool PTE_FIRST>
  KOKKOS_FORCEINLINE_FUNCTION void update(const int lane, const double (&K_gm)[NB][L], const double (&h)[NB][L],
                                          const double (&voidage)[L], const BinMaterial* mat,
                                          const SourceLaneParameters& prm) {
    SourceCellOfMasses<NB, DIM> c;
    c.m_g = m_g[lane];
    c.E_g = E_g[lane];
    double K[NB], hl[NB];
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) c.p_g[d] = p_g[d][lane];
    GS_UNROLL
    for (int l = 0; l < NB; ++l) {
      c.m[l] = m[l][lane];
      c.pte[l] = pte[l][lane];
      c.e[l] = e[l][lane];
      K[l] = K_gm[l][lane];
      hl[l] = h[l][lane];
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) c.p[l][d] = p[l][d][lane];
    }
    sources_half_update_of_masses<NB, DIM, PTE_FIRST>(c, K, hl, voidage[lane], mat, prm);
    E_g[lane] = c.E_g;
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) p_g[d][lane] = c.p_g[d];
    GS_UNROLL
    for (int l = 0; l < NB; ++l) {
      pte[l][lane] = c.pte[l];
      e[l][lane] = c.e[l];
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) p[l][d][lane] = c.p[l][d];
    }
  }
};

}  // namespace coupling
}  // namespace grainshock
