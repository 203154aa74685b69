#pragma once
// Moving block data between AMR levels (mesh layer: it knows components,
// not what they hold):
//   RestrictToParent   the volume-weighted mean of each 2^dim set of fine
//                      cells into the coarse cell they fill (conservative);
//   ProlongateToChild  a fine block from its parent: coarse value plus a
//                      minmod-limited slope times the offset of each fine
//                      cell's volume centroid (exact for data linear in the
//                      centroid coordinate, conservative, no new extrema);
//   KeepAdmissible     per coarse cell, where any of its fine cells fails a
//                      physics-supplied check, all of them take the coarse
//                      value (still conservative; the physics says what
//                      admissible means, e.g. bin alpha in [0, alpha_max)).
// A pair names a coarse block slot, a fine block slot, which child the fine
// block is (0/1 per dimension) and the coarse block's radial extent (for
// curvilinear volumes). The coarse block's ghosts must be filled before a
// prolongation (the slopes read its neighbours).
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/geometry.hpp"

namespace grainshock {

using LevelField = Kokkos::View<double*****, Kokkos::LayoutRight>;

struct ChildPair {
  int coarse = 0, fine = 0;
  int child[3] = {0, 0, 0};
  double r_lower = 0, dr = 1;  // coarse block: lower x face and cell size along x
};

// Index arithmetic shared by the transfer kernels; cells/ghosts per block
// are the same on every level.
struct LevelTransfer {
  int dim = 1, ncomp = 1;
  int cells[3] = {1, 1, 1}, ghosts[3] = {0, 0, 0};
  GeometryKind geometry = GeometryKind::Cartesian;

  static LevelTransfer of(const BlockGrid& g, int ncomp) {
    LevelTransfer t;
    t.dim = g.dim;
    t.ncomp = ncomp;
    t.geometry = g.geometry;
    for (int d = 0; d < 3; ++d) t.cells[d] = g.cells[d], t.ghosts[d] = g.ghosts(d);
    return t;
  }
  // Iteration space: (pair, K, J, I) over the coarse cells a child covers.
  Kokkos::MDRangePolicy<Kokkos::Rank<4>> policy(int npairs) const {
    const int h[3] = {dim > 0 ? cells[0] / 2 : 1, dim > 1 ? cells[1] / 2 : 1, dim > 2 ? cells[2] / 2 : 1};
    return Kokkos::MDRangePolicy<Kokkos::Rank<4>>({0, 0, 0, 0}, {npairs, h[2], h[1], h[0]});
  }
  // Coarse local index (ghosts included) of coarse cell I of `child` along d.
  KOKKOS_INLINE_FUNCTION int coarse_index(int d, int child, int I) const {
    return d < dim ? ghosts[d] + child * cells[d] / 2 + I : 0;
  }
  // Fine local index of sub-cell s of coarse cell I along d.
  KOKKOS_INLINE_FUNCTION int fine_index(int d, int I, int s) const { return d < dim ? ghosts[d] + 2 * I + s : 0; }
  // Radial interval of coarse local cell ic, or of its half s (s = -1: whole).
  KOKKOS_INLINE_FUNCTION void radial_extent(const ChildPair& p, int ic, int s, double& a, double& b) const {
    a = p.r_lower + (ic - ghosts[0]) * p.dr;
    b = a + p.dr;
    if (s == 0) b = a + 0.5 * p.dr;
    if (s == 1) a = a + 0.5 * p.dr;
  }
  // Weight of fine sub-cell s along x in its parent (volume share).
  KOKKOS_INLINE_FUNCTION double radial_weight(const ChildPair& p, int ic, int s) const {
    double a, b;
    radial_extent(p, ic, s, a, b);
    return radial_shell_volume(geometry, a, b);
  }
  // Centroid offset (in coarse units of its own slope) of half s of cell ic.
  KOKKOS_INLINE_FUNCTION double centroid(const ChildPair& p, int ic, int s) const {
    double a, b;
    radial_extent(p, ic, s, a, b);
    return radial_centroid(geometry, a, b);
  }
};

KOKKOS_INLINE_FUNCTION double minmod_slope(double minus, double plus) {
  if (minus * plus <= 0.0) return 0.0;
  return minus > 0.0 ? (minus < plus ? minus : plus) : (minus > plus ? minus : plus);
}

// How much of the central slope (minus + plus)/2 of one component minmod
// keeps, in [0, 1]. Prolongation limits every component of a cell by the
// smallest factor among them, so any linear relation the coarse cells' data
// obey (a volume-fraction sum, a uniform pressure in a mixture whose energy
// is linear in the fractions) holds in the fine cells too; limiting each
// component on its own breaks those relations at a jump.
KOKKOS_INLINE_FUNCTION double slope_limit_factor(double minus, double plus) {
  if (minus * plus <= 0.0) return minus == 0.0 && plus == 0.0 ? 1.0 : 0.0;
  return minmod_slope(minus, plus) / (0.5 * (minus + plus));
}

struct RestrictToParent {
  LevelField fine, coarse;
  Kokkos::View<const ChildPair*> pairs;
  LevelTransfer t;

  KOKKOS_INLINE_FUNCTION void operator()(const int n, const int K, const int J, const int I) const {
    const ChildPair p = pairs(n);
    const int ic = t.coarse_index(0, p.child[0], I), jc = t.coarse_index(1, p.child[1], J),
              kc = t.coarse_index(2, p.child[2], K);
    const int ns[3] = {t.dim > 0 ? 2 : 1, t.dim > 1 ? 2 : 1, t.dim > 2 ? 2 : 1};
    for (int c = 0; c < t.ncomp; ++c) {
      double sum = 0, weight = 0;
      for (int sk = 0; sk < ns[2]; ++sk)
        for (int sj = 0; sj < ns[1]; ++sj)
          for (int si = 0; si < ns[0]; ++si) {
            const double w = t.radial_weight(p, ic, si);
            sum += w * fine(p.fine, c, t.fine_index(2, K, sk), t.fine_index(1, J, sj), t.fine_index(0, I, si));
            weight += w;
          }
      coarse(p.coarse, c, kc, jc, ic) = sum / weight;
    }
  }
};

struct ProlongateToChild {
  LevelField coarse, fine;
  Kokkos::View<const ChildPair*> pairs;
  LevelTransfer t;

  // The smallest limiter factor over all components along d at coarse cell ic.
  KOKKOS_INLINE_FUNCTION double common_limit_factor(int b, const int ic[3], int d, double hm, double hp) const {
    const int o[3] = {d == 0, d == 1, d == 2};
    double theta = 1.0;
    for (int c = 0; c < t.ncomp; ++c) {
      const double u0 = coarse(b, c, ic[2], ic[1], ic[0]);
      const double um = coarse(b, c, ic[2] - o[2], ic[1] - o[1], ic[0] - o[0]);
      const double up = coarse(b, c, ic[2] + o[2], ic[1] + o[1], ic[0] + o[0]);
      const double f = slope_limit_factor((u0 - um) / hm, (up - u0) / hp);
      theta = f < theta ? f : theta;
    }
    return theta;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int n, const int K, const int J, const int I) const {
    const ChildPair p = pairs(n);
    const int ic[3] = {t.coarse_index(0, p.child[0], I), t.coarse_index(1, p.child[1], J),
                       t.coarse_index(2, p.child[2], K)};
    const int ns[3] = {t.dim > 0 ? 2 : 1, t.dim > 1 ? 2 : 1, t.dim > 2 ? 2 : 1};
    // Centroid positions along x (curvilinear) in metres; other directions
    // in coarse cell units (uniform: offsets -1/4, +1/4).
    const double xc = t.centroid(p, ic[0], -1), xm = t.centroid(p, ic[0] - 1, -1), xp = t.centroid(p, ic[0] + 1, -1);
    const double h_minus[3] = {xc - xm, 1.0, 1.0}, h_plus[3] = {xp - xc, 1.0, 1.0};
    double theta[3] = {0, 0, 0};
    for (int d = 0; d < t.dim; ++d) theta[d] = common_limit_factor(p.coarse, ic, d, h_minus[d], h_plus[d]);
    for (int c = 0; c < t.ncomp; ++c) {
      const double u0 = coarse(p.coarse, c, ic[2], ic[1], ic[0]);
      double slope[3] = {0, 0, 0};
      for (int d = 0; d < t.dim; ++d) {
        const int o[3] = {d == 0, d == 1, d == 2};
        const double um = coarse(p.coarse, c, ic[2] - o[2], ic[1] - o[1], ic[0] - o[0]);
        const double up = coarse(p.coarse, c, ic[2] + o[2], ic[1] + o[1], ic[0] + o[0]);
        slope[d] = theta[d] * 0.5 * ((u0 - um) / h_minus[d] + (up - u0) / h_plus[d]);
      }
      for (int sk = 0; sk < ns[2]; ++sk)
        for (int sj = 0; sj < ns[1]; ++sj)
          for (int si = 0; si < ns[0]; ++si) {
            double u = u0 + slope[0] * (t.centroid(p, ic[0], si) - xc);
            if (t.dim > 1) u += slope[1] * (sj ? 0.25 : -0.25);
            if (t.dim > 2) u += slope[2] * (sk ? 0.25 : -0.25);
            fine(p.fine, c, t.fine_index(2, K, sk), t.fine_index(1, J, sj), t.fine_index(0, I, si)) = u;
          }
    }
  }
};

// ADMISSIBLE: bool operator()(const LevelField&, int b, int k, int j, int i).
template <class Admissible>
struct KeepAdmissible {
  LevelField coarse, fine;
  Kokkos::View<const ChildPair*> pairs;
  LevelTransfer t;
  Admissible admissible;

  KOKKOS_INLINE_FUNCTION void operator()(const int n, const int K, const int J, const int I, long& replaced) const {
    const ChildPair p = pairs(n);
    const int ic = t.coarse_index(0, p.child[0], I), jc = t.coarse_index(1, p.child[1], J),
              kc = t.coarse_index(2, p.child[2], K);
    const int ns[3] = {t.dim > 0 ? 2 : 1, t.dim > 1 ? 2 : 1, t.dim > 2 ? 2 : 1};
    bool ok = true;
    for (int sk = 0; sk < ns[2]; ++sk)
      for (int sj = 0; sj < ns[1]; ++sj)
        for (int si = 0; si < ns[0]; ++si)
          ok = ok && admissible(fine, p.fine, t.fine_index(2, K, sk), t.fine_index(1, J, sj), t.fine_index(0, I, si));
    if (ok) return;
    ++replaced;
    for (int c = 0; c < t.ncomp; ++c)
      for (int sk = 0; sk < ns[2]; ++sk)
        for (int sj = 0; sj < ns[1]; ++sj)
          for (int si = 0; si < ns[0]; ++si)
            fine(p.fine, c, t.fine_index(2, K, sk), t.fine_index(1, J, sj), t.fine_index(0, I, si)) =
                coarse(p.coarse, c, kc, jc, ic);
  }
};

}  // namespace grainshock
