// The instances of BinFaceFlux a run can launch: dimension, direction,
// reconstruction and limiter from the run, the bin count through
// with_bin_count<8>. In a file of its own: its 216 instances take longer to
// compile than the rest of the driver.
#include "grainshock/physics/coupling/bin_face_flux.hpp"

#include "grainshock/physics/granular/bin_count.hpp"

namespace grainshock {

namespace {

struct BinFaceFluxArguments {
  const std::string& name;
  const CellRange& faces;
  const FieldView &W, &C, &F, &A;
  const VariableLayout& vars;
  const GranularModel& model;
  const MusclScheme& muscl;
};

template <int DIM, int DIR, Reconstruction REC, Limiter LIM>
void launch(const BinFaceFluxArguments& a) {
  with_bin_count<8>(a.vars.nbins, [&](auto nb) {
    parallel_for_vectorised(a.name, a.faces,
                            BinFaceFlux<DIM, DIR, REC, LIM, decltype(nb)::value>{a.W, a.C, a.F, a.A, a.vars, a.model,
                                                                                a.muscl.with<LIM>()});
  });
}

template <int DIM, int DIR>
void by_scheme(const BinFaceFluxArguments& a, Reconstruction reconstruction) {
  if (reconstruction == Reconstruction::FirstOrder)
    return launch<DIM, DIR, Reconstruction::FirstOrder, Limiter::None>(a);
  switch (a.muscl.limiter) {
    case Limiter::Minmod: return launch<DIM, DIR, Reconstruction::Muscl, Limiter::Minmod>(a);
    case Limiter::VanAlbada: return launch<DIM, DIR, Reconstruction::Muscl, Limiter::VanAlbada>(a);
    case Limiter::None: return launch<DIM, DIR, Reconstruction::Muscl, Limiter::None>(a);
  }
}

template <int DIM>
void by_direction(const BinFaceFluxArguments& a, int dir, Reconstruction reconstruction) {
  if (dir == 0) by_scheme<DIM, 0>(a, reconstruction);
  if constexpr (DIM > 1)
    if (dir == 1) by_scheme<DIM, 1>(a, reconstruction);
  if constexpr (DIM > 2)
    if (dir == 2) by_scheme<DIM, 2>(a, reconstruction);
}

}  // namespace

void bin_face_fluxes(const std::string& name, int dir, const CellRange& faces, const FieldView& W,
                     const FieldView& C, const FieldView& F, const FieldView& A, const VariableLayout& vars,
                     const GranularModel& model, Reconstruction reconstruction, const MusclScheme& muscl) {
  const BinFaceFluxArguments a{name, faces, W, C, F, A, vars, model, muscl};
  if (vars.dim == 1) by_direction<1>(a, dir, reconstruction);
  if (vars.dim == 2) by_direction<2>(a, dir, reconstruction);
  if (vars.dim == 3) by_direction<3>(a, dir, reconstruction);
}

}  // namespace grainshock
