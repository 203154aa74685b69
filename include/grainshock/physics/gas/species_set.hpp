#pragma once
// The ideal gases of a run (gas.species) and the closures of their mixture
// from the mass fractions Y_s (docs/model.md, "Several gases"):
//   R = sum Y_s R_s, c_v = sum Y_s c_v,s (Dalton: a mixture of ideal gases
//   is an ideal gas with mass-weighted specific constants),
//   1/(gamma - 1) = c_v / R,
//   viscosity and conductivity by Wilke's mixing rule (Wilke 1950; the
//   conductivity with the same weights, the Mason-Saxena form).
// Y arrays hold every species, Y[0] (the default species) included.
#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/physics/gas/ideal_gas.hpp"

namespace grainshock::gas {

constexpr int kMaxSpecies = 8;

struct SpeciesSet {
  int n = 1;
  // gas.interface: conservative takes 1/(gamma-1) from the mass fractions in
  // every cell (the textbook conservative update, which makes pressure
  // oscillate at a material interface; kept to show that), instead of the
  // advected value.
  bool conservative_energy_factor = false;
  double gamma[kMaxSpecies] = {1.4};
  double R[kMaxSpecies] = {kUniversalGasConstant / 0.0289647};     // J/(kg K)
  double molar_mass[kMaxSpecies] = {0.0289647};                    // kg/mol
  double viscosity[kMaxSpecies] = {1.8e-5};                        // Pa s
  double conductivity[kMaxSpecies] = {0.026};                      // W/(m K)

  KOKKOS_INLINE_FUNCTION IdealGas species_gas(int s) const {
    IdealGas g;
    g.gamma = gamma[s];
    g.R = R[s];
    return g;
  }
};

// The species set of a run with one gas.
inline SpeciesSet single_gas(const IdealGas& g) {
  SpeciesSet s;
  s.gamma[0] = g.gamma;
  s.R[0] = g.R;
  s.molar_mass[0] = kUniversalGasConstant / g.R;
  return s;
}

// All n mass fractions from the n - 1 of species 1..n-1.
KOKKOS_INLINE_FUNCTION void complete_mass_fractions(int n, const double* extra, double* Y) {
  double rest = 1.0;
  for (int s = 1; s < n; ++s) {
    Y[s] = extra[s - 1];
    rest -= Y[s];
  }
  Y[0] = rest;
}

KOKKOS_INLINE_FUNCTION double mixture_gas_constant(const SpeciesSet& g, const double* Y) {
  double R = 0;
  for (int s = 0; s < g.n; ++s) R += Y[s] * g.R[s];
  return R;
}

// 1/(gamma - 1) = c_v / R of the mixture.
KOKKOS_INLINE_FUNCTION double mixture_energy_factor(const SpeciesSet& g, const double* Y) {
  double cv = 0, R = 0;
  for (int s = 0; s < g.n; ++s) {
    cv += Y[s] * g.R[s] / (g.gamma[s] - 1.0);
    R += Y[s] * g.R[s];
  }
  return cv / R;
}

// The mixture as one ideal gas; a single species is returned exactly as given.
KOKKOS_INLINE_FUNCTION IdealGas mixture_gas(const SpeciesSet& g, const double* Y) {
  if (g.n == 1) return g.species_gas(0);
  IdealGas m;
  m.gamma = 1.0 + 1.0 / mixture_energy_factor(g, Y);
  m.R = mixture_gas_constant(g, Y);
  return m;
}

// The gas of a cell from its advected 1/(gamma-1) and its mass fractions.
KOKKOS_INLINE_FUNCTION IdealGas gas_with_energy_factor(const SpeciesSet& g, const double* Y, double energy_factor) {
  IdealGas m;
  m.gamma = 1.0 + 1.0 / energy_factor;
  m.R = mixture_gas_constant(g, Y);
  return m;
}

// Wilke's rule for a property phi_s (viscosity; conductivity with the same
// weights): phi = sum_i x_i phi_i / sum_j x_j Phi_ij, with mole fractions x
// and Phi_ij = [1 + (mu_i/mu_j)^(1/2) (M_j/M_i)^(1/4)]^2 / [8 (1 + M_i/M_j)]^(1/2).
KOKKOS_INLINE_FUNCTION double wilke_mixture_property(const SpeciesSet& g, const double* Y, const double* phi) {
  if (g.n == 1) return phi[0];
  double x[kMaxSpecies], moles = 0;
  for (int s = 0; s < g.n; ++s) {
    x[s] = (Y[s] > 0.0 ? Y[s] : 0.0) / g.molar_mass[s];
    moles += x[s];
  }
  double result = 0;
  for (int i = 0; i < g.n; ++i) {
    if (!(x[i] > 0.0)) continue;
    double denominator = 0;
    for (int j = 0; j < g.n; ++j) {
      const double a = 1.0 + sqrt(g.viscosity[i] / g.viscosity[j]) * sqrt(sqrt(g.molar_mass[j] / g.molar_mass[i]));
      denominator += x[j] * a * a / sqrt(8.0 * (1.0 + g.molar_mass[i] / g.molar_mass[j]));
    }
    result += x[i] * phi[i] / denominator;
  }
  return moles > 0.0 ? result : phi[0];
}

}  // namespace grainshock::gas
