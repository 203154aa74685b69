#pragma once
// Ghost cells of a non-reflecting face (boundary kind `nonreflecting`):
// after the mesh's zero-gradient fill, the gas part of each ghost column is
// replaced by the characteristic ghost state (gas/characteristic_boundary.hpp)
// of the adjacent interior cell against the face's target state; the bins
// keep their zero-gradient ghosts. Where the gas enters, its composition
// comes from the target too. One launch per face, over the ghost slab of
// the blocks on that face.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/gas/characteristic_boundary.hpp"
#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/problems/initial_conditions.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

struct NonReflectingGhosts {
  FieldView U;
  VariableLayout vars;
  BlockGrid grid;
  BlockGeometry geom;
  gas::IdealGas eos;
  gas::SpeciesSet species;
  BinSet bins;
  MixturePrimitive target;
  HydrostaticGas hydrostatic;  // the target in hydrostatic balance where the initial gas is
  int d = 0, side = 0;
  // sigma / L: a block's ghost takes sigma dx / L of the target's entering
  // acoustic deviation per fill, so the pull toward the target takes ~L/(sigma c)
  // whatever the cell size (docs/model.md).
  double relaxation_per_length = 0;

  // Is block b on this face of the domain?
  KOKKOS_INLINE_FUNCTION bool on_face(int b) const {
    if (side == 0) return geom.lx(b, d) == 0;
    const long long n = static_cast<long long>(grid.total_cells(d)) << geom.level(b);
    return (geom.lx(b, d) + 1) * grid.cells[d] == n;
  }

  KOKKOS_INLINE_FUNCTION double gas_fraction(int b, int k, int j, int i) const {
    double alpha_s = 0;
    for (int l = 0; l < vars.nbins; ++l) alpha_s += U(b, vars.bin_density(l), k, j, i) / bins.mat[l].density;
    return 1.0 - alpha_s;
  }

  // The gas primitive state of interior cell (I, J, K) and its energy
  // factor 1/(gamma - 1) (the mixture's, with several gases).
  KOKKOS_INLINE_FUNCTION gas::GasPrimitive interior_gas(int b, int K, int J, int I, double& factor) const {
    const double alpha_g = gas_fraction(b, K, J, I);
    const double arho = U(b, vars.gas_density(), K, J, I);
    gas::GasPrimitive w;
    w.rho = arho / alpha_g;
    double kinetic = 0;
    for (int m = 0; m < vars.dim; ++m) {
      w.u[m] = U(b, vars.gas_momentum(m), K, J, I) / arho;
      kinetic += 0.5 * w.rho * w.u[m] * w.u[m];
    }
    const double e = U(b, vars.gas_energy(), K, J, I) / alpha_g - kinetic;
    factor = 1.0 / (eos.gamma - 1.0);
    if (vars.multigas()) {
      double extra[gas::kMaxSpecies], Y[gas::kMaxSpecies];
      for (int s = 1; s < vars.nspecies; ++s) extra[s - 1] = U(b, vars.gas_species_density(s), K, J, I) / arho;
      gas::complete_mass_fractions(vars.nspecies, extra, Y);
      factor = species.conservative_energy_factor ? gas::mixture_energy_factor(species, Y)
                                                  : U(b, vars.gas_energy_factor(), K, J, I) / alpha_g;
    }
    w.p = e / factor;
    return w;
  }

  // (b, t1, t0): block and the two transverse indices (all cells, ghosts included).
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int t1, const int t0) const {
    if (!on_face(b)) return;
    int idx[3] = {0, 0, 0};
    const int a0 = d == 0 ? 1 : 0, a1 = d == 2 ? 1 : 2;  // the transverse axes
    idx[a0] = t0;
    idx[a1] = t1;
    const int inward = side ? -1 : 1;
    const int face_cell = side ? grid.ng + grid.cells[d] - 1 : grid.ng;
    idx[d] = face_cell;
    const int I = idx[0], J = idx[1], K = idx[2];
    const int di = d == 0, dj = d == 1, dk = d == 2;
    double factor_in = 0, factor_inner = 0;
    const gas::GasPrimitive in = interior_gas(b, K, J, I, factor_in);
    const double gamma_in = 1.0 + 1.0 / factor_in;
    // The two cells behind the face cell (a block of fewer than three cells
    // along d: zero gradient).
    gas::LeavingWaveSlope slope;
    if (grid.cells[d] >= 3) {
      const int s1 = inward, s2 = 2 * inward;
      const gas::GasPrimitive inner1 = interior_gas(b, K + s1 * dk, J + s1 * dj, I + s1 * di, factor_inner);
      const gas::GasPrimitive inner2 = interior_gas(b, K + s2 * dk, J + s2 * dj, I + s2 * di, factor_inner);
      slope = gas::leaving_wave_slope(in, inner1, inner2, gamma_in, d, side ? 1.0 : -1.0);
    }
    const double arho = U(b, vars.gas_density(), K, J, I);

    gas::GasPrimitive goal = target.gas;
    if (hydrostatic.on) {
      double x[3];
      for (int m = 0; m < 3; ++m) x[m] = geom.center(b, m, idx[m]);
      const gas::IdealGas target_gas = gas::mixture_gas(species, target.mass_fraction);
      const double f = hydrostatic.factor(x, grid.dim, target_gas.R, target_gas.temperature(goal.rho, goal.p));
      goal.p *= f;
      goal.rho *= f;
    }
    const double outward = side ? 1.0 : -1.0;
    const double relaxation = fmin(1.0, relaxation_per_length * geom.dx(b, d));
    for (int layer = 0; layer < grid.ng; ++layer) {
      const double distance = layer + 1;  // cells past the face cell
      const gas::GasPrimitive g =
          gas::characteristic_ghost_state(in, goal, gamma_in, d, outward, relaxation, slope, distance);
      const bool entering = outward * g.u[d] < 0.0;
      const double factor_ghost =
          vars.multigas() && entering ? gas::mixture_energy_factor(species, target.mass_fraction) : factor_in;
      double v2 = 0;
      for (int m = 0; m < vars.dim; ++m) v2 += g.u[m] * g.u[m];
      idx[d] = side ? grid.ng + grid.cells[d] + layer : grid.ng - 1 - layer;
      const int gi = idx[0], gj = idx[1], gk = idx[2];
      const double ag = gas_fraction(b, gk, gj, gi);
      if (vars.multigas()) {
        for (int s = 1; s < vars.nspecies; ++s) {
          const double Y = entering ? target.mass_fraction[s] : U(b, vars.gas_species_density(s), K, J, I) / arho;
          U(b, vars.gas_species_density(s), gk, gj, gi) = ag * g.rho * Y;
        }
        U(b, vars.gas_energy_factor(), gk, gj, gi) = ag * factor_ghost;
      }
      U(b, vars.gas_density(), gk, gj, gi) = ag * g.rho;
      for (int m = 0; m < vars.dim; ++m) U(b, vars.gas_momentum(m), gk, gj, gi) = ag * g.rho * g.u[m];
      U(b, vars.gas_energy(), gk, gj, gi) = ag * (g.p * factor_ghost + 0.5 * g.rho * v2);
    }
  }
};

}  // namespace grainshock
