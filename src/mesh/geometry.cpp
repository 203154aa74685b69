#include "grainshock/mesh/geometry.hpp"

#include <cmath>

namespace grainshock {

std::vector<BlockBox> root_boxes(const BlockGrid& g) {
  std::vector<BlockBox> boxes;
  for (int bz = 0; bz < g.blocks[2]; ++bz)
    for (int by = 0; by < g.blocks[1]; ++by)
      for (int bx = 0; bx < g.blocks[0]; ++bx) {
        BlockBox box;
        const int bc[3] = {bx, by, bz};
        for (int d = 0; d < 3; ++d) {
          box.lx[d] = bc[d];
          box.dx[d] = g.dx[d];
          box.lower[d] = d < g.dim ? g.lower[d] + bc[d] * g.cells[d] * g.dx[d] : g.lower[d];
        }
        boxes.push_back(box);
      }
  return boxes;
}

BlockGeometry make_block_geometry(const BlockGrid& g, const std::vector<BlockBox>& boxes) {
  BlockGeometry geo;
  geo.kind = g.geometry;
  for (int d = 0; d < 3; ++d) geo.ghosts[d] = g.ghosts(d);
  const int nb = static_cast<int>(boxes.size()), n = g.extent(0);
  geo.lower = Kokkos::View<double* [3]>("geometry::lower", nb);
  geo.spacing = Kokkos::View<double* [3]>("geometry::spacing", nb);
  geo.transverse_volume = Kokkos::View<double*>("geometry::transverse_volume", nb);
  geo.level = Kokkos::View<int*>("geometry::level", nb);
  geo.lx = Kokkos::View<long long* [3]>("geometry::lx", nb);
  geo.r_face_area = Kokkos::View<double**>("geometry::r_face_area", nb, n + 1);
  geo.radial_volume = Kokkos::View<double**>("geometry::radial_volume", nb, n);
  geo.inv_radial_volume = Kokkos::View<double**>("geometry::inv_radial_volume", nb, n);
  geo.hoop_factor = Kokkos::View<double**>("geometry::hoop_factor", nb, n);
  auto lower = Kokkos::create_mirror_view(geo.lower);
  auto spacing = Kokkos::create_mirror_view(geo.spacing);
  auto transverse = Kokkos::create_mirror_view(geo.transverse_volume);
  auto level = Kokkos::create_mirror_view(geo.level);
  auto lx = Kokkos::create_mirror_view(geo.lx);
  auto area = Kokkos::create_mirror_view(geo.r_face_area);
  auto vol = Kokkos::create_mirror_view(geo.radial_volume);
  auto inv = Kokkos::create_mirror_view(geo.inv_radial_volume);
  auto hoop = Kokkos::create_mirror_view(geo.hoop_factor);
  for (int b = 0; b < nb; ++b) {
    const BlockBox& box = boxes[b];
    level(b) = box.level;
    transverse(b) = 1;
    for (int d = 0; d < 3; ++d) {
      lower(b, d) = box.lower[d];
      spacing(b, d) = box.dx[d];
      lx(b, d) = box.lx[d];
      if (d > 0 && d < g.dim) transverse(b) *= box.dx[d];
    }
    // Ghost cells across the axis (r < 0) mirror the cells they copy, so
    // their areas and volumes stay positive; no interior term reads them.
    const double dr = box.dx[0];
    auto face_r = [&](int i) { return box.lower[0] + (i - g.ng) * dr; };
    for (int i = 0; i <= n; ++i) area(b, i) = radial_face_area(g.geometry, std::fabs(face_r(i)));
    for (int i = 0; i < n; ++i) {
      vol(b, i) = radial_cell_volume(g.geometry, face_r(i), dr);
      inv(b, i) = 1.0 / vol(b, i);
      hoop(b, i) = (area(b, i + 1) - area(b, i)) * inv(b, i);
    }
  }
  Kokkos::deep_copy(geo.lower, lower);
  Kokkos::deep_copy(geo.spacing, spacing);
  Kokkos::deep_copy(geo.transverse_volume, transverse);
  Kokkos::deep_copy(geo.level, level);
  Kokkos::deep_copy(geo.lx, lx);
  Kokkos::deep_copy(geo.r_face_area, area);
  Kokkos::deep_copy(geo.radial_volume, vol);
  Kokkos::deep_copy(geo.inv_radial_volume, inv);
  Kokkos::deep_copy(geo.hoop_factor, hoop);
  return geo;
}

}  // namespace grainshock
