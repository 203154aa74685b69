#pragma once
// Conservation at coarse-fine faces. All levels take the same step, so the
// coarse block's flux through a face it shares with finer blocks is
// replaced, at every stage, by the area-weighted mean of the fine fluxes
// there: what leaves one side is what enters the other, to round-off. The
// same mean replaces the face quantities the non-conservative terms read,
// so a uniform face state stays uniform across a level change.
#include <Kokkos_Core.hpp>

#include "grainshock/mesh/geometry.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/state/fields.hpp"

namespace grainshock {

struct TakeFineFaceFlux {
  FieldView F;
  Kokkos::View<const CoarseFineFace*> faces;
  BlockGeometry geom;
  int dim, ncomp;

  KOKKOS_INLINE_FUNCTION void operator()(const int n) const {
    const CoarseFineFace e = faces(n);
    // Faces normal to z in r-z (and to y, z generally) have the area of the
    // cell's radial shell; faces normal to r have equal areas along z.
    const int ns[3] = {e.dir == 0 ? 1 : 2, dim > 1 && e.dir != 1 ? 2 : 1, dim > 2 && e.dir != 2 ? 2 : 1};
    for (int c = 0; c < ncomp; ++c) {
      double sum = 0, weight = 0;
      for (int sk = 0; sk < ns[2]; ++sk)
        for (int sj = 0; sj < ns[1]; ++sj)
          for (int si = 0; si < ns[0]; ++si) {
            const int fi = e.fine_face[0] + si;
            const double w = e.dir == 0 ? 1.0 : geom.radial_volume(e.fine, fi);
            sum += w * F(e.fine, c, e.fine_face[2] + sk, e.fine_face[1] + sj, fi);
            weight += w;
          }
      F(e.coarse, c, e.coarse_face[2], e.coarse_face[1], e.coarse_face[0]) = sum / weight;
    }
  }
};

// Replaces the coarse side of every coarse-fine face normal to dir in F,
// after the fine faces of other ranks' blocks have come in.
inline void take_fine_face_flux(const FieldView& F, const Mesh& mesh, int dir, const char* label) {
  exchange(mesh.exchange().fine_faces[dir], F, kTagFineFaces + dir);
  const int n = mesh.num_coarse_fine_faces(dir);
  if (n == 0) return;
  Kokkos::parallel_for(label, Kokkos::RangePolicy<>(0, n),
                       TakeFineFaceFlux{F, mesh.coarse_fine_faces(dir), mesh.geometry(), mesh.grid().dim,
                                        static_cast<int>(F.extent(1))});
}

}  // namespace grainshock
