// The instances of the per-cell granular kernels a run can launch with its
// bin count fixed (1-8 bins), so that their rows run on the vector lanes:
// the primitive recovery, the non-conservative terms, the lift (2D and 3D)
// and the time-step rate with the dimension fixed too and one gas, the
// closures with any gas. Other runs take the run-time kernels. In a file of
// its own, as bin_face_flux.cpp, to keep the driver's compile short.
#include "grainshock/numerics/cfl.hpp"
#include "grainshock/physics/coupling/lift_force.hpp"
#include "grainshock/physics/coupling/mixture_primitives.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/coupling/nonconservative_terms.hpp"
#include "grainshock/physics/granular/bin_count.hpp"

namespace grainshock {

namespace {

// f(DIM, NB) with both as compile-time constants; NB = 0 (and DIM = 0)
// where `fixed` is false or the count is above 8.
template <class F>
void with_dimension_and_bins(int dim, int nbins, bool fixed, F&& f) {
  with_bin_count<8>(fixed ? nbins : 0, [&](auto nb) {
    if constexpr (decltype(nb)::value == 0) {
      f(std::integral_constant<int, 0>{}, nb);
    } else {
      if (dim == 1) f(std::integral_constant<int, 1>{}, nb);
      if (dim == 2) f(std::integral_constant<int, 2>{}, nb);
      if (dim == 3) f(std::integral_constant<int, 3>{}, nb);
    }
  });
}

template <bool CURVILINEAR>
void nonconservative_terms_in(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& C,
                              const FieldView& A0, const FieldView& A1, const FieldView& A2, const FieldView& dU,
                              const VariableLayout& vars, const BlockGeometry& geom) {
  with_dimension_and_bins(vars.dim, vars.nbins, true, [&](auto dim, auto nb) {
    constexpr int DIM = decltype(dim)::value, NB = decltype(nb)::value;
    const NonConservativeTerms<CURVILINEAR, DIM, NB> terms{W, C, A0, A1, A2, dU, vars, geom};
    if constexpr (NB > 0) {
      parallel_for_vectorised(name, cells, terms);
    } else {
      Kokkos::parallel_for(name, cell_policy(cells), terms);
    }
  });
}

}  // namespace

void mixture_to_primitive(const std::string& name, const CellRange& cells, const FieldView& U, const FieldView& W,
                          const VariableLayout& vars, const gas::IdealGas& eos, const BinSet& bins,
                          const gas::SpeciesSet& species) {
  with_dimension_and_bins(vars.dim, vars.nbins, !vars.multigas(), [&](auto dim, auto nb) {
    constexpr int DIM = decltype(dim)::value, NB = decltype(nb)::value;
    if constexpr (NB > 0) {
      parallel_for_vectorised(name, cells, OneGasMixtureToPrimitive<DIM, NB>(U, W, vars, eos, bins));
    } else {
      Kokkos::parallel_for(name, cell_policy(cells), MixtureToPrimitive{U, W, vars, eos, bins, species});
    }
  });
}

void nonconservative_terms(const std::string& name, const CellRange& cells, bool curvilinear, const FieldView& W,
                           const FieldView& C, const FieldView& A0, const FieldView& A1, const FieldView& A2,
                           const FieldView& dU, const VariableLayout& vars, const BlockGeometry& geom) {
  if (curvilinear)
    nonconservative_terms_in<true>(name, cells, W, C, A0, A1, A2, dU, vars, geom);
  else
    nonconservative_terms_in<false>(name, cells, W, C, A0, A1, A2, dU, vars, geom);
}

void lift_force(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& dU,
                const VariableLayout& vars, const BlockGeometry& geom, double lift_coefficient) {
  with_dimension_and_bins(vars.dim, vars.nbins, vars.dim > 1, [&](auto dim, auto nb) {
    constexpr int DIM = decltype(dim)::value, NB = decltype(nb)::value;
    if constexpr (NB > 0 && DIM > 1) {
      parallel_for_vectorised(name, cells, LiftForce<DIM, NB>{W, dU, vars, geom, lift_coefficient});
    } else if constexpr (NB == 0) {
      Kokkos::parallel_for(name, cell_policy(cells), LiftForce<>{W, dU, vars, geom, lift_coefficient});
    }
  });
}

double granular_signal_rate(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& C,
                            const VariableLayout& vars, const BlockGeometry& geom, const gas::IdealGas& eos,
                            const granular::DensePacking& dense) {
  double rate = 0;
  with_dimension_and_bins(vars.dim, vars.nbins, !vars.multigas(), [&](auto dim, auto nb) {
    constexpr int DIM = decltype(dim)::value, NB = decltype(nb)::value;
    if constexpr (NB > 0) {
      rate = parallel_max_vectorised(name, cells, GranularSignalRate<DIM, NB>{W, C, vars, geom, eos, dense});
    } else {
      Kokkos::parallel_reduce(name, cell_policy(cells), MaxSignalRate{W, C, vars, geom, eos, dense},
                              Kokkos::Max<double>(rate));
    }
  });
  return rate;
}

void granular_closures(const std::string& name, const CellRange& cells, const FieldView& W, const FieldView& C,
                       const VariableLayout& vars, const GranularModel& model) {
  with_bin_count<8>(vars.nbins, [&](auto nb) {
    constexpr int NB = decltype(nb)::value;
    const GranularClosures<NB> closures{W, C, vars, model};
    if constexpr (NB > 0)
      parallel_for_vectorised_whole_rows(name, cells, closures);
    else
      Kokkos::parallel_for(name, cell_policy(cells), closures);
  });
}

}  // namespace grainshock
