#pragma once
// The domain split into blocks of equal shape: each holds `nx x ny x nz`
// interior cells with `ng` ghost layers in every active dimension. A
// trivially copyable value, so kernels capture it by value. Knows nothing of
// what the cells hold.
#include <Kokkos_Core.hpp>

namespace grainshock {

// Coordinate system of the mesh (mesh/geometry.hpp). Curvilinear kinds take
// x as the radius: 1D cylindrical and spherical, 2D axisymmetric r-z.
enum class GeometryKind : int { Cartesian = 0, Cylindrical = 1, Spherical = 2, Axisymmetric = 3 };

// The shape every block shares and the root grid of level 0. Where each
// block sits (its level, corner and cell size) is the mesh's business
// (mesh/mesh.hpp, mesh/geometry.hpp): kernels read it per block from the
// geometry, never from here.
struct BlockGrid {
  int dim = 1;
  GeometryKind geometry = GeometryKind::Cartesian;
  int ng = 2;                      // ghost layers in active dimensions
  int cells[3] = {1, 1, 1};        // interior cells per block
  int blocks[3] = {1, 1, 1};       // root blocks per dimension (level 0)
  int nblocks = 1;                 // blocks this rank updates (on one rank: the mesh's leaves)
  int nhalo = 0;                   // after them, halo copies of other ranks' blocks (mesh/mesh.hpp)
  double lower[3] = {0, 0, 0};     // domain corner
  double upper[3] = {1, 1, 1};
  double dx[3] = {1, 1, 1};        // cell size on level 0 (the domain extent in inactive dimensions)

  KOKKOS_INLINE_FUNCTION int ghosts(int d) const { return d < dim ? ng : 0; }
  // Extent of a block including ghosts.
  KOKKOS_INLINE_FUNCTION int extent(int d) const { return cells[d] + 2 * ghosts(d); }
  KOKKOS_INLINE_FUNCTION int num_blocks() const { return nblocks; }
  // Block slots a field holds: own blocks and halo copies.
  KOKKOS_INLINE_FUNCTION int num_stored() const { return nblocks + nhalo; }
  // Cells along d of the whole domain on level 0.
  KOKKOS_INLINE_FUNCTION int total_cells(int d) const { return cells[d] * blocks[d]; }
  long long interior_cells() const {
    return static_cast<long long>(nblocks) * cells[0] * cells[1] * cells[2];
  }
};

}  // namespace grainshock
