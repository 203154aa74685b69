// The source kernel the solver runs (GranularSources, both Strang halves) on
// one cell, against an independent integration of the sub-steps it splits:
// in the half after transport, S_qD (drag) acts first and S_Theta then sees
// the relaxed slip, so its slip production must use that slip as it is,
// without 4.45's factor for a drag step still to come (issue: dust layers,
// section 1).
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "grainshock/physics/coupling/source_kernel.hpp"

namespace gc = grainshock::coupling;
namespace gg = grainshock::granular;
using grainshock::BinCell;
using grainshock::BinMaterial;
using grainshock::MixtureCell;

namespace {

constexpr int kDim = 1;

// 10 um coal at alpha 0.235 with 100 m/s slip and almost no Theta: the
// layer case where the slip factor 1/(1 + K xi_D dt) is far from 1.
struct DenseCell {
  grainshock::SourceModel model;
  grainshock::gas::IdealGas eos;
  MixtureCell c;
  DenseCell() {
    model.bins.n = 1;
    BinMaterial& m = model.bins.mat[0];
    m.diameter = 10e-6;
    m.density = 1300;
    m.restitution = 0.9;
    m.cv = 1000;
    model.switches.heat_transfer = false;
    c.nbins = 1;
    BinCell& b = c.bin[0];
    b.alpha_rho = 0.235 * m.density;
    b.momentum[0] = b.alpha_rho * 0.0;
    b.pte = 1.5 * b.alpha_rho * 1e-6;
    b.internal = b.alpha_rho * m.cv * 300;
    const double rho_g = 1.2, u_g = 100.0, p = 1e5;
    c.gas.alpha_rho = (1 - 0.235) * rho_g;
    c.gas.momentum[0] = c.gas.alpha_rho * u_g;
    c.gas.energy = (1 - 0.235) * (p / (eos.gamma - 1)) + 0.5 * c.gas.alpha_rho * u_g * u_g;
  }
};

// Runs GranularSources on a one-cell field holding `c`; returns the new cell.
MixtureCell run_kernel(const DenseCell& s, double dt, bool pte_first) {
  grainshock::VariableLayout v;
  v.dim = kDim;
  v.nbins = 1;
  grainshock::FieldView U("U", 1, v.num_conserved(), 1, 1, 1);
  auto h = Kokkos::create_mirror_view(U);
  h(0, v.gas_density(), 0, 0, 0) = s.c.gas.alpha_rho;
  h(0, v.gas_momentum(0), 0, 0, 0) = s.c.gas.momentum[0];
  h(0, v.gas_energy(), 0, 0, 0) = s.c.gas.energy;
  h(0, v.bin_density(0), 0, 0, 0) = s.c.bin[0].alpha_rho;
  h(0, v.bin_momentum(0, 0), 0, 0, 0) = s.c.bin[0].momentum[0];
  h(0, v.bin_pte(0), 0, 0, 0) = s.c.bin[0].pte;
  h(0, v.bin_internal(0), 0, 0, 0) = s.c.bin[0].internal;
  Kokkos::deep_copy(U, h);
  Kokkos::parallel_for("test::one_cell_sources", Kokkos::MDRangePolicy<Kokkos::Rank<4>>({0, 0, 0, 0}, {1, 1, 1, 1}),
                       grainshock::GranularSources<1>{U, v, s.eos, grainshock::gas::single_gas(s.eos), s.model, dt, pte_first});
  Kokkos::deep_copy(h, U);
  MixtureCell out = s.c;
  out.gas.momentum[0] = h(0, v.gas_momentum(0), 0, 0, 0);
  out.gas.energy = h(0, v.gas_energy(), 0, 0, 0);
  out.bin[0].momentum[0] = h(0, v.bin_momentum(0, 0), 0, 0, 0);
  out.bin[0].pte = h(0, v.bin_pte(0), 0, 0, 0);
  out.bin[0].internal = h(0, v.bin_internal(0), 0, 0, 0);
  return out;
}

// Theta after dt of viscous damping, slip production and collisional
// dissipation with frozen coefficients (4.43-4.47 as an ODE), by RK4 with
// many steps: the reference S_Theta.
double theta_by_ode(const MixtureCell& c, const DenseCell& s, double dt) {
  gc::FrozenState f;
  gc::freeze_state(c, s.model.bins.mat, kDim, f);
  const BinMaterial& m = s.model.bins.mat[0];
  const double ar = c.bin[0].alpha_rho;
  const double K = gc::gas_bin_drag_coefficient(f, s.model.bins.mat, s.model.transport, 0);
  const double g0 = gg::lebowitz_g0(f.alpha_g, f.sum_a_over_d, m.diameter, m.diameter);
  const double xi = gg::pte_slip_coefficient(f.alpha[0], s.model.transport.viscosity, gc::slip_speed(f.v_g, f.v[0], kDim),
                                             g0, m.diameter, m.density);
  const double cg = gg::pte_collisional_dissipation_coefficient(f.alpha[0], m.density, m.diameter, g0, m.restitution);
  auto rate = [&](double th) {
    th = std::max(th, 0.0);
    const double s = std::sqrt(th);
    return (-3 * K * th + (s > 0 ? xi / s : 0.0) - cg * th * s) / (1.5 * ar);
  };
  double th = c.bin[0].pte / (1.5 * ar);
  const int n = 200000;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const double k1 = rate(th), k2 = rate(th + 0.5 * h * k1), k3 = rate(th + 0.5 * h * k2), k4 = rate(th + h * k3);
    th += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return th;
}

}  // namespace

TEST(SourceKernel, AfterTransportSlipProductionUsesTheRelaxedSlip) {
  const DenseCell s;
  const double dt = 1e-6;
  // The reference: the solver's drag update (tested on its own elsewhere),
  // then S_Theta integrated as an ODE from the state drag leaves.
  MixtureCell after_drag = s.c;
  gc::integrate_drag_heat(after_drag, s.model.bins.mat, s.eos, s.model.transport, s.model.switches, kDim, dt);
  const double expected = theta_by_ode(after_drag, s, dt);
  const MixtureCell got = run_kernel(s, dt, false);
  const double theta = got.bin[0].pte / (1.5 * got.bin[0].alpha_rho);
  // Splitting the three Theta terms costs a few per cent here; the factor
  // for a drag step still to come would cut the production by 3-12x.
  EXPECT_NEAR(theta, expected, 0.05 * expected) << "Theta " << theta << " vs ODE " << expected;
  EXPECT_GT(expected, 100 * 1e-6) << "slip production must dominate for the test to mean anything";
}

TEST(SourceKernel, BeforeTransportSlipProductionSeesTheDragStepToCome) {
  // S_Theta first: the slip it sees decays during the S_qD that follows, and
  // 4.45's factor is the mean of |dv|^2 over it; Theta then stays below the
  // production the frozen initial slip would give.
  const DenseCell s;
  const double dt = 1e-6;
  const double frozen = theta_by_ode(s.c, s, dt);
  const MixtureCell got = run_kernel(s, dt, true);
  const double theta = got.bin[0].pte / (1.5 * got.bin[0].alpha_rho);
  EXPECT_LT(theta, 0.6 * frozen);
  EXPECT_GT(theta, 0.0);
}

TEST(ClipNegativeBinMass, OnlyTheMassChangesAndItIsCounted) {
  grainshock::VariableLayout v;
  v.dim = 2;
  v.nbins = 2;
  grainshock::BlockGrid g;
  g.dim = 2;
  g.dx[0] = 0.1;
  g.dx[1] = 0.2;
  grainshock::FieldView U("U", 1, v.num_conserved(), 1, 1, 1);
  auto h = Kokkos::create_mirror_view(U);
  for (int c = 0; c < v.num_conserved(); ++c) h(0, c, 0, 0, 0) = 1.0 + 0.1 * c;
  h(0, v.bin_density(1), 0, 0, 0) = -2e-12;
  h(0, v.bin_momentum(1, 0), 0, 0, 0) = 3e-10;
  h(0, v.bin_momentum(1, 1), 0, 0, 0) = -4e-10;
  const auto before = Kokkos::create_mirror(U);
  Kokkos::deep_copy(before, h);
  Kokkos::deep_copy(U, h);
  double clipped = 0;
  Kokkos::parallel_reduce("test::clip", Kokkos::MDRangePolicy<Kokkos::Rank<4>>({0, 0, 0, 0}, {1, 1, 1, 1}),
                          grainshock::ClipNegativeBinMass{U, v, grainshock::make_block_geometry(g)}, clipped);
  Kokkos::deep_copy(h, U);
  EXPECT_DOUBLE_EQ(clipped, 2e-12 * 0.1 * 0.2);
  EXPECT_EQ(h(0, v.bin_density(1), 0, 0, 0), 0.0);
  for (int d = 0; d < 2; ++d) {
    EXPECT_EQ(h(0, v.bin_momentum(1, d), 0, 0, 0), 0.0);
    const double total_before = before(0, v.gas_momentum(d), 0, 0, 0) + before(0, v.bin_momentum(1, d), 0, 0, 0);
    EXPECT_DOUBLE_EQ(h(0, v.gas_momentum(d), 0, 0, 0), total_before);
  }
  const double e_before = before(0, v.gas_energy(), 0, 0, 0) + before(0, v.bin_pte(1), 0, 0, 0) +
                          before(0, v.bin_internal(1), 0, 0, 0);
  EXPECT_DOUBLE_EQ(h(0, v.gas_energy(), 0, 0, 0), e_before);
  // The bin with positive mass is untouched.
  for (int c = v.bin_density(0); c < v.bin_density(1); ++c) EXPECT_EQ(h(0, c, 0, 0, 0), before(0, c, 0, 0, 0));
}

// The solver's clip (rows scanned on the lanes, a row clipped only where it
// holds a mass that is not >= 0) does what the cell kernel does on every
// cell: the same state bit for bit and the same clipped mass, with negative
// masses scattered over rows, bins and the ends of rows, and a NaN (which
// the cell kernel's test also clips).
TEST(ClipNegativeBinMass, ByRowsAsTheCellKernel) {
  grainshock::VariableLayout v;
  v.dim = 2;
  v.nbins = 3;
  grainshock::BlockGrid g;
  g.dim = 2;
  g.cells[0] = 19;
  g.cells[1] = 11;
  for (int d = 0; d < 2; ++d) g.dx[d] = 0.1 * (d + 1);
  const grainshock::FieldView U0 = grainshock::make_field("U0", g, v.num_conserved()),
                              U1 = grainshock::make_field("U1", g, v.num_conserved());
  auto h = Kokkos::create_mirror(U0);  // a copy (a host view's mirror view is the view itself)
  for (std::size_t s = 0; s < h.span(); ++s) h.data()[s] = 1.0 + 1e-3 * static_cast<double>(s % 97);
  const grainshock::CellRange r = grainshock::interior_range(g);
  const int lo = r.lo[3], hi = r.hi[3] - 1;
  const int spots[5][3] = {{0, r.lo[2], lo}, {2, r.lo[2] + 3, hi}, {1, r.lo[2] + 3, lo + 7}, {2, r.hi[2] - 1, lo + 1},
                           {0, r.lo[2] + 5, lo + 9}};
  for (const auto& s : spots) h(0, v.bin_density(s[0]), 0, s[1], s[2]) = -1e-12 * (1 + s[2]);
  h(0, v.bin_density(1), 0, r.lo[2] + 8, lo + 4) = std::numeric_limits<double>::quiet_NaN();
  Kokkos::deep_copy(U0, h);
  Kokkos::deep_copy(U1, h);
  const grainshock::BlockGeometry geom = grainshock::make_block_geometry(g);
  double by_cells = 0;
  Kokkos::parallel_reduce("test::clip cells", grainshock::cell_policy(r), grainshock::ClipNegativeBinMass{U0, v, geom},
                          by_cells);
  const double by_rows = grainshock::clip_negative_bin_mass("test::clip rows", r, U1, v, geom);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), U0);
  auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), U1);
  int differ = 0;
  for (std::size_t s = 0; s < a.span(); ++s) differ += !(a.data()[s] == b.data()[s]);
  EXPECT_EQ(differ, 0);
  EXPECT_TRUE(std::isnan(by_cells)) << "the NaN mass is counted";
  EXPECT_TRUE(std::isnan(by_rows)) << "the NaN mass is counted";
  EXPECT_EQ(b(0, v.bin_density(1), 0, r.lo[2] + 8, lo + 4), 0.0);
  h(0, v.bin_density(1), 0, r.lo[2] + 8, lo + 4) = 0.5;  // again without the NaN: the sums agree
  Kokkos::deep_copy(U0, h);
  Kokkos::deep_copy(U1, h);
  by_cells = 0;
  Kokkos::parallel_reduce("test::clip cells", grainshock::cell_policy(r), grainshock::ClipNegativeBinMass{U0, v, geom},
                          by_cells);
  EXPECT_NEAR(grainshock::clip_negative_bin_mass("test::clip rows", r, U1, v, geom), by_cells, 1e-14 * by_cells);
  EXPECT_GT(by_cells, 0.0);
}
