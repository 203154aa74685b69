#pragma once
// Which cell states the solver accepts: the one test behind the time step's
// stop on a non-physical state, the step retry, and the rule that nothing is
// written from a state that fails it. Works on device views and host mirrors.
#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/state/variables.hpp"

namespace grainshock {

enum class Violation : int {
  None = 0,
  GasDensityOrPressure,  // rho or p not positive, or not finite
  GasVelocity,           // not finite
  BinVolumeFraction,     // negative or not finite
  SolidsFraction,        // the bins' alpha sum reaches 1
  BinVelocity,           // of a present bin, not finite
  BinTheta,              // granular temperature negative or not finite
  BinTemperature,        // not positive, or not finite
  CompactionSpeed,       // not finite or negative
  GasComposition,        // a mass fraction outside [0, 1] (beyond round-off) or 1/(gamma-1) not positive
};

// Mass fractions may leave [0, 1] by round-off, not by more.
constexpr double kMassFractionSlack = 1e-6;

KOKKOS_INLINE_FUNCTION bool finite_number(double x) { return x - x == 0.0; }

// The first violation in cell (b, k, j, i); `bin` is set to the offending bin
// (0-based) where the violation belongs to one. Absent bins (alpha = 0) carry
// no velocity, Theta or temperature of their own and are not checked for them.
template <class WView, class CView>
KOKKOS_INLINE_FUNCTION Violation first_violation(const WView& W, const CView& C, const VariableLayout& v, int b,
                                                 int k, int j, int i, int& bin) {
  bin = -1;
  const double rho = W(b, v.prim_density(), k, j, i), p = W(b, v.prim_pressure(), k, j, i);
  if (!(rho > 0.0 && p > 0.0 && finite_number(rho) && finite_number(p))) return Violation::GasDensityOrPressure;
  for (int d = 0; d < v.dim; ++d)
    if (!finite_number(W(b, v.prim_velocity(d), k, j, i))) return Violation::GasVelocity;
  if (v.multigas()) {
    const double factor = W(b, v.prim_energy_factor(), k, j, i);
    if (!(factor > 0.0 && finite_number(factor))) return Violation::GasComposition;
    double sum = 0;
    for (int s = 1; s < v.nspecies; ++s) {
      const double Y = W(b, v.prim_mass_fraction(s), k, j, i);
      if (!(Y >= -kMassFractionSlack && Y <= 1.0 + kMassFractionSlack)) return Violation::GasComposition;
      sum += Y;
    }
    if (!(sum <= 1.0 + kMassFractionSlack)) return Violation::GasComposition;
  }
  double alpha_s = 0;
  bool any_present = false;
  for (int l = 0; l < v.nbins; ++l) {
    bin = l;
    const double alpha = W(b, v.prim_alpha(l), k, j, i);
    if (!(alpha >= 0.0 && finite_number(alpha))) return Violation::BinVolumeFraction;
    alpha_s += alpha;
    if (!(alpha > 0.0)) continue;
    any_present = true;
    for (int d = 0; d < v.dim; ++d)
      if (!finite_number(W(b, v.prim_bin_velocity(l, d), k, j, i))) return Violation::BinVelocity;
    const double theta = W(b, v.prim_theta(l), k, j, i), T = W(b, v.prim_temperature(l), k, j, i);
    if (!(theta >= 0.0 && finite_number(theta))) return Violation::BinTheta;
    if (!(T > 0.0 && finite_number(T))) return Violation::BinTemperature;
  }
  bin = -1;
  if (!(alpha_s < 1.0)) return Violation::SolidsFraction;
  if (any_present) {
    const double c_s = C(b, v.closure_compaction_speed(), k, j, i);
    if (!(c_s >= 0.0 && finite_number(c_s))) return Violation::CompactionSpeed;
  }
  return Violation::None;
}

// A few words for the message that names the cell.
inline const char* describe(Violation v) {
  switch (v) {
    case Violation::None: return "admissible";
    case Violation::GasDensityOrPressure: return "gas density or pressure not positive or not finite";
    case Violation::GasVelocity: return "gas velocity not finite";
    case Violation::BinVolumeFraction: return "volume fraction negative or not finite";
    case Violation::SolidsFraction: return "solids volume fraction at or above 1";
    case Violation::BinVelocity: return "velocity not finite";
    case Violation::BinTheta: return "granular temperature negative or not finite";
    case Violation::BinTemperature: return "temperature not positive or not finite";
    case Violation::CompactionSpeed: return "compaction speed not finite";
    case Violation::GasComposition: return "gas mass fraction outside [0, 1] or 1/(gamma-1) not positive";
  }
  return "?";
}

}  // namespace grainshock
