#pragma once
// W from U in a granular run: gas (rho_g = alpha_g rho_g / alpha_g,
// velocity, p) and per bin (alpha, velocity, Theta, T), ghosts included.
// MixtureToPrimitive reads the dimension, the bin count and the gases at
// run time; OneGasMixtureToPrimitive<DIM, NB> is the same arithmetic for one
// gas with both counts fixed, written on row pointers so that a row of cells
// runs on the vector lanes (parallel_for_vectorised); the two agree to
// rounding (tests/unit/test_bin_count_kernels.cpp).
#include <Kokkos_Core.hpp>
#include <string>

#include "grainshock/core/unroll.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/physics/coupling/granular_model.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/gas/species_primitives.hpp"
#include "grainshock/physics/gas/species_set.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

// One bin's primitives from its conserved values. A bin below kAbsentAlpha
// has no velocity or Theta of its own (0) and takes the gas temperature.
struct BinPrimitiveValues {
  double alpha, theta, temperature;
  bool present;
};
KOKKOS_FORCEINLINE_FUNCTION BinPrimitiveValues bin_primitive_values(double arho, double pte, double internal,
                                                                    const BinMaterial& mat, double T_gas) {
  BinPrimitiveValues v;
  v.alpha = arho / mat.density;
  v.present = v.alpha > kAbsentAlpha;
  const double theta = v.present ? (2.0 / 3.0) * pte / arho : 0.0;
  // Round-off below zero reads as 0; a NaN stays NaN for the admissibility check.
  v.theta = theta < 0.0 ? 0.0 : theta;
  v.temperature = v.present ? internal / (arho * mat.cv) : T_gas;
  return v;
}

struct MixtureToPrimitive {
  FieldView U, W;
  VariableLayout vars;
  gas::IdealGas eos;
  BinSet bins;
  gas::SpeciesSet species;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    double alpha_s = 0;
    for (int l = 0; l < vars.nbins; ++l) alpha_s += U(b, vars.bin_density(l), k, j, i) / bins.mat[l].density;
    const double alpha_g = 1.0 - alpha_s;
    const double arho_g = U(b, vars.gas_density(), k, j, i);
    const double rho_g = arho_g / alpha_g;
    double kinetic = 0;
    W(b, vars.prim_density(), k, j, i) = rho_g;
    for (int d = 0; d < vars.dim; ++d) {
      const double u = U(b, vars.gas_momentum(d), k, j, i) / arho_g;
      W(b, vars.prim_velocity(d), k, j, i) = u;
      kinetic += 0.5 * rho_g * u * u;
    }
    double p, T_gas;
    if (vars.multigas()) {
      const double factor = gas::multigas_primitives(U, W, vars, species, alpha_g, b, k, j, i);
      p = (U(b, vars.gas_energy(), k, j, i) / alpha_g - kinetic) / factor;
      double extra[gas::kMaxSpecies], Y[gas::kMaxSpecies];
      for (int s = 1; s < vars.nspecies; ++s) extra[s - 1] = W(b, vars.prim_mass_fraction(s), k, j, i);
      gas::complete_mass_fractions(vars.nspecies, extra, Y);
      T_gas = p / (rho_g * gas::mixture_gas_constant(species, Y));
    } else {
      p = eos.pressure(rho_g, kinetic, U(b, vars.gas_energy(), k, j, i) / alpha_g);
      T_gas = eos.temperature(rho_g, p);
    }
    W(b, vars.prim_pressure(), k, j, i) = p;
    for (int l = 0; l < vars.nbins; ++l) {
      const double arho = U(b, vars.bin_density(l), k, j, i);
      const BinPrimitiveValues v = bin_primitive_values(arho, U(b, vars.bin_pte(l), k, j, i),
                                                        U(b, vars.bin_internal(l), k, j, i), bins.mat[l], T_gas);
      W(b, vars.prim_alpha(l), k, j, i) = v.alpha;
      for (int d = 0; d < vars.dim; ++d)
        W(b, vars.prim_bin_velocity(l, d), k, j, i) = v.present ? U(b, vars.bin_momentum(l, d), k, j, i) / arho : 0.0;
      W(b, vars.prim_theta(l), k, j, i) = v.theta;
      W(b, vars.prim_temperature(l), k, j, i) = v.temperature;
    }
  }
};

// One gas, DIM and NB fixed. Holds only the bins' materials it reads: a
// row's local copy of the whole 16-bin set would stay in memory, and the
// vectoriser reload the views after every store.
template <int DIM, int NB>
struct OneGasMixtureToPrimitive {
  static_assert(DIM >= 1 && DIM <= 3 && NB >= 1, "fixed dimension and bin count");
  FieldView U, W;
  VariableLayout vars;
  gas::IdealGas eos;
  BinMaterial mat[NB];

  OneGasMixtureToPrimitive(const FieldView& U_, const FieldView& W_, const VariableLayout& vars_,
                           const gas::IdealGas& eos_, const BinSet& bins)
      : U(U_), W(W_), vars(vars_), eos(eos_) {
    for (int l = 0; l < NB; ++l) mat[l] = bins.mat[l];
  }

  KOKKOS_FORCEINLINE_FUNCTION double in(int c, int b, int k, int j, int i) const { return row_of(U, b, c, k, j)[i]; }
  KOKKOS_FORCEINLINE_FUNCTION double& out(int c, int b, int k, int j, int i) const { return row_of(W, b, c, k, j)[i]; }

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    double alpha_s = 0;
    GS_UNROLL
    for (int l = 0; l < NB; ++l) alpha_s += in(vars.bin_density(l), b, k, j, i) / mat[l].density;
    const double alpha_g = 1.0 - alpha_s;
    const double arho_g = in(vars.gas_density(), b, k, j, i);
    const double rho_g = arho_g / alpha_g;
    double kinetic = 0;
    out(vars.prim_density(), b, k, j, i) = rho_g;
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      const double u = in(vars.gas_momentum(d), b, k, j, i) / arho_g;
      out(vars.prim_velocity(d), b, k, j, i) = u;
      kinetic += 0.5 * rho_g * u * u;
    }
    const double p = eos.pressure(rho_g, kinetic, in(vars.gas_energy(), b, k, j, i) / alpha_g);
    const double T_gas = eos.temperature(rho_g, p);
    out(vars.prim_pressure(), b, k, j, i) = p;
    GS_UNROLL
    for (int l = 0; l < NB; ++l) {
      const double arho = in(vars.bin_density(l), b, k, j, i);
      const BinPrimitiveValues v = bin_primitive_values(arho, in(vars.bin_pte(l), b, k, j, i),
                                                        in(vars.bin_internal(l), b, k, j, i), mat[l], T_gas);
      out(vars.prim_alpha(l), b, k, j, i) = v.alpha;
      GS_UNROLL
      for (int d = 0; d < DIM; ++d)
        out(vars.prim_bin_velocity(l, d), b, k, j, i) = v.present ? in(vars.bin_momentum(l, d), b, k, j, i) / arho : 0.0;
      out(vars.prim_theta(l), b, k, j, i) = v.theta;
      out(vars.prim_temperature(l), b, k, j, i) = v.temperature;
    }
  }
};

// W from U over `cells`: OneGasMixtureToPrimitive for one gas and 1-8
// bins, MixtureToPrimitive otherwise.
void mixture_to_primitive(const std::string& name, const CellRange& cells, const FieldView& U, const FieldView& W,
                          const VariableLayout& vars, const gas::IdealGas& eos, const BinSet& bins,
                          const gas::SpeciesSet& species);

}  // namespace grainshock
