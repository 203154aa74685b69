#include "grainshock/mesh/geometry.hpp"

#include <cmath>

namespace grainshock {

BlockGeometry make_block_geometry(const BlockGrid& g) {
  BlockGeometry geo;
  geo.kind = g.geometry;
  const int nb = g.num_blocks(), n = g.extent(0);
  geo.r_face_area = Kokkos::View<double**>("geometry::r_face_area", nb, n + 1);
  geo.radial_volume = Kokkos::View<double**>("geometry::radial_volume", nb, n);
  geo.inv_radial_volume = Kokkos::View<double**>("geometry::inv_radial_volume", nb, n);
  geo.hoop_factor = Kokkos::View<double**>("geometry::hoop_factor", nb, n);
  auto area = Kokkos::create_mirror_view(geo.r_face_area);
  auto vol = Kokkos::create_mirror_view(geo.radial_volume);
  auto inv = Kokkos::create_mirror_view(geo.inv_radial_volume);
  auto hoop = Kokkos::create_mirror_view(geo.hoop_factor);
  // Ghost cells across the axis (r < 0) mirror the cells they copy, so
  // their areas and volumes stay positive; no interior term reads them.
  auto face_r = [&](int bx, int i) { return std::fabs(g.lower[0] + g.global_index(0, bx, i) * g.dx[0]); };
  for (int b = 0; b < nb; ++b) {
    int bc[3];
    g.block_coords(b, bc);
    for (int i = 0; i <= n; ++i) area(b, i) = radial_face_area(g.geometry, face_r(bc[0], i));
    for (int i = 0; i < n; ++i) {
      vol(b, i) = radial_cell_volume(g, g.global_index(0, bc[0], i));
      inv(b, i) = 1.0 / vol(b, i);
      hoop(b, i) = (area(b, i + 1) - area(b, i)) * inv(b, i);
    }
  }
  geo.transverse_volume = 1;
  for (int d = 1; d < g.dim; ++d) geo.transverse_volume *= g.dx[d];
  Kokkos::deep_copy(geo.r_face_area, area);
  Kokkos::deep_copy(geo.radial_volume, vol);
  Kokkos::deep_copy(geo.inv_radial_volume, inv);
  Kokkos::deep_copy(geo.hoop_factor, hoop);
  return geo;
}

}  // namespace grainshock
