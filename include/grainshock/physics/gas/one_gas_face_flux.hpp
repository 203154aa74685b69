#pragma once
// HLLC fluxes of one gas on the faces normal to DIR, with the dimension, the
// reconstruction and the limiter as template parameters: every loop has a
// fixed trip count, the Riemann solver is branch-free, and a row of faces
// runs on the CPU's vector lanes (parallel_for_vectorised). The same physics
// as GasFaceFlux<DIR, MULTIPHASE, false>, which serves several species and
// is this kernel's reference in the tests.
//
// Face i is the lower face of cell i. Where a reconstructed density or
// pressure is not positive the face takes the first-order (cell) values.
// MULTIPHASE: the fluxes are scaled by the face gas fraction, the pressure
// leaves the momentum flux and goes to A, and the dense-packing flux moves
// gas the other way (see GasFaceFlux).
#include <Kokkos_Core.hpp>
#include <string>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/physics/gas/hllc.hpp"
#include "grainshock/core/unroll.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock::gas {

// Gas pushed through a face by the dense-packing volume flux phi of the
// solids (GasFaceFlux::add_displacement_flux, one gas): -phi of the state on
// the side the gas leaves. Zero where phi is.
template <int NV>
KOKKOS_FORCEINLINE_FUNCTION void add_one_gas_displacement_flux(const double phi, const IdealGas& eos,
                                                               const GasPrimitive& L, const GasPrimitive& R,
                                                               GasFlux& f) {
  const GasPrimitive G = select<NV>(phi < 0.0, L, R);
  const double gas_volume_flux = -phi;
  f.mass += gas_volume_flux * G.rho;
  GS_UNROLL
  for (int d = 0; d < NV; ++d) f.momentum[d] += gas_volume_flux * G.rho * G.u[d];
  f.energy += gas_volume_flux * (eos.energy_per_volume(G.rho, speed_squared<NV>(G), G.p) + G.p);
}

template <int DIM, int DIR, Reconstruction REC, Limiter LIM, bool MULTIPHASE>
struct OneGasFaceFlux {
  static_assert(DIR < DIM, "faces normal to a direction the mesh has");
  static constexpr int kPrimitives = DIM + 2;  // rho, u_1..u_DIM, p: the first entries of W
  FieldView W, F, A;
  VariableLayout vars;
  IdealGas eos;
  LimitedMuscl<LIM> muscl;

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i) const {
    const long s = neighbour_stride(W, DIR);
    double left[kPrimitives], right[kPrimitives], cell_left[kPrimitives], cell_right[kPrimitives];
    GS_UNROLL
    for (int c = 0; c < kPrimitives; ++c) {
      const double* w = row_of(W, b, c, k, j);
      const double w1 = w[i - s], w2 = w[i];
      cell_left[c] = w1;
      cell_right[c] = w2;
      if constexpr (REC == Reconstruction::Muscl) {
        const double w0 = w[i - 2 * s], w3 = w[i + s];
        left[c] = muscl.upper_face(w0, w1, w2);
        right[c] = muscl.lower_face(w1, w2, w3);
      } else {
        left[c] = w1;
        right[c] = w2;
      }
    }
    constexpr int ip = DIM + 1;
    const bool positive = left[0] > 0.0 && right[0] > 0.0 && left[ip] > 0.0 && right[ip] > 0.0;
    GasPrimitive L, R;
    L.rho = positive ? left[0] : cell_left[0];
    R.rho = positive ? right[0] : cell_right[0];
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) {
      L.u[d] = positive ? left[1 + d] : cell_left[1 + d];
      R.u[d] = positive ? right[1 + d] : cell_right[1 + d];
    }
    L.p = positive ? left[ip] : cell_left[ip];
    R.p = positive ? right[ip] : cell_right[ip];
    GasFlux f;
    InterfaceState face;
    hllc_flux<DIM>(eos, L, R, DIR, f, face);
    if constexpr (MULTIPHASE) {
      const double gas_fraction = 1.0 - row_of(A, b, vars.face_alpha_solid(), k, j)[i];
      f.momentum[DIR] -= face.p;
      row_of(A, b, vars.face_gas_pressure(), k, j)[i] = face.p;
      f.mass *= gas_fraction;
      GS_UNROLL
      for (int d = 0; d < DIM; ++d) f.momentum[d] *= gas_fraction;
      f.energy *= gas_fraction;
      add_one_gas_displacement_flux<DIM>(row_of(A, b, vars.face_dense_volume_flux(), k, j)[i], eos, L, R, f);
    }
    row_of(F, b, 0, k, j)[i] = f.mass;
    GS_UNROLL
    for (int d = 0; d < DIM; ++d) row_of(F, b, 1 + d, k, j)[i] = f.momentum[d];
    row_of(F, b, DIM + 1, k, j)[i] = f.energy;
  }
};

// The instance for the run's dimension, reconstruction and limiter.
template <int DIR, bool MULTIPHASE>
class OneGasFaceFluxLauncher {
 public:
  OneGasFaceFluxLauncher(FieldView W, FieldView F, FieldView A, const VariableLayout& vars, const IdealGas& eos)
      : W_(W), F_(F), A_(A), vars_(vars), eos_(eos) {}

  void operator()(const std::string& name, const CellRange& faces, Reconstruction rec, const MusclScheme& m) const {
    if (vars_.dim == 1) by_reconstruction<1>(name, faces, rec, m);
    if (vars_.dim == 2) by_reconstruction<2>(name, faces, rec, m);
    if (vars_.dim == 3) by_reconstruction<3>(name, faces, rec, m);
  }

 private:
  template <int DIM>
  void by_reconstruction(const std::string& name, const CellRange& faces, Reconstruction rec,
                         const MusclScheme& m) const {
    if constexpr (DIR < DIM) {
      if (rec == Reconstruction::FirstOrder)
        return launch<DIM, Reconstruction::FirstOrder, Limiter::None>(name, faces, m);
      switch (m.limiter) {
        case Limiter::Minmod: return launch<DIM, Reconstruction::Muscl, Limiter::Minmod>(name, faces, m);
        case Limiter::VanAlbada: return launch<DIM, Reconstruction::Muscl, Limiter::VanAlbada>(name, faces, m);
        case Limiter::None: return launch<DIM, Reconstruction::Muscl, Limiter::None>(name, faces, m);
      }
    }
  }
  template <int DIM, Reconstruction REC, Limiter LIM>
  void launch(const std::string& name, const CellRange& faces, const MusclScheme& m) const {
    parallel_for_vectorised(name, faces,
                            OneGasFaceFlux<DIM, DIR, REC, LIM, MULTIPHASE>{W_, F_, A_, vars_, eos_, m.with<LIM>()});
  }

  FieldView W_, F_, A_;
  VariableLayout vars_;
  IdealGas eos_;
};

}  // namespace grainshock::gas
