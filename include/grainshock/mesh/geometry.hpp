#pragma once
// Cell volumes and face areas in planar and curvilinear coordinates.
//
// The radial coordinate is always the first one (x = r): 1D cylindrical and
// 1D spherical (x = r), and 2D axisymmetric r-z (x = r, y = z). Only faces
// normal to r change area with position, so a block's geometry is a pair of
// arrays along i: the area of each r-face and the volume of each cell's
// radial shell. Volumes and areas include the full angle (2 pi or 4 pi), so
// volume sums are physical volumes: kg and J in spherical and r-z, per metre
// of length in 1D cylindrical. Faces normal to z in r-z have area equal to
// the shell volume per unit length, so their divergence keeps its planar
// form dF/dz.
//
// Each block gets its own arrays, built from its own corner and spacing, so
// blocks of different sizes (refinement levels) carry theirs.
#include <Kokkos_Core.hpp>
#include <vector>

#include "grainshock/mesh/block_grid.hpp"

namespace grainshock {

constexpr double kPi = 3.14159265358979323846;

// Power of r in the area of a face normal to r (A ~ r^p).
KOKKOS_INLINE_FUNCTION int radial_power(GeometryKind g) {
  return g == GeometryKind::Spherical ? 2 : g == GeometryKind::Cartesian ? 0 : 1;
}

KOKKOS_INLINE_FUNCTION bool is_curvilinear(GeometryKind g) { return g != GeometryKind::Cartesian; }

// Area of the face normal to r at radius r (full angle; per unit length of z
// in r-z and 1D cylindrical; 1 in Cartesian, per unit transverse area).
KOKKOS_INLINE_FUNCTION double radial_face_area(GeometryKind g, double r) {
  switch (g) {
    case GeometryKind::Cartesian: return 1.0;
    case GeometryKind::Spherical: return 4.0 * kPi * r * r;
    default: return 2.0 * kPi * r;
  }
}

// Volume between radii r0 < r1 (full angle, same units as the area), in the
// factored forms that keep thin shells far from the axis accurate.
KOKKOS_INLINE_FUNCTION double radial_shell_volume(GeometryKind g, double r0, double r1) {
  const double dr = r1 - r0;
  switch (g) {
    case GeometryKind::Cartesian: return dr;
    case GeometryKind::Spherical: return (4.0 * kPi / 3.0) * dr * (r1 * r1 + r1 * r0 + r0 * r0);
    default: return kPi * dr * (r1 + r0);
  }
}

// Volume centroid along r of the shell [r0, r1] (r0 < r1): the r at which a
// field linear in r takes its shell mean. A shell below the axis (r1 <= 0, a
// ghost mirroring one above) has the mirrored centroid.
KOKKOS_INLINE_FUNCTION double radial_centroid(GeometryKind g, double r0, double r1) {
  if (r1 <= 0.0) return -radial_centroid(g, -r1, -r0);
  switch (g) {
    case GeometryKind::Cartesian: return 0.5 * (r0 + r1);
    case GeometryKind::Spherical:
      return 0.75 * (r0 + r1) * (r0 * r0 + r1 * r1) / (r0 * r0 + r0 * r1 + r1 * r1);
    default: return (2.0 / 3.0) * (r0 * r0 + r0 * r1 + r1 * r1) / (r0 + r1);
  }
}

// Radial volume of the cell [ra, ra + dr] (cells across the axis, r < 0,
// mirror the cells they copy, so it stays positive).
inline double radial_cell_volume(GeometryKind g, double ra, double dr) {
  const double rb = ra + dr;
  const double a = ra < 0 ? -ra : ra, b = rb < 0 ? -rb : rb;
  return radial_shell_volume(g, a < b ? a : b, a < b ? b : a);
}

// The deck's and the output's name of each geometry, indexed by GeometryKind.
inline const char* geometry_name(GeometryKind g) {
  static const char* const names[4] = {"cartesian", "cylindrical", "spherical", "axisymmetric"};
  return names[static_cast<int>(g)];
}

// How many dimensions a cell volume spans: the mesh's own in Cartesian, 3
// in spherical and r-z (full-angle volumes), 2 in 1D cylindrical (per unit
// length). Totals over the mesh are per unit length or area of the rest.
inline int measured_dimensions(const BlockGrid& g) {
  switch (g.geometry) {
    case GeometryKind::Cartesian: return g.dim;
    case GeometryKind::Cylindrical: return 2;
    default: return 3;
  }
}

// Where a block sits and how big its cells are (host side: output, setup,
// diagnostics); the device side is in BlockGeometry.
struct BlockBox {
  int level = 0;
  long long lx[3] = {0, 0, 0};   // logical coordinates on its level (mesh/block_tree.hpp)
  double lower[3] = {0, 0, 0};   // lower corner [m] (the domain's in inactive dimensions)
  double dx[3] = {1, 1, 1};      // cell size [m] (the domain extent in inactive dimensions)

  // Centre along d of local (with-ghost) cell l.
  double center(int d, int l, int ghosts) const { return lower[d] + (l - ghosts + 0.5) * dx[d]; }
  double upper(int d, int cells) const { return lower[d] + cells * dx[d]; }
};

// Per block, on the device: its corner, cell size and logical place, and
// along i (ghosts included): the area of the lower r-face of local cell i (i
// = 0..extent, the last one the upper face of the last cell), 1 / the radial
// volume of cell i, and the geometric source factor (A(i+1) - A(i)) / V(i):
// the hoop term a pressure p carried in an r-flux needs, p dA/dV, so that a
// uniform pressure exerts no net radial force.
struct BlockGeometry {
  GeometryKind kind = GeometryKind::Cartesian;
  int ghosts[3] = {0, 0, 0};
  Kokkos::View<double* [3]> lower;           // (block, d) lower corner
  Kokkos::View<double* [3]> spacing;         // (block, d) cell size
  Kokkos::View<double*> transverse_volume;   // (block) product of the spacings of the other active dimensions
  Kokkos::View<int*> level;                  // (block)
  Kokkos::View<long long* [3]> lx;           // (block, d) logical coordinates on its level
  Kokkos::View<double**> r_face_area;        // (block, i)
  Kokkos::View<double**> inv_radial_volume;  // (block, i)
  Kokkos::View<double**> radial_volume;      // (block, i)
  Kokkos::View<double**> hoop_factor;        // (block, i)

  KOKKOS_INLINE_FUNCTION double dx(int b, int d) const { return spacing(b, d); }
  // Centre along d of local (with-ghost) cell l of block b.
  KOKKOS_INLINE_FUNCTION double center(int b, int d, int l) const {
    return lower(b, d) + (l - ghosts[d] + 0.5) * spacing(b, d);
  }
  KOKKOS_INLINE_FUNCTION double cell_volume(int b, int i) const { return radial_volume(b, i) * transverse_volume(b); }
  // Divergence along r of a face quantity q (face i = lower face of cell i).
  template <class FaceValue>
  KOKKOS_INLINE_FUNCTION double r_divergence(int b, int i, const FaceValue& q_lower, const FaceValue& q_upper) const {
    return (r_face_area(b, i + 1) * q_upper - r_face_area(b, i) * q_lower) * inv_radial_volume(b, i);
  }
};

// The boxes of the root blocks of a grid (level 0, lexicographic, x fastest).
std::vector<BlockBox> root_boxes(const BlockGrid& grid);
// The geometry of every block of `boxes` (one box per block slot).
BlockGeometry make_block_geometry(const BlockGrid& grid, const std::vector<BlockBox>& boxes);
// The same for the root grid's blocks.
inline BlockGeometry make_block_geometry(const BlockGrid& grid) { return make_block_geometry(grid, root_boxes(grid)); }

}  // namespace grainshock
