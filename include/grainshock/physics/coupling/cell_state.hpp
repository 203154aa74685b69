#pragma once
// The conserved state of one cell of the multiphase mixture, as the source
// integrators see it: gas (alpha_g rho_g, momentum, total energy) and each
// bin (alpha rho, momentum, pseudo-thermal energy alpha rho E_pte with
// E_pte = 3/2 Theta, internal energy alpha rho e with e = Cv T).
#include <Kokkos_Core.hpp>

#include "grainshock/core/unroll.hpp"
#include "grainshock/physics/granular/bin_arrays.hpp"

namespace grainshock {

struct GasCell {
  double alpha_rho = 0, momentum[3] = {0, 0, 0}, energy = 0;
};

struct BinCell {
  double alpha_rho = 0, momentum[3] = {0, 0, 0}, pte = 0, internal = 0;
};

// A cell with NB bins fixed at compile time (its arrays and the loops of
// the source integrators sized to NB), or NB = 0: room for kMaxBins and the
// count in `nbins` (the generic fallback, and what tests and diagnostics use).
template <int NB>
constexpr int bin_capacity = NB > 0 ? NB : granular::kMaxBins;

using granular::for_each_bin_of;

template <int NB>
struct MixtureCellOf {
  static_assert(NB >= 0 && NB <= granular::kMaxBins, "a count of bins");
  GasCell gas;
  BinCell bin[bin_capacity<NB>];
  int nbins = NB;
};
using MixtureCell = MixtureCellOf<0>;

// Constant material properties of a bin.
struct BinMaterial {
  double diameter = 0;     // m
  double density = 0;      // kg/m^3, the grain material
  double restitution = 0;  // coefficient of restitution e
  double cv = 0;           // J/(kg K)
};

}  // namespace grainshock
