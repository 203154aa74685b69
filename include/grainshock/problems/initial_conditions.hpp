#pragma once
// Initial mixture state: a background, optionally a planar shock, then
// regions painted in order. Evaluated on the device at each cell centre.
#include <Kokkos_Core.hpp>
#include <cmath>
#include <vector>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

enum class RegionShape : int { HalfSpace = 0, Box = 1, Sphere = 2, Cylinder = 3 };

// A region either sets the state of the cells whose centre it contains
// (later regions win), or, as a charge, adds `energy_density` [J/m^3] to the
// gas total energy of those cells on top of whatever state they hold.
// Coordinates are the mesh's own: (r) or (r, z) on curvilinear meshes.
struct Region {
  RegionShape shape = RegionShape::Box;
  int axis = 0;                      // halfspace normal; cylinder axis
  bool below = true;                 // halfspace: the side of `position` covered
  double position = 0;
  double lower[3] = {-1e300, -1e300, -1e300}, upper[3] = {1e300, 1e300, 1e300};
  double center[3] = {0, 0, 0}, radius = 0;
  double half_length = 1e300;        // cylinder: half its length along the axis
  bool deposit = false;              // a charge: adds energy_density, keeps the state
  double energy = 0;                 // a charge's energy [J, or J per unit length/area of the inactive dimensions]
  double energy_density = 0;         // energy / the volume of the cells it paints on the mesh
  MixturePrimitive state;

  KOKKOS_INLINE_FUNCTION bool contains(const double x[3], int dim) const {
    switch (shape) {
      case RegionShape::HalfSpace: return below ? x[axis] < position : x[axis] >= position;
      case RegionShape::Box:
        for (int d = 0; d < dim; ++d)
          if (x[d] < lower[d] || x[d] >= upper[d]) return false;
        return true;
      case RegionShape::Sphere: {
        double r2 = 0;
        for (int d = 0; d < dim; ++d) r2 += (x[d] - center[d]) * (x[d] - center[d]);
        return r2 < radius * radius;
      }
      case RegionShape::Cylinder: {
        double r2 = 0;
        for (int d = 0; d < dim; ++d)
          if (d != axis) r2 += (x[d] - center[d]) * (x[d] - center[d]);
        const bool along = axis >= dim || (x[axis] - center[axis] < half_length && center[axis] - x[axis] < half_length);
        return along && r2 < radius * radius;
      }
    }
    return false;
  }

  // Whether any point of the box [lo, hi) lies inside (host side: where to refine).
  bool overlaps(const double lo[3], const double hi[3], int dim) const {
    auto gap2 = [&](int d) {  // squared distance from the centre to the box along d
      const double g = center[d] < lo[d] ? lo[d] - center[d] : center[d] > hi[d] ? center[d] - hi[d] : 0.0;
      return g * g;
    };
    switch (shape) {
      case RegionShape::HalfSpace: return below ? lo[axis] < position : hi[axis] > position;
      case RegionShape::Box:
        for (int d = 0; d < dim; ++d)
          if (!(lo[d] < upper[d] && hi[d] > lower[d])) return false;
        return true;
      case RegionShape::Sphere: {
        double r2 = 0;
        for (int d = 0; d < dim; ++d) r2 += gap2(d);
        return r2 < radius * radius;
      }
      case RegionShape::Cylinder: {
        double r2 = 0;
        for (int d = 0; d < dim; ++d)
          if (d != axis) r2 += gap2(d);
        const bool along = axis >= dim || (lo[axis] < center[axis] + half_length && hi[axis] > center[axis] - half_length);
        return along && r2 < radius * radius;
      }
    }
    return false;
  }
};

// An isothermal gas at rest under gravity g: each cell's gas pressure and
// density are the painted ones times exp(g . (x - reference)/(R T)), so the
// pressure a state gives holds at the reference point and dp/dx = rho_g g.
struct HydrostaticGas {
  bool on = false;
  double g[3] = {0, 0, 0};
  double reference[3] = {0, 0, 0};

  KOKKOS_INLINE_FUNCTION double factor(const double x[3], int dim, double R, double T) const {
    double gx = 0;
    for (int d = 0; d < dim; ++d) gx += g[d] * (x[d] - reference[d]);
    return std::exp(gx / (R * T));
  }
};

struct InitialCondition {
  MixturePrimitive background;
  std::vector<Region> regions;  // a shock is a halfspace region holding the post-shock state
  HydrostaticGas hydrostatic;
};

struct PaintInitialState {
  FieldView U;
  BlockGrid grid;
  BlockGeometry geom;
  VariableLayout vars;
  gas::SpeciesSet species;
  BinSet bins;
  MixturePrimitive background;
  Kokkos::View<const Region*> regions;
  HydrostaticGas hydrostatic;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const int local[3] = {i, j, k};
    double x[3];
    for (int d = 0; d < 3; ++d) x[d] = geom.center(b, d, local[d]);
    int inside = -1;
    double added_energy = 0;
    for (int r = 0; r < static_cast<int>(regions.extent(0)); ++r) {
      if (!regions(r).contains(x, grid.dim)) continue;
      if (regions(r).deposit)
        added_energy += regions(r).energy_density;
      else
        inside = r;
    }
    MixturePrimitive w = inside >= 0 ? regions(inside).state : background;
    if (hydrostatic.on) {
      const gas::IdealGas eos = gas::mixture_gas(species, w.mass_fraction);
      const double f = hydrostatic.factor(x, grid.dim, eos.R, eos.temperature(w.gas.rho, w.gas.p));
      w.gas.p *= f;
      w.gas.rho *= f;
    }
    double u[kMaxConserved];
    mixture_to_conserved(w, vars, bins, species, u);
    u[vars.gas_energy()] += added_energy;
    for (int c = 0; c < vars.num_conserved(); ++c) U(b, c, k, j, i) = u[c];
  }
};

// Volume of the interior cells whose centre `r` contains.
struct PaintedVolume {
  BlockGeometry geom;
  Region region;
  int dim;
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, double& v) const {
    const int local[3] = {i, j, k};
    double x[3];
    for (int d = 0; d < 3; ++d) x[d] = geom.center(b, d, local[d]);
    if (region.contains(x, dim)) v += geom.cell_volume(b, i);
  }
};

// Paints U, ghosts included. A charge's energy is spread over the cells it
// paints on this mesh (whatever their levels), so it deposits exactly its
// energy.
void paint_initial_state(const FieldView& U, const BlockGrid& grid, const BlockGeometry& geom,
                         const VariableLayout& vars, const gas::SpeciesSet& species, const BinSet& bins,
                         const InitialCondition& ic);

}  // namespace grainshock
