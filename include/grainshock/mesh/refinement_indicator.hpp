#pragma once
// Per block, how strongly a field asks for resolution: the largest cell
// indicator over the block's interior, and over the cells within `buffer`
// cells of each of its faces, edges and corners (what a neighbour across
// there sees of it, so a feature about to cross into the neighbour refines
// the neighbour too). Indicators of a field q (a sum of components of a
// cell field, e.g. every bin's alpha):
//   loehner   Loehner's normalised second difference (Loehner 1987, as in
//             FLASH and Athena++), max over directions, in [0, 1]:
//             |q+ - 2q + q-| / (|q+ - q| + |q - q-| + eps (|q+| + 2|q| + |q-|)), eps = 0.01;
//   gradient  the largest change per cell, max over directions |q+ - q-| / 2;
//   value     q itself.
// Reads the cell and its face neighbours (ghosts filled). Knows nothing of
// what the components hold.
// What a boundary condition puts in the ghosts is not the solution: a
// wall's mirror makes any gradient normal to it a kink to Loehner's
// estimator, and a fixed inflow state differs from the cells next to it by
// whatever the flow has done there since (a shocked layer's channel kept
// its inflow column on the finest level for that alone). In a cell next to
// the domain's edge (no neighbour block across, i.e. not periodic) the
// direction across that edge is left out; the next cell inward still sees
// the edge cell.
#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

enum class IndicatorMethod : int { Loehner = 0, Gradient = 1, Value = 2 };

constexpr int kMaxIndicatorComponents = 16;
constexpr double kLoehnerFilter = 0.01;

struct BlockIndicator {
  FieldView Q;
  BlockGrid grid;
  IndicatorMethod method = IndicatorMethod::Loehner;
  int comps[kMaxIndicatorComponents] = {0};
  int ncomps = 1;
  int buffer = 1;
  Kokkos::View<const int* [27]> neighbor_kind;  // Mesh::neighbors().kind
  Kokkos::View<double* [27]> out;  // (block, offset_index); 13: the whole interior

  KOKKOS_INLINE_FUNCTION double q(int b, int k, int j, int i) const {
    double s = 0;
    for (int n = 0; n < ncomps; ++n) s += Q(b, comps[n], k, j, i);
    return s;
  }

  // at_edge[d]: the cell touches the domain's edge across direction d.
  KOKKOS_INLINE_FUNCTION double cell_indicator(int b, int k, int j, int i, const bool at_edge[3]) const {
    const double q0 = q(b, k, j, i);
    if (method == IndicatorMethod::Value) return q0;
    double e = 0;
    for (int d = 0; d < grid.dim; ++d) {
      if (at_edge[d]) continue;
      const int di = d == 0, dj = d == 1, dk = d == 2;
      const double qm = q(b, k - dk, j - dj, i - di), qp = q(b, k + dk, j + dj, i + di);
      double v;
      if (method == IndicatorMethod::Gradient) {
        v = 0.5 * std::fabs(qp - qm);
      } else {
        const double den = std::fabs(qp - q0) + std::fabs(q0 - qm) +
                           kLoehnerFilter * (std::fabs(qp) + 2.0 * std::fabs(q0) + std::fabs(qm));
        v = den > 0.0 ? std::fabs(qp - 2.0 * q0 + qm) / den : 0.0;
      }
      e = v > e ? v : e;
    }
    return e;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int b) const {
    for (int o = 0; o < 27; ++o) out(b, o) = -1e300;
    const int n[3] = {grid.cells[0], grid.cells[1], grid.cells[2]};
    const int g[3] = {grid.ghosts(0), grid.ghosts(1), grid.ghosts(2)};
    bool edge_low[3], edge_high[3];
    for (int d = 0; d < 3; ++d) {
      const int lo[3] = {-(d == 0), -(d == 1), -(d == 2)};
      edge_low[d] = d < grid.dim && neighbor_kind(b, offset_index(lo[0], lo[1], lo[2])) == kNoNeighbor;
      edge_high[d] = d < grid.dim && neighbor_kind(b, offset_index(-lo[0], -lo[1], -lo[2])) == kNoNeighbor;
    }
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const int idx[3] = {i, j, k};
          bool at_edge[3];
          for (int d = 0; d < 3; ++d)
            at_edge[d] = (edge_low[d] && idx[d] == 0) || (edge_high[d] && idx[d] == n[d] - 1);
          const double e = cell_indicator(b, k + g[2], j + g[1], i + g[0], at_edge);
          bool low[3], high[3];
          for (int d = 0; d < 3; ++d) {
            low[d] = d < grid.dim && idx[d] < buffer;
            high[d] = d < grid.dim && idx[d] >= n[d] - buffer;
          }
          for (int oz = -1; oz <= 1; ++oz)
            for (int oy = -1; oy <= 1; ++oy)
              for (int ox = -1; ox <= 1; ++ox) {
                const int o3[3] = {ox, oy, oz};
                bool near = true;
                for (int d = 0; d < 3; ++d) near = near && (o3[d] == 0 || (o3[d] < 0 ? low[d] : high[d]));
                if (!near) continue;
                const int o = offset_index(ox, oy, oz);
                if (e > out(b, o)) out(b, o) = e;
              }
        }
  }
};

}  // namespace grainshock
