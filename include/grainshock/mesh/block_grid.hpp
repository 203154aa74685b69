#pragma once
// The domain split into equal blocks on one level. Blocks are numbered
// lexicographically (x fastest); each holds `nx x ny x nz` interior cells with
// `ng` ghost layers in every active dimension. A trivially copyable value, so
// kernels capture it by value. Knows nothing of what the cells hold.
#include <Kokkos_Core.hpp>

namespace grainshock {

// Coordinate system of the mesh (mesh/geometry.hpp). Curvilinear kinds take
// x as the radius: 1D cylindrical and spherical, 2D axisymmetric r-z.
enum class GeometryKind : int { Cartesian = 0, Cylindrical = 1, Spherical = 2, Axisymmetric = 3 };

struct BlockGrid {
  int dim = 1;
  GeometryKind geometry = GeometryKind::Cartesian;
  int ng = 2;                      // ghost layers in active dimensions
  int cells[3] = {1, 1, 1};        // interior cells per block
  int blocks[3] = {1, 1, 1};       // blocks per dimension
  double lower[3] = {0, 0, 0};     // domain corner
  double upper[3] = {1, 1, 1};
  double dx[3] = {1, 1, 1};        // cell size (uniform on one level)

  KOKKOS_INLINE_FUNCTION int ghosts(int d) const { return d < dim ? ng : 0; }
  // Extent of a block including ghosts.
  KOKKOS_INLINE_FUNCTION int extent(int d) const { return cells[d] + 2 * ghosts(d); }
  KOKKOS_INLINE_FUNCTION int num_blocks() const { return blocks[0] * blocks[1] * blocks[2]; }
  KOKKOS_INLINE_FUNCTION int total_cells(int d) const { return cells[d] * blocks[d]; }

  KOKKOS_INLINE_FUNCTION void block_coords(int b, int bc[3]) const {
    bc[0] = b % blocks[0];
    bc[1] = (b / blocks[0]) % blocks[1];
    bc[2] = b / (blocks[0] * blocks[1]);
  }
  KOKKOS_INLINE_FUNCTION int block_index(const int bc[3]) const {
    return bc[0] + blocks[0] * (bc[1] + blocks[1] * bc[2]);
  }
  // Global index of local (with-ghost) cell `l` of block coordinate `bc` along d.
  KOKKOS_INLINE_FUNCTION int global_index(int d, int bc_d, int l) const {
    return bc_d * cells[d] + l - ghosts(d);
  }
  // Cell-centre coordinate of local (with-ghost) index `l` along d.
  KOKKOS_INLINE_FUNCTION double center(int d, int bc_d, int l) const {
    return lower[d] + (global_index(d, bc_d, l) + 0.5) * dx[d];
  }
  long long interior_cells() const {
    long long n = 1;
    for (int d = 0; d < 3; ++d) n *= static_cast<long long>(cells[d]) * blocks[d];
    return n;
  }
};

}  // namespace grainshock
