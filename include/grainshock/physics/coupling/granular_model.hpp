#pragma once
// What the granular kernels know of the model (bins, packing, friction, the
// dense-packing flux) and the thresholds at which a bin counts as absent or
// at its edge.
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/granular/ausm_flux.hpp"
#include "grainshock/physics/granular/friction.hpp"
#include "grainshock/physics/granular/max_packing.hpp"
#include "grainshock/physics/granular/radial_distribution.hpp"

namespace grainshock {

// A bin with alpha below this is absent: its velocity and Theta read as 0
// and its temperature as the gas temperature, so no division by a vanishing
// alpha rho reaches a flux or a closure.
constexpr double kAbsentAlpha = 1e-12;
// A bin's edge (cloud front, layer top) is in a face's stencil where its
// alpha varies by more than this factor across the four cells; there its
// specific energies (Theta, T) are taken from the cells, not reconstructed
// (BinFaceFlux, docs/model.md "Leading edges").
constexpr double kEdgeAlphaRatio = 2.0;

// Everything the granular kernels need to know about the model.
struct GranularModel {
  BinSet bins;
  double alpha_max_single = 0.65;
  granular::RdfModel rdf = granular::RdfModel::Lebowitz;
  granular::FrictionParams friction;  // Fr = 0 when friction is off
  granular::DensePacking dense;
  // Below this volume fraction on either side of a face a bin's solids
  // pressure no longer pushes across that face (BinFaceFlux;
  // granular.free_surface_alpha).
  double free_surface_alpha = 1e-6;
};

// The Yu-Standish coefficients of a run's bins (one single-size limit for
// all), built on the host once per launch for the kernels that need the
// mixture's packing limit.
template <int CAP = granular::kMaxBins>
KOKKOS_INLINE_FUNCTION granular::PackingTable<CAP> packing_table_of(const BinSet& bins, double alpha_max_single) {
  double d[granular::kMaxBins], am[granular::kMaxBins];
  for (int l = 0; l < bins.n; ++l) {
    d[l] = bins.mat[l].diameter;
    am[l] = alpha_max_single;
  }
  return granular::make_packing_table<CAP>(d, am, bins.n);
}

}  // namespace grainshock
