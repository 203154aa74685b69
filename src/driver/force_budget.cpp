// Simulation::force_budget: each momentum term of every bin run on its own
// (diagnostics/force_budget.hpp).
#include "grainshock/diagnostics/force_budget.hpp"

#include "grainshock/driver/simulation.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/numerics/flux_divergence.hpp"
#include "grainshock/physics/coupling/bin_hoop_pressure.hpp"
#include "grainshock/physics/coupling/gravity_force.hpp"
#include "grainshock/physics/coupling/lift_force.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"

namespace grainshock {

namespace {

template <int DIR>
void stress_only_flux(const FieldView& A, const FieldView& F, const BlockGrid& g, const VariableLayout& v) {
  Kokkos::parallel_for("diagnostics::stress_only_flux", interior_faces(g, DIR), StressOnlyFlux<DIR>{A, F, v});
}

}  // namespace

FieldView Simulation::force_budget() {
  const VariableLayout& v = layout_;
  const BlockGrid& g = mesh_.grid();
  const int nc = v.num_conserved();
  FieldView B = make_field("force_budget", g, kForceTerms * v.nbins * v.dim);
  if (!granular() || !v.force_budget) return B;
  compute_rhs();  // this state's primitives, closures, face fluxes and face quantities
  const auto interior = interior_cells(g);
  const bool curved = is_curvilinear(g.geometry);
  FieldView rhs = make_field("force_budget_rhs", g, nc);
  auto take = [&](ForceTerm t) {
    Kokkos::parallel_for("diagnostics::take_bin_momentum_rates", interior,
                         TakeBinMomentumRates{rhs, B, v, static_cast<int>(t)});
    Kokkos::deep_copy(rhs, 0.0);
  };
  const auto& A = fields_.A;
  Kokkos::deep_copy(rhs, 0.0);
  nonconservative_terms("diagnostics::archimedes", interior_range(g), curved, fields_.W, fields_.C, A[0], A[1], A[2],
                        rhs, v, mesh_.geometry());
  take(ForceTerm::Archimedes);
  FieldView stress_flux[3];
  for (int d = 0; d < 3; ++d)
    stress_flux[d] = d < g.dim ? make_field("stress_flux", g, nc) : FieldView(std::string("stress_flux_unused"), 0, 0, 0, 0, 0);
  stress_only_flux<0>(A[0], stress_flux[0], g, v);
  if (g.dim > 1) stress_only_flux<1>(A[1], stress_flux[1], g, v);
  if (g.dim > 2) stress_only_flux<2>(A[2], stress_flux[2], g, v);
  if (curved) {
    Kokkos::parallel_for("diagnostics::stress", interior,
                         FluxDivergence<true>{stress_flux[0], stress_flux[1], stress_flux[2], rhs, g, mesh_.geometry(), nc});
    Kokkos::parallel_for("diagnostics::stress_hoop", interior, BinHoopPressure{fields_.C, rhs, v, mesh_.geometry()});
  } else {
    Kokkos::parallel_for("diagnostics::stress", interior,
                         FluxDivergence<false>{stress_flux[0], stress_flux[1], stress_flux[2], rhs, g, mesh_.geometry(), nc});
  }
  take(ForceTerm::Stress);
  if (config_.granular.lift)
    Kokkos::parallel_for("diagnostics::lift", interior,
                         LiftForce<>{fields_.W, rhs, v, mesh_.geometry(), config_.granular.lift_coefficient});
  take(ForceTerm::Lift);
  if (config_.granular.gravity_on) {
    GravityForce gravity{fields_.U, rhs, v};
    for (int d = 0; d < 3; ++d) gravity.g[d] = config_.granular.gravity[d];
    Kokkos::parallel_for("diagnostics::gravity", interior, gravity);
  }
  take(ForceTerm::Gravity);
  Kokkos::parallel_for("diagnostics::drag_rates", interior,
                       DragRates{fields_.U, B, v, sources_.bins, sources_.transport, sources_.switches});
  Kokkos::parallel_for("diagnostics::rates_to_accelerations", interior,
                       RatesToAccelerations{fields_.U, B, v, sources_.bins});
  return B;
}

}  // namespace grainshock
