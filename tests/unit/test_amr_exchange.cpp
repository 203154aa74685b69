// The exchange between blocks of different levels (mesh/mesh.hpp,
// mesh/ghost_fill.hpp, mesh/flux_correction.hpp) on synthetic data:
//  - every ghost cell inside the domain, filled by copy, restriction or
//    prolongation, equals a linear field at its own volume centroid (the
//    transfer operators are exact for linear data, in r-z along the
//    centroid coordinate);
//  - with face fluxes sampled from a smooth periodic field (so faces of
//    one level agree and coarse-fine faces do not), the flux divergence
//    sums to zero over a periodic multilevel mesh only after the coarse
//    faces take the fine fluxes;
//  - the neighbour table and the coarse-fine face list match the tree.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdio>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/flux_correction.hpp"
#include "grainshock/mesh/ghost_fill.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/numerics/flux_divergence.hpp"

namespace gs = grainshock;

namespace {

constexpr double kTwoPi = 6.283185307179586;

gs::BlockGrid square_grid(gs::GeometryKind kind, int cells, int blocks) {
  gs::BlockGrid g;
  g.dim = 2;
  g.geometry = kind;
  for (int d = 0; d < 2; ++d) {
    g.cells[d] = cells;
    g.blocks[d] = blocks;
    g.lower[d] = 0;
    g.upper[d] = 1;
    g.dx[d] = 1.0 / (cells * blocks);
  }
  g.nblocks = blocks * blocks;
  return g;
}

gs::BoundarySet all(gs::BoundaryKind k) {
  gs::BoundarySet bc;
  for (auto& d : bc.kind) d[0] = d[1] = k;
  return bc;
}

// Three levels: the root block at (1, 2) refined, then its child (1, 0)
// refined again; 2:1 balance refines the neighbours it needs.
gs::Mesh three_level_mesh(const gs::BlockGrid& g, const gs::BoundarySet& bc) {
  gs::Mesh mesh(g, bc, gs::Mesh::root_tree(g, bc, 2));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> flags(mesh.boxes().size(), 0);
    for (size_t b = 0; b < flags.size(); ++b) {
      const auto& box = mesh.boxes()[b];
      const double x = box.lower[0] + 0.5 * box.dx[0] * g.cells[0], y = box.lower[1] + 0.5 * box.dx[1] * g.cells[1];
      // Blocks whose centre lies in the target area of each pass.
      const bool target = pass == 0 ? (x > 0.25 && x < 0.5 && y > 0.5 && y < 0.75)
                                    : (box.level == 1 && x > 0.375 && x < 0.5 && y > 0.5 && y < 0.625);
      flags[b] = target ? 1 : 0;
    }
    mesh.adapt(flags);
  }
  return mesh;
}

gs::GhostComponentRules plain_rules(int ncomp) {
  gs::GhostComponentRules r{Kokkos::View<double* [3]>("sign", ncomp), Kokkos::View<double* [6]>("inflow", ncomp)};
  Kokkos::deep_copy(r.mirror_sign, 1.0);
  return r;
}

double centroid_x(gs::GeometryKind kind, const gs::BlockBox& box, int i, int ng) {
  const double r0 = box.lower[0] + (i - ng) * box.dx[0];
  return gs::radial_centroid(kind, r0, r0 + box.dx[0]);
}

double linear_field(int c, double x, double y) { return c == 0 ? 1.0 + 2.0 * x + 3.0 * y : -1.0 + 0.5 * x - y; }

}  // namespace

TEST(AmrExchange, MeshHasThreeLevelsBalancedWithCoarseFineFaces) {
  const auto g = square_grid(gs::GeometryKind::Cartesian, 8, 4);
  const auto mesh = three_level_mesh(g, all(gs::BoundaryKind::Outflow));
  EXPECT_EQ(mesh.tree().finest_level(), 2);
  EXPECT_TRUE(mesh.tree().is_balanced());
  EXPECT_TRUE(mesh.multilevel());
  EXPECT_DOUBLE_EQ(mesh.finest_dx(0), g.dx[0] / 4);
  // Every coarse-fine face entry joins blocks one level apart that touch there.
  for (int dir = 0; dir < 2; ++dir) {
    auto faces = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.coarse_fine_faces(dir));
    ASSERT_GT(faces.extent(0), 0u);
    for (size_t n = 0; n < faces.extent(0); ++n) {
      const auto& e = faces(n);
      const auto &c = mesh.boxes()[e.coarse], &f = mesh.boxes()[e.fine];
      EXPECT_EQ(f.level, c.level + 1);
      const double xc = c.lower[dir] + (e.coarse_face[dir] - g.ng) * c.dx[dir];
      const double xf = f.lower[dir] + (e.fine_face[dir] - g.ng) * f.dx[dir];
      EXPECT_NEAR(xc, xf, 1e-14);
      const int t = 1 - dir;  // tangential: the two fine faces lie inside the coarse one
      const double c0 = c.lower[t] + (e.coarse_face[t] - g.ng) * c.dx[t];
      const double f0 = f.lower[t] + (e.fine_face[t] - g.ng) * f.dx[t];
      EXPECT_NEAR(c0, f0, 1e-14);
    }
  }
}

TEST(AmrExchange, GhostCellsAreExactForLinearDataAcrossLevels) {
  for (auto kind : {gs::GeometryKind::Cartesian, gs::GeometryKind::Axisymmetric}) {
    const auto g = square_grid(kind, 8, 4);
    const auto mesh = three_level_mesh(g, all(gs::BoundaryKind::Outflow));
    const int ncomp = 2, ng = g.ng;
    gs::FieldView U("U", mesh.grid().num_blocks(), ncomp, g.extent(2), g.extent(1), g.extent(0));
    auto h = Kokkos::create_mirror_view(U);
    const auto& boxes = mesh.boxes();
    for (size_t b = 0; b < boxes.size(); ++b)
      for (int j = 0; j < g.extent(1); ++j)
        for (int i = 0; i < g.extent(0); ++i)
          for (int c = 0; c < ncomp; ++c) {
            const bool interior = i >= ng && i < ng + g.cells[0] && j >= ng && j < ng + g.cells[1];
            h(b, c, 0, j, i) = interior ? linear_field(c, centroid_x(kind, boxes[b], i, ng), boxes[b].center(1, j, ng))
                                        : -1e30;
          }
    Kokkos::deep_copy(U, h);
    gs::fill_ghosts(U, mesh, plain_rules(ncomp));
    Kokkos::deep_copy(h, U);
    int checked = 0;
    double worst = 0;
    for (size_t b = 0; b < boxes.size(); ++b)
      for (int j = 0; j < g.extent(1); ++j)
        for (int i = 0; i < g.extent(0); ++i) {
          const double x = boxes[b].center(0, i, ng), y = boxes[b].center(1, j, ng);
          const bool interior = i >= ng && i < ng + g.cells[0] && j >= ng && j < ng + g.cells[1];
          if (interior || x < 0 || x > 1 || y < 0 || y > 1) continue;
          for (int c = 0; c < ncomp; ++c) {
            const double want = linear_field(c, centroid_x(kind, boxes[b], i, ng), y);
            worst = std::max(worst, std::fabs(h(b, c, 0, j, i) - want));
          }
          ++checked;
        }
    std::printf("%s: %d ghost cells inside the domain, max |error| %.2e\n", gs::geometry_name(kind), checked, worst);
    EXPECT_GT(checked, 1000);
    EXPECT_LT(worst, 1e-12) << gs::geometry_name(kind);
  }
}

// A smooth periodic flux field sampled at each face's own centre: faces of
// one level agree between neighbours, coarse-fine faces do not (the coarse
// face centre is not where the fine faces are). The divergence summed over
// a periodic mesh must vanish.
TEST(AmrExchange, FineFaceFluxMakesTheDivergenceSumToZero) {
  for (auto kind : {gs::GeometryKind::Cartesian, gs::GeometryKind::Axisymmetric}) {
    const auto g = square_grid(kind, 8, 4);
    // r-z cannot be periodic in r: walls there, and the r-flux vanishes at
    // both r faces (sin(pi r)) so only interior faces carry flux.
    gs::BoundarySet bc = all(gs::BoundaryKind::Periodic);
    if (kind == gs::GeometryKind::Axisymmetric) bc.kind[0][0] = bc.kind[0][1] = gs::BoundaryKind::Reflecting;
    const auto mesh = three_level_mesh(g, bc);
    const auto& boxes = mesh.boxes();
    const int nb = mesh.grid().num_blocks();
    gs::FieldView F[3], dU("dU", nb, 1, g.extent(2), g.extent(1), g.extent(0));
    for (int d = 0; d < 3; ++d) F[d] = gs::FieldView("F", d < 2 ? nb : 0, 1, g.extent(2), g.extent(1), g.extent(0));
    auto sample = [&](int dir, double x, double y) {
      return dir == 0 ? std::sin(kTwoPi * 0.5 * x) * (1.5 + std::cos(kTwoPi * y))
                      : std::cos(kTwoPi * 3 * x) * std::sin(kTwoPi * y) + 0.7;
    };
    auto fill = [&]() {
      for (int dir = 0; dir < 2; ++dir) {
        auto h = Kokkos::create_mirror_view(F[dir]);
        for (int b = 0; b < nb; ++b)
          for (int j = 0; j < g.extent(1); ++j)
            for (int i = 0; i < g.extent(0); ++i) {
              const double x = dir == 0 ? boxes[b].lower[0] + (i - g.ng) * boxes[b].dx[0] : boxes[b].center(0, i, g.ng);
              const double y = dir == 1 ? boxes[b].lower[1] + (j - g.ng) * boxes[b].dx[1] : boxes[b].center(1, j, g.ng);
              h(b, 0, 0, j, i) = sample(dir, x, y);
            }
        Kokkos::deep_copy(F[dir], h);
      }
    };
    auto total_divergence = [&]() {
      const bool curved = gs::is_curvilinear(kind);
      if (curved)
        Kokkos::parallel_for(gs::interior_cells(mesh.grid()),
                             gs::FluxDivergence<true>{F[0], F[1], F[2], dU, mesh.grid(), mesh.geometry(), 1});
      else
        Kokkos::parallel_for(gs::interior_cells(mesh.grid()),
                             gs::FluxDivergence<false>{F[0], F[1], F[2], dU, mesh.grid(), mesh.geometry(), 1});
      auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dU);
      auto vol = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.geometry().radial_volume);
      double sum = 0, scale = 0;
      for (int b = 0; b < nb; ++b)
        for (int j = g.ng; j < g.ng + g.cells[1]; ++j)
          for (int i = g.ng; i < g.ng + g.cells[0]; ++i) {
            const double v = vol(b, i) * boxes[b].dx[1];
            sum += h(b, 0, 0, j, i) * v;
            scale += std::fabs(h(b, 0, 0, j, i)) * v;
          }
      return std::fabs(sum) / scale;
    };
    fill();
    const double before = total_divergence();
    for (int dir = 0; dir < 2; ++dir) gs::take_fine_face_flux(F[dir], mesh, dir, "test::coarse_fine_flux");
    const double after = total_divergence();
    std::printf("%s: |sum of div F dV| / sum |div F dV|: %.2e uncorrected, %.2e corrected\n", gs::geometry_name(kind),
                before, after);
    EXPECT_GT(before, 1e-6);
    EXPECT_LT(after, 1e-14);
  }
}

namespace {

// A check that no prolonged state passes.
struct RejectAll {
  KOKKOS_INLINE_FUNCTION bool operator()(const gs::FieldView&, int, int, int, int) const { return false; }
};

}  // namespace

// Where the physics rejects a prolonged ghost state, the ghost takes its
// coarse cell's state: with every prolonged state rejected, each ghost in the
// domain holds either the linear field at its own centre (copied or
// restricted) or at the centre of the coarse cell covering it.
TEST(AmrExchange, InadmissibleProlongedGhostsTakeTheCoarseState) {
  const auto g = square_grid(gs::GeometryKind::Cartesian, 8, 4);
  const auto mesh = three_level_mesh(g, all(gs::BoundaryKind::Outflow));
  const int ng = g.ng;
  gs::FieldView U("U", mesh.grid().num_blocks(), 1, g.extent(2), g.extent(1), g.extent(0));
  auto h = Kokkos::create_mirror_view(U);
  const auto& boxes = mesh.boxes();
  auto f = [](double x, double y) { return 1.0 + 2.0 * x + 3.0 * y; };
  for (size_t b = 0; b < boxes.size(); ++b)
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i) h(b, 0, 0, j, i) = f(boxes[b].center(0, i, ng), boxes[b].center(1, j, ng));
  Kokkos::deep_copy(U, h);
  gs::fill_ghosts(U, mesh, plain_rules(1), RejectAll{});
  Kokkos::deep_copy(h, U);
  int own = 0, coarse = 0, other = 0;
  for (size_t b = 0; b < boxes.size(); ++b)
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i) {
        const bool interior = i >= ng && i < ng + g.cells[0] && j >= ng && j < ng + g.cells[1];
        const double x = boxes[b].center(0, i, ng), y = boxes[b].center(1, j, ng);
        if (interior || x < 0 || x > 1 || y < 0 || y > 1) continue;
        const double dc = 2 * boxes[b].dx[0];
        const double xc = (std::floor(x / dc) + 0.5) * dc, yc = (std::floor(y / dc) + 0.5) * dc;
        const double v = h(b, 0, 0, j, i);
        if (std::fabs(v - f(x, y)) < 1e-12) ++own;
        else if (std::fabs(v - f(xc, yc)) < 1e-12) ++coarse;
        else ++other;
      }
  std::printf("ghosts: %d at their own centre, %d the coarse state, %d other\n", own, coarse, other);
  EXPECT_GT(coarse, 100);
  EXPECT_EQ(other, 0);
}
