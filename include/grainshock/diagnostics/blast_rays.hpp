#pragma once
// Fronts of the total solids fraction along rays from a point: the granular
// shock (the farthest cell above a threshold), the contact or cavity edge
// (the farthest cell inside that shock at or below a lower threshold, so dust
// that falls back to the centre does not hide the cavity) and the ejecta top
// above a surface (thesis Sec. 6.2-6.3). A cell is on a ray when the ray's
// line passes through the cell (any corner on each side, or on it); its
// distance along the ray is that of its centre's projection. In 1D every
// cell is on the one ray along +x.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/geometry.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

constexpr int kMaxBlastRays = 10;  // output.blast_rays (8) plus the ejecta ray

struct BlastRay {
  double origin[2] = {0, 0};
  double direction[2] = {1, 0};  // unit
};

// Distance along the ray of the cell's centre, or a negative number where
// the ray does not pass through the cell (or the cell lies behind its start).
KOKKOS_INLINE_FUNCTION double distance_along_ray(const BlastRay& ray, const BlockGeometry& geom, int dim, int b,
                                                 int j, int i) {
  const double cx = geom.center(b, 0, i) - ray.origin[0];
  if (dim == 1) return cx * ray.direction[0];
  const double cy = geom.center(b, 1, j) - ray.origin[1];
  const double s = cx * ray.direction[0] + cy * ray.direction[1];
  if (!(s > 0)) return -1;
  // Signed distances of the four corners from the ray's line.
  const double hx = 0.5 * geom.dx(b, 0), hy = 0.5 * geom.dx(b, 1);
  const double nx = -ray.direction[1], ny = ray.direction[0];
  const double centre = cx * nx + cy * ny;
  const double reach = hx * (nx < 0 ? -nx : nx) + hy * (ny < 0 ? -ny : ny);
  // The slack keeps a ray along a cell face (90 degrees from a point on the
  // axis: cos(pi/2) is 6e-17, not 0) on the cells of both sides.
  return (centre < 0 ? -centre : centre) <= reach * (1 + 1e-10) ? s : -1;
}

KOKKOS_INLINE_FUNCTION double total_solids_fraction(const FieldView& W, const VariableLayout& vars, int b, int k,
                                                    int j, int i) {
  double a = 0;
  for (int l = 0; l < vars.nbins; ++l) a += W(b, vars.prim_alpha(l), k, j, i);
  return a;
}

// Per ray, the largest distance of a cell on it whose total solids fraction
// exceeds the ray's threshold (-1e300 where none does).
struct RayOuterFront {
  FieldView W;
  BlockGeometry geom;
  VariableLayout vars;
  BlastRay rays[kMaxBlastRays];
  double above[kMaxBlastRays];
  int value_count;  // number of rays

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, double* v) const {
    const double a = total_solids_fraction(W, vars, b, k, j, i);
    for (int r = 0; r < value_count; ++r) {
      const double s = distance_along_ray(rays[r], geom, vars.dim, b, j, i);
      if (s >= 0 && a > above[r] && s > v[r]) v[r] = s;
    }
  }
  KOKKOS_INLINE_FUNCTION void init(double* v) const {
    for (int r = 0; r < value_count; ++r) v[r] = -1e300;
  }
  KOKKOS_INLINE_FUNCTION void join(double* dst, const double* src) const {
    for (int r = 0; r < value_count; ++r)
      if (src[r] > dst[r]) dst[r] = src[r];
  }
};

// Per ray, the largest distance below the ray's limit of a cell on it whose
// total solids fraction is at most the threshold: the inner edge of the
// compacted shell that ends at the limit (-1e300 where none).
struct RayInnerEdge {
  FieldView W;
  BlockGeometry geom;
  VariableLayout vars;
  BlastRay rays[kMaxBlastRays];
  double limit[kMaxBlastRays];
  double at_most;
  int value_count;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, double* v) const {
    const double a = total_solids_fraction(W, vars, b, k, j, i);
    if (a > at_most) return;
    for (int r = 0; r < value_count; ++r) {
      const double s = distance_along_ray(rays[r], geom, vars.dim, b, j, i);
      if (s >= 0 && s < limit[r] && s > v[r]) v[r] = s;
    }
  }
  KOKKOS_INLINE_FUNCTION void init(double* v) const {
    for (int r = 0; r < value_count; ++r) v[r] = -1e300;
  }
  KOKKOS_INLINE_FUNCTION void join(double* dst, const double* src) const {
    for (int r = 0; r < value_count; ++r)
      if (src[r] > dst[r]) dst[r] = src[r];
  }
};

}  // namespace grainshock
