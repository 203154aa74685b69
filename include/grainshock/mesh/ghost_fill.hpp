#pragma once
// Fills ghost cells of every block from the blocks around it or from the
// physical boundary condition, across refinement levels. A ghost cell is
// placed in the index space of its own level (periodic wrap, zero-gradient
// clamp, mirror at a wall); the block that holds that place gives its value:
//   same level  a copy of one cell;
//   finer       the volume-weighted mean of the 2^dim cells it covers
//               (restriction: what the coarse side sees of the fine side);
//   coarser     the coarse cell plus a minmod-limited slope times the
//               offset of the ghost's volume centroid (prolongation).
// Two passes: same-level, finer and boundary ghosts first, then the
// prolonged ones, whose slopes read coarse cells that the first pass filled
// (2:1 balance keeps every such stencil within blocks of the coarse level
// or one finer; mesh/mesh.hpp). Each pass reads only cells no pass writes
// at the same time, so the fill needs no ordering between blocks.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/boundary.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/mesh/prolongation.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

// What the state layer tells the mesh about its components: the sign each
// takes when mirrored at a wall normal to d (-1 for normal momentum), and the
// fixed values at each inflow face (face = 2*d + side).
struct GhostComponentRules {
  Kokkos::View<double* [3]> mirror_sign;  // (component, d)
  Kokkos::View<double* [6]> inflow;       // (component, face)
};

// Every state admissible: the mesh's own default where no physics says more.
struct AnyState {
  KOKKOS_INLINE_FUNCTION bool operator()(const FieldView&, int, int, int, int) const { return true; }
};

// ADMISSIBLE: bool operator()(const FieldView&, int b, int k, int j, int i),
// the physics' check of a prolonged ghost state; where it fails, the ghost
// takes the coarse cell's state (the slopes are dropped).
template <class Admissible = AnyState>
struct FillGhostCells {
  FieldView U;
  BlockGrid grid;
  BoundarySet bc;
  GhostComponentRules rules;
  BlockGeometry geom;
  BlockNeighbors nbr;
  int ncomp;
  bool prolong_pass;  // false: same level, finer, boundaries; true: coarser
  Admissible admissible;

  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const int local[3] = {i, j, k};
    bool is_ghost = false;
    for (int d = 0; d < grid.dim; ++d)
      if (local[d] < grid.ng || local[d] >= grid.ng + grid.cells[d]) is_ghost = true;
    if (!is_ghost) return;

    const int level = geom.level(b);
    long long g[3];  // place on this block's level after the boundary map
    int off[3] = {0, 0, 0};
    bool mirrored[3] = {false, false, false};
    int inflow_face = -1;
    for (int d = 0; d < 3; ++d) {
      if (d >= grid.dim) {
        g[d] = 0;
        continue;
      }
      const long long n = static_cast<long long>(grid.total_cells(d)) << level;
      long long gd = geom.lx(b, d) * grid.cells[d] + local[d] - grid.ng;
      off[d] = local[d] < grid.ng ? -1 : local[d] >= grid.ng + grid.cells[d] ? 1 : 0;
      if (gd < 0 || gd >= n) {
        const int side = gd < 0 ? 0 : 1;
        switch (bc.kind[d][side]) {
          case BoundaryKind::Periodic: gd += side ? -n : n; break;
          case BoundaryKind::Outflow:
          case BoundaryKind::NonReflecting:
            gd = side ? n - 1 : 0;
            off[d] = 0;
            break;
          case BoundaryKind::Reflecting:
            gd = side ? 2 * n - 1 - gd : -1 - gd;
            mirrored[d] = true;
            off[d] = 0;
            break;
          case BoundaryKind::Inflow:
            inflow_face = 2 * d + side;
            gd = side ? n - 1 : 0;
            off[d] = 0;
            break;
        }
      }
      g[d] = gd;
    }
    const int o = offset_index(off[0], off[1], off[2]);
    const int kind = nbr.kind(b, o);
    if (prolong_pass != (kind == kCoarser && inflow_face < 0)) return;
    if (inflow_face >= 0) {
      for (int c = 0; c < ncomp; ++c) U(b, c, k, j, i) = rules.inflow(c, inflow_face);
      return;
    }
    if (kind == kSameLevel) {
      const int s = nbr.slot(b, o, 0);
      int src[3];
      for (int d = 0; d < 3; ++d) src[d] = d < grid.dim ? static_cast<int>(g[d] - geom.lx(s, d) * grid.cells[d]) + grid.ng : 0;
      for (int c = 0; c < ncomp; ++c) store(b, c, k, j, i, U(s, c, src[2], src[1], src[0]), mirrored);
    } else if (kind == kFiner) {
      restrict_from(b, k, j, i, o, g, mirrored);
    } else if (kind == kCoarser) {
      prolong_from(b, k, j, i, o, g, mirrored);
    }
  }

  KOKKOS_INLINE_FUNCTION void store(int b, int c, int k, int j, int i, double v, const bool mirrored[3]) const {
    for (int d = 0; d < grid.dim; ++d)
      if (mirrored[d]) v *= rules.mirror_sign(c, d);
    U(b, c, k, j, i) = v;
  }

  KOKKOS_INLINE_FUNCTION void restrict_from(int b, int k, int j, int i, int o, const long long g[3],
                                            const bool mirrored[3]) const {
    int child = 0, base[3] = {0, 0, 0};
    for (int d = 0; d < grid.dim; ++d) child |= static_cast<int>(((2 * g[d]) / grid.cells[d]) & 1) << d;
    const int s = nbr.slot(b, o, child);
    for (int d = 0; d < grid.dim; ++d) base[d] = static_cast<int>(2 * g[d] - geom.lx(s, d) * grid.cells[d]) + grid.ng;
    const int ns[3] = {2, grid.dim > 1 ? 2 : 1, grid.dim > 2 ? 2 : 1};
    for (int c = 0; c < ncomp; ++c) {
      double sum = 0, weight = 0;
      for (int sk = 0; sk < ns[2]; ++sk)
        for (int sj = 0; sj < ns[1]; ++sj)
          for (int si = 0; si < ns[0]; ++si) {
            const double w = geom.radial_volume(s, base[0] + si);
            sum += w * U(s, c, base[2] + sk, base[1] + sj, base[0] + si);
            weight += w;
          }
      store(b, c, k, j, i, sum / weight, mirrored);
    }
  }

  KOKKOS_INLINE_FUNCTION void prolong_from(int b, int k, int j, int i, int o, const long long g[3],
                                           const bool mirrored[3]) const {
    const int s = nbr.slot(b, o, 0);
    int ic[3] = {0, 0, 0};
    for (int d = 0; d < grid.dim; ++d) ic[d] = static_cast<int>((g[d] >> 1) - geom.lx(s, d) * grid.cells[d]) + grid.ng;
    // Centroids along x in metres (exact for data linear in the centroid
    // coordinate of any geometry); y, z in coarse cell units.
    const double dxc = geom.spacing(s, 0);
    const double xc0 = grid.lower[0] + static_cast<double>(g[0] >> 1) * dxc;
    const double xm = radial_centroid(geom.kind, xc0 - dxc, xc0), xc = radial_centroid(geom.kind, xc0, xc0 + dxc),
                 xp = radial_centroid(geom.kind, xc0 + dxc, xc0 + 2 * dxc);
    const double xf0 = xc0 + (g[0] & 1) * 0.5 * dxc;
    const double xf = radial_centroid(geom.kind, xf0, xf0 + 0.5 * dxc);
    // Spacing of the slopes and the ghost's offset from the coarse centroid
    // along each direction (x in metres, y and z in coarse cells).
    const double hm[3] = {xc - xm, 1.0, 1.0}, hp[3] = {xp - xc, 1.0, 1.0};
    double offset[3] = {xf - xc, 0, 0}, theta[3] = {0, 0, 0};
    for (int d = 1; d < grid.dim; ++d) offset[d] = (g[d] & 1) ? 0.25 : -0.25;
    // One limiter factor per direction for all components (mesh/prolongation.hpp).
    for (int d = 0; d < grid.dim; ++d) {
      const int e[3] = {d == 0, d == 1, d == 2};
      theta[d] = 1.0;
      for (int c = 0; c < ncomp; ++c) {
        const double u0 = U(s, c, ic[2], ic[1], ic[0]);
        const double um = U(s, c, ic[2] - e[2], ic[1] - e[1], ic[0] - e[0]);
        const double up = U(s, c, ic[2] + e[2], ic[1] + e[1], ic[0] + e[0]);
        const double f = slope_limit_factor((u0 - um) / hm[d], (up - u0) / hp[d]);
        theta[d] = f < theta[d] ? f : theta[d];
      }
    }
    for (int c = 0; c < ncomp; ++c) {
      const double u0 = U(s, c, ic[2], ic[1], ic[0]);
      double u = u0;
      for (int d = 0; d < grid.dim; ++d) {
        const int e[3] = {d == 0, d == 1, d == 2};
        const double um = U(s, c, ic[2] - e[2], ic[1] - e[1], ic[0] - e[0]);
        const double up = U(s, c, ic[2] + e[2], ic[1] + e[1], ic[0] + e[0]);
        u += theta[d] * 0.5 * ((u0 - um) / hm[d] + (up - u0) / hp[d]) * offset[d];
      }
      store(b, c, k, j, i, u, mirrored);
    }
    if (admissible(U, b, k, j, i)) return;
    for (int c = 0; c < ncomp; ++c) store(b, c, k, j, i, U(s, c, ic[2], ic[1], ic[0]), mirrored);
  }
};

// Fills every ghost cell of this rank's blocks of U on `mesh` (both passes),
// first bringing the halo copies of other ranks' blocks up to date
// (mesh/block_exchange.hpp): their interiors before the first pass, the
// coarse ones' ghosts after it. While the interiors are in flight it calls
// `while_in_flight(ExchangeInFlight&)`, which may read this rank's own
// blocks of U but neither write U nor read its ghosts or halo copies.
template <class Admissible, class WhileInFlight>
void fill_ghosts(const FieldView& U, const Mesh& mesh, const GhostComponentRules& rules, const Admissible& admissible,
                 const WhileInFlight& while_in_flight) {
  const BlockGrid& g = mesh.grid();
  ExchangeInFlight interiors = start_exchange(mesh.exchange().interiors, U, U, kTagInteriors);
  while_in_flight(interiors);
  interiors.finish();
  FillGhostCells<Admissible> fill{U, g, mesh.boundary(), rules, mesh.geometry(), mesh.neighbors(),
                                  static_cast<int>(U.extent(1)), false, admissible};
  CellRange slabs[6];
  const int nslabs = ghost_slabs(g, slabs);
  for (int s = 0; s < nslabs; ++s) Kokkos::parallel_for("mesh::fill_ghost_cells", cell_policy(slabs[s]), fill);
  if (!mesh.multilevel()) return;
  exchange(mesh.exchange().coarse_blocks, U, kTagCoarseBlocks);
  fill.prolong_pass = true;
  for (int s = 0; s < nslabs; ++s) Kokkos::parallel_for("mesh::prolong_ghost_cells", cell_policy(slabs[s]), fill);
}

template <class Admissible>
void fill_ghosts(const FieldView& U, const Mesh& mesh, const GhostComponentRules& rules, const Admissible& admissible) {
  fill_ghosts(U, mesh, rules, admissible, [](ExchangeInFlight&) {});
}

void fill_ghosts(const FieldView& U, const Mesh& mesh, const GhostComponentRules& rules);

}  // namespace grainshock
