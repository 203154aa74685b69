#pragma once
// Calorically perfect gas: p = rho R T, E = p/(rho (gamma-1)) + |v|^2/2.
#include <Kokkos_Core.hpp>
#include <cmath>

namespace grainshock::gas {

constexpr double kUniversalGasConstant = 8.314462618;  // J/(mol K)

struct IdealGas {
  double gamma = 1.4;
  double R = kUniversalGasConstant / 0.0289647;  // specific gas constant, J/(kg K)

  KOKKOS_FORCEINLINE_FUNCTION double pressure(double rho, double kinetic_per_volume, double energy_per_volume) const {
    return (gamma - 1.0) * (energy_per_volume - kinetic_per_volume);
  }
  KOKKOS_FORCEINLINE_FUNCTION double energy_per_volume(double rho, double v2, double p) const {
    return p / (gamma - 1.0) + 0.5 * rho * v2;
  }
  KOKKOS_FORCEINLINE_FUNCTION double sound_speed(double rho, double p) const { return std::sqrt(gamma * p / rho); }
  KOKKOS_FORCEINLINE_FUNCTION double temperature(double rho, double p) const { return p / (rho * R); }
  KOKKOS_FORCEINLINE_FUNCTION double density(double p, double T) const { return p / (R * T); }
};

// A gas state in primitive variables; velocity in the global frame.
struct GasPrimitive {
  double rho = 0, u[3] = {0, 0, 0}, p = 0;
};

}  // namespace grainshock::gas
