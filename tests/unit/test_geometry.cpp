// Cell volumes, face areas and hoop factors of the curvilinear geometries
// (mesh/geometry.hpp), and the independent Sedov solution the blast tests use.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>

#include "grainshock/mesh/geometry.hpp"
#include "tests/support/sedov_exact.hpp"

namespace gs = grainshock;

namespace {

gs::BlockGrid radial_grid(gs::GeometryKind kind, double lo, double hi, int cells, int blocks) {
  gs::BlockGrid g;
  g.dim = 1;
  g.geometry = kind;
  g.cells[0] = cells / blocks;
  g.blocks[0] = blocks;
  g.nblocks = blocks;
  g.lower[0] = lo;
  g.upper[0] = hi;
  g.dx[0] = (hi - lo) / cells;
  return g;
}

}  // namespace

// The interior shells tile the domain: their volumes sum to the exact volume
// of the sphere, cylinder or slab, across block boundaries.
TEST(Geometry, ShellVolumesSumToTheDomainVolume) {
  const double pi = 3.14159265358979323846;
  struct Case {
    gs::GeometryKind kind;
    double exact;
  } cases[] = {{gs::GeometryKind::Cartesian, 0.75},
               {gs::GeometryKind::Cylindrical, pi * (1.0 - 0.25 * 0.25)},
               {gs::GeometryKind::Spherical, 4.0 / 3.0 * pi * (1.0 - std::pow(0.25, 3))}};
  for (const auto& c : cases) {
    const auto g = radial_grid(c.kind, 0.25, 1.0, 60, 3);
    const auto geo = gs::make_block_geometry(g);
    auto vol = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geo.radial_volume);
    double sum = 0;
    for (int b = 0; b < 3; ++b)
      for (int i = g.ng; i < g.ng + g.cells[0]; ++i) sum += vol(b, i);
    EXPECT_NEAR(sum, c.exact, 1e-13 * c.exact) << static_cast<int>(c.kind);
  }
}

// Face areas agree where blocks meet; the axis face has zero area; the hoop
// factor (A+ - A-)/V is p/r at the cell centre to O(dr^2/r^2).
TEST(Geometry, AreasMatchAcrossBlocksAndHoopFactorIsPOverR) {
  for (auto kind : {gs::GeometryKind::Cylindrical, gs::GeometryKind::Spherical, gs::GeometryKind::Axisymmetric}) {
    const auto g = radial_grid(kind, 0.0, 1.0, 200, 4);
    const auto geo = gs::make_block_geometry(g);
    auto area = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geo.r_face_area);
    auto hoop = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geo.hoop_factor);
    const int ng = g.ng, n = g.cells[0];
    EXPECT_EQ(area(0, ng), 0.0);
    for (int b = 0; b + 1 < 4; ++b) EXPECT_DOUBLE_EQ(area(b, ng + n), area(b + 1, ng));
    const int p = gs::radial_power(kind);
    for (int b = 0; b < 4; ++b)
      for (int i = ng; i < ng + n; ++i) {
        const double r = g.lower[0] + (b * n + i - ng + 0.5) * g.dx[0];
        if (r < 0.1) continue;
        EXPECT_NEAR(hoop(b, i) * r, p, 1e-3 * p);
      }
  }
}

// Published constants of the self-similar blast (Taylor 1950; Sedov 1959;
// Kamm & Timmes 2007): R = beta (E t^2 / rho0)^(1/(nu+2)).
TEST(SedovExact, ReproducesPublishedConstants) {
  EXPECT_NEAR(gs::testing::SedovExact(3, 1.4).beta(), 1.0328, 2e-3);
  EXPECT_NEAR(gs::testing::SedovExact(3, 5.0 / 3.0).beta(), 1.1517, 2e-3);
  EXPECT_NEAR(gs::testing::SedovExact(2, 1.4).beta(), 1.0040, 2e-3);
}

// Behind the shock the density falls monotonically from the strong-shock
// compression to the centre.
TEST(SedovExact, ProfilesAreMonotoneBehindTheShock) {
  const gs::testing::SedovExact s(3, 1.4);
  const double R = 1.0;
  double last = s.density(1.0, R * (1 - 1e-5), R);
  EXPECT_NEAR(last, 6.0, 0.01);  // strong-shock compression (gamma+1)/(gamma-1)
  for (double r = 0.95; r > 0.05; r -= 0.05) {
    const double rho = s.density(1.0, r, R);
    EXPECT_LT(rho, last);
    last = rho;
  }
  EXPECT_EQ(s.density(1.0, 1.5, R), 1.0);
}
