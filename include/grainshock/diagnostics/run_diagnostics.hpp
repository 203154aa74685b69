#pragma once
// The quantities of a history.csv row: mixture totals of mass, momentum and
// energy (gas total energy plus each bin's pseudo-thermal, internal and
// kinetic energy), then per bin its mass, mass-weighted mean x-velocity
// (binN.u_mean) and cloud edges along x where alpha exceeds a threshold
// (binN.x_min, binN.x_max; NaN while the bin is nowhere above it). With a
// granular-shock threshold (output.shock_alpha > 0) also the granular shock
// radius and the contact radius along rays from output.blast_center
// (diagnostics/blast_rays.hpp; in 1D the one ray along +x, the radius on
// curvilinear meshes), and with output.surface_height the ejecta front above
// it. With output.lifting, per bin its mass above the layer top
// (binN.lifted_mass), and where bins are marked coal or rock the total
// incombustible content of that lifted dust, tic_lifted = rock / (rock +
// coal) (thesis Sec. 5.4.3; NaN while nothing marked is lifted).
#include <Kokkos_Core.hpp>
#include <string>
#include <vector>

#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

class Simulation;

// One reduction: value[0..ncomp) sums of U*vol, then per bin its kinetic
// energy sum, then per bin (-x_min, x_max) as maxima.
struct MixtureDiagnosticsKernel {
  using value_type = double[];
  using size_type = int;
  FieldView U, W;
  BlockGeometry geom;
  VariableLayout vars;
  double edge_alpha;
  int value_count;

  KOKKOS_INLINE_FUNCTION int kinetic(int l) const { return vars.num_conserved() + l; }
  KOKKOS_INLINE_FUNCTION int edge(int l) const { return vars.num_conserved() + vars.nbins + 2 * l; }

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, value_type v) const {
    const double vol = geom.cell_volume(b, i);
    for (int c = 0; c < vars.num_conserved(); ++c) v[c] += U(b, c, k, j, i) * vol;
    const double x = geom.center(b, 0, i);
    for (int l = 0; l < vars.nbins; ++l) {
      const double arho = U(b, vars.bin_density(l), k, j, i);
      if (arho > 0.0) {
        double m2 = 0;
        for (int d = 0; d < vars.dim; ++d) m2 += U(b, vars.bin_momentum(l, d), k, j, i) * U(b, vars.bin_momentum(l, d), k, j, i);
        v[kinetic(l)] += 0.5 * m2 / arho * vol;
      }
      if (W(b, vars.prim_alpha(l), k, j, i) > edge_alpha) {
        if (-x > v[edge(l)]) v[edge(l)] = -x;
        if (x > v[edge(l) + 1]) v[edge(l) + 1] = x;
      }
    }
  }
  KOKKOS_INLINE_FUNCTION void init(value_type v) const {
    for (int c = 0; c < value_count; ++c) v[c] = c < edge(0) ? 0.0 : -1e300;
  }
  // Kokkos 4 calls the plain join; Kokkos 3.4 looks for the volatile one.
  KOKKOS_INLINE_FUNCTION void join(value_type dst, const value_type src) const { join_into(dst, src); }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type dst, const volatile value_type src) const {
    join_into(dst, src);
  }
  template <class Dst, class Src>
  KOKKOS_INLINE_FUNCTION void join_into(Dst dst, Src src) const {
    for (int c = 0; c < edge(0); ++c) dst[c] += src[c];
    for (int c = edge(0); c < value_count; ++c)
      if (src[c] > dst[c]) dst[c] = src[c];
  }
};

// Per bin, its mass in the cells whose centre lies above `layer_top` along y
// (the dust lifted off a layer).
struct LiftedMassKernel {
  using value_type = double[];
  using size_type = int;
  FieldView U;
  BlockGeometry geom;
  VariableLayout vars;
  double layer_top;
  int value_count;  // = vars.nbins

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, value_type v) const {
    if (!(geom.center(b, 1, j) > layer_top)) return;
    const double vol = geom.cell_volume(b, i);
    for (int l = 0; l < vars.nbins; ++l) v[l] += U(b, vars.bin_density(l), k, j, i) * vol;
  }
  KOKKOS_INLINE_FUNCTION void init(value_type v) const {
    for (int c = 0; c < value_count; ++c) v[c] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type dst, const value_type src) const {
    for (int c = 0; c < value_count; ++c) dst[c] += src[c];
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type dst, const volatile value_type src) const {
    for (int c = 0; c < value_count; ++c) dst[c] += src[c];
  }
};

struct HistoryRow {
  std::vector<std::string> names;
  std::vector<double> values;
};

HistoryRow history_row(Simulation& sim, double edge_alpha, double shock_alpha = 0);

}  // namespace grainshock
