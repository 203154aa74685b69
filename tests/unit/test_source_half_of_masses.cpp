// The source half step of the vector lanes (sources_half_update_of_masses,
// coupling/source_half_of_masses.hpp) against the cell kernel the solver
// runs elsewhere (integrate_sources_half), one cell at a time, on the
// states where the cell kernel branches and the lanes select: no gas, the
// slip draw capped by the gas energy, a gas without internal energy (no
// heat exchange), every bin absent, an absent bin with garbage in its PTE,
// a lone phase; with each switch of the source terms off in turn. SourceBinCount compares the two on random rows; these are
// the corners a random fill does not reach. Both sides do the same
// arithmetic, so they agree to rounding (1e-13 of each quantity's scale).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "grainshock/physics/coupling/source_half_of_masses.hpp"

namespace gs = grainshock;
namespace cp = grainshock::coupling;

namespace {

constexpr int NB = 2;
constexpr int DIM = 2;

struct Corner {
  const char* name;
  double m_g, u_g[DIM], e_g;  // gas mass, velocity, internal energy per volume
  double alpha[NB], u[NB][DIM], theta[NB], e[NB];
  double dt;
};

gs::BinMaterial materials[NB] = {{10e-6, 1300.0, 0.9, 800.0}, {80e-6, 2500.0, 0.8, 900.0}};

cp::SourceCellOfMasses<NB, DIM> masses_of(const Corner& k) {
  cp::SourceCellOfMasses<NB, DIM> c;
  c.m_g = k.m_g;
  double ke = 0.0;
  for (int d = 0; d < DIM; ++d) {
    c.p_g[d] = k.m_g * k.u_g[d];
    ke += 0.5 * k.m_g * k.u_g[d] * k.u_g[d];
  }
  c.E_g = k.e_g + ke;
  for (int l = 0; l < NB; ++l) {
    c.m[l] = k.alpha[l] * materials[l].density;
    for (int d = 0; d < DIM; ++d) c.p[l][d] = c.m[l] * k.u[l][d];
    c.pte[l] = 1.5 * c.m[l] * k.theta[l];
    c.e[l] = k.e[l];
  }
  return c;
}

gs::MixtureCellOf<NB> cell_of(const cp::SourceCellOfMasses<NB, DIM>& s) {
  gs::MixtureCellOf<NB> c;
  c.nbins = NB;
  c.gas.alpha_rho = s.m_g;
  c.gas.energy = s.E_g;
  for (int d = 0; d < 3; ++d) c.gas.momentum[d] = d < DIM ? s.p_g[d] : 0.0;
  for (int l = 0; l < NB; ++l) {
    c.bin[l].alpha_rho = s.m[l];
    for (int d = 0; d < 3; ++d) c.bin[l].momentum[d] = d < DIM ? s.p[l][d] : 0.0;
    c.bin[l].pte = s.pte[l];
    c.bin[l].internal = s.e[l];
  }
  return c;
}

struct Switches {
  const char* name;
  cp::SourceSwitches sw;
};

cp::SourceSwitches switched(void (*f)(cp::SourceSwitches&)) {
  cp::SourceSwitches sw;
  f(sw);
  return sw;
}

const Switches kSwitches[] = {
    {"every term", cp::SourceSwitches{}},
    {"no gas-bin drag", switched([](cp::SourceSwitches& s) { s.drag = false; })},
    {"no bin-bin drag", switched([](cp::SourceSwitches& s) { s.bin_drag = false; })},
    {"no heat transfer", switched([](cp::SourceSwitches& s) { s.heat_transfer = false; })},
    {"zero granular temperature", switched([](cp::SourceSwitches& s) { s.pte = false; })},
    {"Carnahan-Starling", switched([](cp::SourceSwitches& s) { s.rdf = gs::granular::RdfModel::CarnahanStarling; })},
};

template <bool PTE_FIRST>
void expect_lanes_match_cell_kernel(const Corner& k, const Switches& option) {
  const gs::gas::IdealGas eos;
  const cp::GasTransport tr;
  const cp::SourceSwitches& sw = option.sw;
  const double pr13 = cp::gas_prandtl_cbrt(tr, eos);
  cp::SourceCellOfMasses<NB, DIM> lanes = masses_of(k);
  gs::MixtureCellOf<NB> cell = cell_of(lanes);

  double K[NB], h[NB], voidage;
  cp::gas_bin_coefficients_of_masses<NB, DIM>(lanes.m_g, lanes.p_g, lanes.m, lanes.p, materials, tr, sw, pr13, K, h,
                                               voidage);
  const cp::SourceLaneParameters prm = cp::lane_parameters_of(sw, tr, eos, k.dt);
  cp::sources_half_update_of_masses<NB, DIM, PTE_FIRST>(lanes, K, h, voidage, materials, prm);
  cp::integrate_sources_half(cell, materials, eos, tr, sw, DIM, k.dt, PTE_FIRST, pr13);

  const gs::MixtureCellOf<NB> got = cell_of(lanes);
  const std::string what =
      std::string(k.name) + ", " + option.name + (PTE_FIRST ? ", before transport" : ", after transport");
  const auto expect_close = [&](double a, double b, double scale, const std::string& q) {
    if (std::isnan(b)) {
      EXPECT_TRUE(std::isnan(a)) << what << ": " << q;
      return;
    }
    EXPECT_LE(std::abs(a - b), 1e-13 * std::max({std::abs(a), std::abs(b), scale})) << what << ": " << q << " " << a
                                                                                    << " against " << b;
  };
  const double p_scale = std::abs(k.m_g * 400.0) + 1e-30;
  expect_close(got.gas.energy, cell.gas.energy, 0.0, "gas energy");
  for (int d = 0; d < DIM; ++d) expect_close(got.gas.momentum[d], cell.gas.momentum[d], p_scale, "gas momentum");
  for (int l = 0; l < NB; ++l) {
    const std::string b = "bin " + std::to_string(l) + " ";
    for (int d = 0; d < DIM; ++d)
      expect_close(got.bin[l].momentum[d], cell.bin[l].momentum[d], p_scale, b + "momentum");
    expect_close(got.bin[l].pte, cell.bin[l].pte, 0.0, b + "PTE");
    expect_close(got.bin[l].internal, cell.bin[l].internal, 0.0, b + "internal energy");
  }
}

const Corner kCorners[] = {
    {"no gas", 0.0, {0, 0}, 0.0, {0.2, 0.25}, {{30, 5}, {-20, 0}}, {4, 9}, {3e5, 4e5}, 1e-6},
    {"slip draw capped", 1e-3, {300, 0}, 0.5, {1e-3, 1e-3}, {{0, 0}, {-50, 10}}, {0, 0}, {300, 400}, 1e-3},
    {"no gas internal energy", 1.0, {200, 0}, -1.0, {0.1, 0.05}, {{0, 0}, {150, 0}}, {2, 2}, {2e5, 2e5}, 1e-6},
    {"every bin absent", 1.2, {100, -40}, 2.5e5, {0.0, 0.0}, {{0, 0}, {0, 0}}, {0, 0}, {0, 0}, 1e-6},
    {"absent bin with a negative PTE", 1.2, {100, 0}, 2.5e5, {0.1, 1e-14}, {{20, 0}, {70, 3}}, {3, -5e3}, {2e5, 7.0},
     1e-6},
    {"a lone bin, no gas", 0.0, {0, 0}, 0.0, {0.3, 0.0}, {{12, -7}, {0, 0}}, {5, 0}, {3e5, 0}, 1e-6},
    {"dense, large step", 2.0, {50, 20}, 2.5e5, {0.35, 0.25}, {{-30, 0}, {80, -10}}, {40, 0.5}, {3e5, 5e5}, 1e-4},
};

TEST(SourceHalfOfMasses, MatchesTheCellKernelBeforeTransport) {
  for (const Switches& option : kSwitches)
    for (const Corner& k : kCorners) expect_lanes_match_cell_kernel<true>(k, option);
}

TEST(SourceHalfOfMasses, MatchesTheCellKernelAfterTransport) {
  for (const Switches& option : kSwitches)
    for (const Corner& k : kCorners) expect_lanes_match_cell_kernel<false>(k, option);
}

// The corners do reach the branches they are named for (else the two could
// agree by both doing nothing).
TEST(SourceHalfOfMasses, TheCornersReachTheirBranches) {
  const gs::gas::IdealGas eos;
  const cp::GasTransport tr;
  const cp::SourceSwitches sw;
  const auto after = [&](const Corner& k, const cp::SourceSwitches& switches) {
    gs::MixtureCellOf<NB> c = cell_of(masses_of(k));
    cp::integrate_sources_half(c, materials, eos, tr, switches, DIM, k.dt, true);
    return c;
  };
  // Slip draw capped: with no PTE to damp and no heat exchange, the bins
  // gain exactly kSlipGasEnergyFraction of the gas internal energy.
  {
    const Corner& k = kCorners[1];
    cp::SourceSwitches no_heat = sw;
    no_heat.heat_transfer = false;
    const gs::MixtureCellOf<NB> c = after(k, no_heat);
    const double gain = c.bin[0].pte + c.bin[0].internal + c.bin[1].pte + c.bin[1].internal - (k.e[0] + k.e[1]);
    EXPECT_NEAR(gain, cp::kSlipGasEnergyFraction * k.e_g, 1e-9 * k.e_g);
  }
  // Every bin absent: nothing changes.
  {
    const Corner& k = kCorners[3];
    const cp::SourceCellOfMasses<NB, DIM> s = masses_of(k);
    const gs::MixtureCellOf<NB> c = after(k, sw);
    EXPECT_EQ(c.gas.energy, s.E_g);
    EXPECT_EQ(c.gas.momentum[0], s.p_g[0]);
  }
  // The absent bin keeps its negative PTE (only a present one is repaired).
  EXPECT_EQ(after(kCorners[4], sw).bin[1].pte, masses_of(kCorners[4]).pte[1]);
  // No gas: the bins still exchange momentum with each other.
  {
    const gs::MixtureCellOf<NB> c = after(kCorners[0], sw);
    EXPECT_NE(c.bin[0].momentum[0], masses_of(kCorners[0]).p[0][0]);
  }
}

}  // namespace
