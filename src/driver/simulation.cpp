#include "grainshock/driver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "grainshock/core/error.hpp"
#include "grainshock/diagnostics/conserved_totals.hpp"
#include "grainshock/driver/refinement.hpp"
#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/mesh/flux_correction.hpp"
#include "grainshock/mesh/refinement_indicator.hpp"
#include "grainshock/mesh/regrid_transfer.hpp"
#include "grainshock/physics/coupling/conserved_admissible.hpp"
#include "grainshock/numerics/cfl.hpp"
#include "grainshock/numerics/flux_divergence.hpp"
#include "grainshock/numerics/runge_kutta.hpp"
#include "grainshock/parallel/communicator.hpp"
#include "grainshock/physics/coupling/bin_face_flux.hpp"
#include "grainshock/physics/coupling/bin_hoop_pressure.hpp"
#include "grainshock/physics/coupling/gravity_force.hpp"
#include "grainshock/physics/coupling/lift_force.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/coupling/nonreflecting_boundary.hpp"
#include "grainshock/physics/coupling/source_kernel.hpp"
#include "grainshock/physics/gas/energy_factor_advection.hpp"
#include "grainshock/physics/gas/gas_kernels.hpp"
#include "grainshock/physics/gas/one_gas_face_flux.hpp"
#include "grainshock/physics/granular/bin_count.hpp"
#include "grainshock/physics/gas/hoop_pressure.hpp"
#include "grainshock/problems/initial_conditions.hpp"

namespace grainshock {

namespace {

GhostComponentRules make_ghost_rules(const RunConfig& cfg, const VariableLayout& vars) {
  const int nc = vars.num_conserved();
  GhostComponentRules rules{Kokkos::View<double* [3]>("mirror_sign", nc), Kokkos::View<double* [6]>("inflow", nc)};
  auto sign = Kokkos::create_mirror_view(rules.mirror_sign);
  auto inflow = Kokkos::create_mirror_view(rules.inflow);
  for (int c = 0; c < nc; ++c)
    for (int d = 0; d < 3; ++d) sign(c, d) = 1.0;
  for (int d = 0; d < vars.dim; ++d) {
    sign(vars.gas_momentum(d), d) = -1.0;
    for (int l = 0; l < vars.nbins; ++l) sign(vars.bin_momentum(l, d), d) = -1.0;
  }
  for (int f = 0; f < 6; ++f) {
    double u[kMaxConserved];
    mixture_to_conserved(cfg.inflow[f], vars, cfg.granular.bins, cfg.species, u);
    for (int c = 0; c < nc; ++c) inflow(c, f) = u[c];
  }
  Kokkos::deep_copy(rules.mirror_sign, sign);
  Kokkos::deep_copy(rules.inflow, inflow);
  return rules;
}

// Index of a gas species by name (the deck checked it exists).
int species_index(const RunConfig& cfg, const std::string& name) {
  for (size_t s = 0; s < cfg.species_names.size(); ++s)
    if (cfg.species_names[s] == name) return static_cast<int>(s);
  throw std::logic_error("no gas species " + name);
}

GranularModel make_granular_model(const GranularConfig& g) {
  GranularModel m;
  m.bins = g.bins;
  m.alpha_max_single = g.alpha_max_single;
  m.free_surface_alpha = g.free_surface_alpha;
  m.rdf = g.rdf;
  m.friction = g.friction;
  if (!g.friction_enabled) m.friction.Fr = 0.0;
  m.dense.dissipation_F = g.dense_dissipation;
  m.dense.modification_G = g.dense_modification;
  m.dense.F_from_friction_onset = g.dense_dissipation_from_onset;
  m.dense.alpha_c = g.friction.alpha_c;
  return m;
}

SourceModel make_source_model(const GranularConfig& g) {
  SourceModel m;
  m.bins = g.bins;
  m.transport.viscosity = g.viscosity;
  m.transport.conductivity = g.conductivity;
  m.switches.drag = g.drag;
  m.switches.bin_drag = g.bin_drag;
  m.switches.heat_transfer = g.heat_transfer;
  m.switches.pte = g.pte;
  m.switches.rdf = g.rdf;
  return m;
}

}  // namespace

Simulation::Simulation(const RunConfig& config)
    : config_(config), mesh_(config_.grid, config_.boundary, initial_tree(config_)) {
  layout_.dim = config_.grid.dim;
  layout_.nbins = config_.granular.bins.n;
  layout_.nspecies = config_.species.n;
  layout_.force_budget = config_.output.force_budget && layout_.nbins > 0;
  model_ = make_granular_model(config_.granular);
  sources_ = make_source_model(config_.granular);
  fields_.allocate(mesh_.grid(), layout_, config_.integrator == Integrator::Rk4);
  ghost_rules_ = make_ghost_rules(config_, layout_);
  paint_initial_state_on_mesh();
  adapt_initial_mesh();
}

void Simulation::paint_initial_state_on_mesh() {
  paint_initial_state(fields_.U, mesh_.grid(), mesh_.geometry(), layout_, config_.species, config_.granular.bins,
                      config_.initial);
  primitives_current_ = false;
}

void Simulation::adapt_initial_mesh() {
  if (config_.refinement.criteria.empty()) return;
  for (int pass = 0; pass < config_.refinement.max_level; ++pass) {
    std::vector<int> flags = adaptation_flags();
    for (int& f : flags) f = f > 0 ? 1 : 0;  // the initial mesh only grows: the zones built the rest
    if (!adapt_mesh(flags)) break;
    paint_initial_state_on_mesh();
  }
  regrids_ = 0;
  regrid_fallback_cells_ = 0;
}

std::vector<int> Simulation::adaptation_flags() {
  update_primitives();
  const auto& r = config_.refinement;
  std::vector<BlockIndicators> per_criterion;
  const int nb = mesh_.grid().num_blocks();
  Kokkos::View<double* [27]> out("mesh::block_indicators", nb);
  for (const auto& c : r.criteria) {
    BlockIndicator k;
    k.Q = fields_.W;
    k.grid = mesh_.grid();
    k.method = c.method;
    k.buffer = r.buffer;
    k.neighbor_kind = mesh_.neighbors().kind;
    k.out = out;
    k.ncomps = 0;
    if (c.field == "gas.rho") k.comps[k.ncomps++] = layout_.prim_density();
    else if (c.field == "gas.p") k.comps[k.ncomps++] = layout_.prim_pressure();
    else if (c.field == "solid.alpha_total")
      for (int l = 0; l < layout_.nbins; ++l) k.comps[k.ncomps++] = layout_.prim_alpha(l);
    else if (c.field.rfind("gas.Y_", 0) == 0)
      k.comps[k.ncomps++] = layout_.prim_mass_fraction(species_index(config_, c.field.substr(6)));
    else
      k.comps[k.ncomps++] = layout_.prim_alpha(std::stoi(c.field.substr(3)) - 1);  // binN.alpha
    Kokkos::parallel_for("mesh::block_indicators", Kokkos::RangePolicy<>(0, nb), k);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
    // Every rank decides on the whole tree, from every rank's indicators.
    const std::vector<double> all = Communicator::all_gather(std::vector<double>(h.data(), h.data() + 27 * nb));
    BlockIndicators v(mesh_.num_global_blocks());
    for (size_t b = 0; b < v.size(); ++b)
      for (int o = 0; o < 27; ++o) v[b][o] = all[27 * b + o];
    per_criterion.push_back(std::move(v));
  }
  return grainshock::adaptation_flags(mesh_, r, per_criterion);
}

bool Simulation::adapt_mesh(const std::vector<int>& flags) {
  if (std::none_of(flags.begin(), flags.end(), [](int f) { return f != 0; })) return false;
  update_primitives();  // the old ghosts, which prolongation reads
  const Mesh before = mesh_;
  const auto origins = mesh_.adapt(flags);
  const RegridPlan plan = make_regrid_plan(before, mesh_, origins);
  if (!plan.changed()) return false;
  long fallback = 0;
  const ConservedStateAdmissible admissible{layout_, config_.eos, config_.granular.bins,
                                            config_.granular.alpha_max_single};
  const LocalRegrid local = gather_regrid_sources(fields_.U, before, mesh_, plan);
  FieldView U = transfer_field(local.sources, mesh_, local.plan, admissible, fallback);
  fallback = Communicator::sum(static_cast<long long>(fallback));
  fields_.allocate(mesh_.grid(), layout_, config_.integrator == Integrator::Rk4);
  fields_.U = U;
  backup_ = FieldView();
  primitives_current_ = false;
  rate_current_ = false;
  ++regrids_;
  regrid_fallback_cells_ += fallback;
  return true;
}

bool Simulation::regrid_if_due() {
  const auto& r = config_.refinement;
  if (r.criteria.empty() || r.every <= 0 || step_ % r.every != 0) return false;
  const auto start = std::chrono::steady_clock::now();
  const bool changed = adapt_mesh(adaptation_flags());
  Kokkos::fence();
  regrid_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return changed;
}

void Simulation::set_tree(const BlockTree& tree) {
  mesh_ = Mesh(config_.grid, config_.boundary, tree);
  fields_.allocate(mesh_.grid(), layout_, config_.integrator == Integrator::Rk4);
  backup_ = FieldView();
  primitives_current_ = false;
  rate_current_ = false;
}

// With bins on several ranks, the interior primitives and closures are
// computed while the halo interiors are in flight, the ghosts' after the
// fill; both are cellwise, so the split changes no bit. Gas alone does not
// overlap: its conversion is ~6 % of a step, and splitting it into seven
// kernels cost more than it hid (2 ranks, 384x128 in 32^2 blocks: 3 %
// slower; the dust layer 2.5-5 % faster). Overlapping the gas face fluxes
// that read no ghost as well hid a quarter of the exchange time and still
// ran 5 % slower on the adaptive cylinder (docs/model.md, "Ranks").
void Simulation::fill_ghosts_and_primitives() {
  const BlockGrid& g = mesh_.grid();
  const bool overlap = granular() && !mesh_.exchange().interiors.empty();
  fill_ghosts(fields_.U, mesh_, ghost_rules_,
              ConservedStateAdmissible{layout_, config_.eos, config_.granular.bins, config_.granular.alpha_max_single},
              [&](ExchangeInFlight& interiors) {
                if (overlap) convert_to_primitives(interior_range(g), &interiors);
              });
  fill_nonreflecting_ghosts();
  if (overlap) {
    CellRange slabs[6];
    const int nslabs = ghost_slabs(g, slabs);
    for (int s = 0; s < nslabs; ++s) convert_to_primitives(slabs[s], nullptr);
  } else {
    convert_to_primitives(all_cell_range(g), nullptr);
  }
  primitives_current_ = true;
  rate_current_ = false;
}

// W (and C) from U over `cells`; `in_flight`, where given, is let progress
// between kernels.
void Simulation::convert_to_primitives(const CellRange& cells, ExchangeInFlight* in_flight) {
  const int dim = mesh_.grid().dim;
  if (granular()) {
    mixture_to_primitive("granular::conserved_to_primitive", cells, fields_.U, fields_.W, layout_, config_.eos,
                         config_.granular.bins, config_.species);
    if (in_flight) in_flight->progress();
    granular_closures("granular::closures", cells, fields_.W, fields_.C, layout_, model_);
  } else if (layout_.multigas()) {
    Kokkos::parallel_for("gas::conserved_to_primitive_multigas", cell_policy(cells),
                         gas::MultigasConservedToPrimitive{fields_.U, fields_.W, layout_, config_.species});
  } else if (dim == 1) {
    parallel_for_vectorised("gas::conserved_to_primitive", cells,
                            gas::OneGasConservedToPrimitive<1>{fields_.U, fields_.W, config_.eos});
  } else if (dim == 2) {
    parallel_for_vectorised("gas::conserved_to_primitive", cells,
                            gas::OneGasConservedToPrimitive<2>{fields_.U, fields_.W, config_.eos});
  } else {
    parallel_for_vectorised("gas::conserved_to_primitive", cells,
                            gas::OneGasConservedToPrimitive<3>{fields_.U, fields_.W, config_.eos});
  }
}

// The gas part of the ghosts of every nonreflecting face, after the mesh's
// zero-gradient fill.
void Simulation::fill_nonreflecting_ghosts() {
  const BlockGrid& g = mesh_.grid();
  for (int d = 0; d < g.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      if (config_.boundary.kind[d][side] != BoundaryKind::NonReflecting || g.num_blocks() == 0) continue;
      NonReflectingGhosts k{fields_.U, layout_, g, mesh_.geometry(), config_.eos, config_.species,
                            config_.granular.bins, config_.nonreflecting_target[2 * d + side], config_.initial.hydrostatic};
      k.d = d;
      k.side = side;
      k.relaxation_per_length = config_.nonreflecting_relaxation / (g.upper[d] - g.lower[d]);
      const int a0 = d == 0 ? 1 : 0, a1 = d == 2 ? 1 : 2;
      Kokkos::parallel_for("gas::nonreflecting_ghosts",
                           Kokkos::MDRangePolicy<Kokkos::Rank<3>>({0, 0, 0}, {g.num_blocks(), g.extent(a1), g.extent(a0)}),
                           k);
    }
}

void Simulation::update_primitives() {
  if (!primitives_current_) fill_ghosts_and_primitives();
}

double Simulation::max_signal_rate() {
  update_primitives();
  if (rate_current_) return signal_rate_;
  double rate = 0;
  const CellRange interior = interior_range(mesh_.grid());
  if (!granular() && !layout_.multigas()) {
    const int dim = mesh_.grid().dim;
    const auto& W = fields_.W;
    const auto& geom = mesh_.geometry();
    if (dim == 1) rate = parallel_max_vectorised("numerics::max_signal_rate", interior, OneGasSignalRate<1>{W, geom, config_.eos});
    if (dim == 2) rate = parallel_max_vectorised("numerics::max_signal_rate", interior, OneGasSignalRate<2>{W, geom, config_.eos});
    if (dim == 3) rate = parallel_max_vectorised("numerics::max_signal_rate", interior, OneGasSignalRate<3>{W, geom, config_.eos});
  } else {
    rate = granular_signal_rate("numerics::max_signal_rate", interior, fields_.W, fields_.C, layout_,
                                mesh_.geometry(), config_.eos, model_.dense);
  }
  // A NaN rate has no place in a maximum over ranks (MPI_MAX leaves it
  // undefined, and ranks could then disagree): it is non-physical.
  if (!(rate < kNonPhysicalRate)) rate = kNonPhysicalRate;
  signal_rate_ = Communicator::max(rate);
  rate_current_ = true;
  return signal_rate_;
}

double Simulation::stable_dt() {
  require_admissible();
  double dt = config_.cfl / max_signal_rate();
  if (config_.dt_max > 0 && dt > config_.dt_max) dt = config_.dt_max;
  return dt;
}

void Simulation::require_admissible() {
  if (!(max_signal_rate() < kNonPhysicalRate)) throw RunError(describe_nonphysical_cell());
}

// Only on failure, on every rank: the lowest rank with an offending cell
// names its first one.
std::string Simulation::describe_nonphysical_cell() const {
  const std::string here = first_nonphysical_cell();
  const int from = Communicator::first_rank_where(!here.empty());
  if (from < 0)
    return "non-physical state at step " + std::to_string(step_) + ", t = " + std::to_string(time_) +
           " s (a signal speed overflows)";
  return Communicator::broadcast(here, from);
}

// This rank's first offending cell, on the host; empty if none.
std::string Simulation::first_nonphysical_cell() const {
  const auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.W);
  const auto C = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.C);
  const BlockGrid& g = mesh_.grid();
  const VariableLayout& v = layout_;
  std::ostringstream msg;
  msg << "non-physical state at step " << step_ << ", t = " << time_ << " s";
  for (int b = 0; b < g.num_blocks(); ++b)
    for (int k = g.ghosts(2); k < g.ghosts(2) + g.cells[2]; ++k)
      for (int j = g.ghosts(1); j < g.ghosts(1) + g.cells[1]; ++j)
        for (int i = g.ghosts(0); i < g.ghosts(0) + g.cells[0]; ++i) {
          int bin;
          const Violation why = first_violation(W, C, v, b, k, j, i, bin);
          if (why == Violation::None) continue;
          const BlockBox& box = mesh_.stored_box(b);
          msg << " in the cell at (";
          for (int d = 0; d < g.dim; ++d) msg << (d ? ", " : "") << box.center(d, d == 0 ? i : d == 1 ? j : k, g.ghosts(d));
          msg << ") m: " << (bin >= 0 ? "bin" + std::to_string(bin + 1) + " " : std::string()) << describe(why)
              << "; gas rho = " << W(b, v.prim_density(), k, j, i) << " kg/m^3, p = " << W(b, v.prim_pressure(), k, j, i)
              << " Pa";
          for (int l = 0; l < v.nbins; ++l)
            msg << ", bin" << l + 1 << " alpha = " << W(b, v.prim_alpha(l), k, j, i)
                << " Theta = " << W(b, v.prim_theta(l), k, j, i) << " T = " << W(b, v.prim_temperature(l), k, j, i);
          msg << " (try a smaller numerics.cfl)";
          return msg.str();
        }
  return std::string();
}

template <int DIR>
void Simulation::face_fluxes() {
  const auto& c = config_;
  const auto faces = interior_faces(mesh_.grid(), DIR);
  static const char* gas_names[3] = {"gas::hllc_flux_x", "gas::hllc_flux_y", "gas::hllc_flux_z"};
  const bool multigas = layout_.multigas();
  if (!granular()) {
    if (multigas)
      Kokkos::parallel_for(gas_names[DIR], faces,
                           gas::GasFaceFlux<DIR, false, true>{fields_.W, fields_.flux[DIR], fields_.A[DIR], layout_, c.eos,
                                                              c.muscl, c.reconstruction});
    else
      gas::OneGasFaceFluxLauncher<DIR, false>(fields_.W, fields_.flux[DIR], fields_.A[DIR], layout_, c.eos)(
          gas_names[DIR], interior_face_range(mesh_.grid(), DIR), c.reconstruction, c.muscl);
    take_fine_face_flux(fields_.flux[DIR], mesh_, DIR, "mesh::coarse_fine_flux");
    if (layout_.multigas()) take_fine_face_flux(fields_.A[DIR], mesh_, DIR, "mesh::coarse_fine_face_values");
    return;
  }
  static const char* bin_names[3] = {"granular::ausm_flux_x", "granular::ausm_flux_y", "granular::ausm_flux_z"};
  static const char* mix_names[3] = {"gas::hllc_flux_multiphase_x", "gas::hllc_flux_multiphase_y",
                                     "gas::hllc_flux_multiphase_z"};
  bin_face_fluxes(bin_names[DIR], DIR, interior_face_range(mesh_.grid(), DIR), fields_.W, fields_.C, fields_.flux[DIR],
                  fields_.A[DIR], layout_, model_, c.reconstruction, c.muscl);
  if (multigas)
    Kokkos::parallel_for(mix_names[DIR], faces,
                         gas::GasFaceFlux<DIR, true, true>{fields_.W, fields_.flux[DIR], fields_.A[DIR], layout_, c.eos,
                                                           c.muscl, c.reconstruction});
  else
    gas::OneGasFaceFluxLauncher<DIR, true>(fields_.W, fields_.flux[DIR], fields_.A[DIR], layout_, c.eos)(
        mix_names[DIR], interior_face_range(mesh_.grid(), DIR), c.reconstruction, c.muscl);
  take_fine_face_flux(fields_.flux[DIR], mesh_, DIR, "mesh::coarse_fine_flux");
  take_fine_face_flux(fields_.A[DIR], mesh_, DIR, "mesh::coarse_fine_face_values");
}

void Simulation::compute_rhs() {
  update_primitives();
  const BlockGrid& g = mesh_.grid();
  const bool curved = is_curvilinear(g.geometry);
  face_fluxes<0>();
  if (g.dim > 1) face_fluxes<1>();
  if (g.dim > 2) face_fluxes<2>();
  const auto interior = interior_cells(g);
  const int nc = layout_.num_conserved();
  const auto& F = fields_.flux;
  if (curved)
    parallel_for_components("numerics::flux_divergence_curvilinear", interior_range(g), nc,
                            FluxDivergence<true>{F[0], F[1], F[2], fields_.dU, g, mesh_.geometry(), nc});
  else
    parallel_for_components("numerics::flux_divergence", interior_range(g), nc,
                            FluxDivergence<false>{F[0], F[1], F[2], fields_.dU, g, mesh_.geometry(), nc});
  if (curved && !granular())
    Kokkos::parallel_for("gas::hoop_pressure", interior, gas::GasHoopPressure{fields_.W, fields_.dU, layout_, mesh_.geometry()});
  if (granular()) {
    const auto& A = fields_.A;
    nonconservative_terms(curved ? "granular::nonconservative_terms_curvilinear" : "granular::nonconservative_terms",
                          interior_range(g), curved, fields_.W, fields_.C, A[0], A[1], A[2], fields_.dU, layout_,
                          mesh_.geometry());
    if (curved)
      Kokkos::parallel_for("granular::hoop_pressure", interior,
                           BinHoopPressure{fields_.C, fields_.dU, layout_, mesh_.geometry()});
  }
  if (layout_.multigas()) {
    const auto& A = fields_.A;
    if (curved)
      Kokkos::parallel_for("gas::energy_factor_advection_curvilinear", interior,
                           gas::GasEnergyFactorAdvection<true>{fields_.W, A[0], A[1], A[2], fields_.dU, layout_,
                                                               mesh_.geometry()});
    else
      Kokkos::parallel_for("gas::energy_factor_advection", interior,
                           gas::GasEnergyFactorAdvection<false>{fields_.W, A[0], A[1], A[2], fields_.dU, layout_,
                                                                mesh_.geometry()});
  }
  if (granular() && config_.granular.lift)
    lift_force("granular::lift", interior_range(g), fields_.W, fields_.dU, layout_, mesh_.geometry(),
               config_.granular.lift_coefficient);
  if (config_.granular.gravity_on) {
    GravityForce gravity{fields_.U, fields_.dU, layout_};
    for (int d = 0; d < 3; ++d) gravity.g[d] = config_.granular.gravity[d];
    Kokkos::parallel_for("coupling::gravity", interior, gravity);
  }
}

void Simulation::advance(double dt) {
  const int nc = layout_.num_conserved();
  // `kept`: the share of what a clip adds to this stage's U that survives
  // into the step's result (the later stages' weights on U), so that
  // clipped_mass is the mass the step added, not the sum over stages.
  auto combine = [&](FieldView out, FieldView x, double a, double b, double c, double kept) {
    parallel_for_components("numerics::rk_stage", interior_range(mesh_.grid()), nc,
                            LinearCombination{out, x, fields_.dU, a, b, c * dt, nc});
    primitives_current_ = false;
    if (granular() && out == fields_.U) {
      const double clipped = clip_negative_bin_mass("granular::clip_negative_mass", interior_range(mesh_.grid()),
                                                    fields_.U, layout_, mesh_.geometry());
      clipped_mass_ += kept * Communicator::sum(clipped);
    }
  };
  if (granular()) apply_sources(0.5 * dt, true);
  Kokkos::deep_copy(fields_.U0, fields_.U);
  if (config_.integrator == Integrator::SspRk3) {
    // Shu-Osher form of the optimal three-stage SSP scheme.
    const double coef[3][3] = {{1.0, 0.0, 1.0}, {0.75, 0.25, 0.25}, {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}};
    const double kept[3] = {0.25 * 2.0 / 3.0, 2.0 / 3.0, 1.0};
    for (int stage = 0; stage < 3; ++stage) {
      compute_rhs();
      combine(fields_.U, fields_.U0, coef[stage][0], coef[stage][1], coef[stage][2], kept[stage]);
    }
  } else {
    // Classical RK4: Uacc gathers the weighted stage derivatives.
    // The intermediate states restart from U0, so only the last clip stays.
    compute_rhs();
    combine(fields_.Uacc, fields_.U0, 1.0, 0.0, 1.0 / 6.0, 0.0);
    combine(fields_.U, fields_.U0, 1.0, 0.0, 0.5, 0.0);
    compute_rhs();
    combine(fields_.Uacc, fields_.Uacc, 0.0, 1.0, 1.0 / 3.0, 0.0);
    combine(fields_.U, fields_.U0, 1.0, 0.0, 0.5, 0.0);
    compute_rhs();
    combine(fields_.Uacc, fields_.Uacc, 0.0, 1.0, 1.0 / 3.0, 0.0);
    combine(fields_.U, fields_.U0, 1.0, 0.0, 1.0, 0.0);
    compute_rhs();
    combine(fields_.U, fields_.Uacc, 1.0, 0.0, 1.0 / 6.0, 1.0);
  }
  if (granular()) apply_sources(0.5 * dt, false);
  time_ += dt;
  ++step_;
}

// Half a step of sources before the transport step and half after, in
// mirrored order (S_Theta S_qD | H | S_qD S_Theta): symmetric Strang splitting.
void Simulation::apply_sources(double dt, bool before_transport) {
  granular_sources("granular::sources", interior_range(mesh_.grid()), fields_.U, layout_, config_.eos, config_.species,
                   sources_, dt, before_transport);
  primitives_current_ = false;
}

// Near the packing limit the compaction speed can grow ~100x within one
// step, faster than a time step chosen at its start allows; such a step is
// taken again from its start state with a quarter of the step, up to four
// times. Gas-only runs need no retry (and pay nothing for it).
double Simulation::advance_with_retry(double dt) {
  if (!Communicator::parallel()) return advance_retrying(dt);
  load_meter_.start_step();
  const double taken = advance_retrying(dt);
  Kokkos::fence();
  load_meter_.end_step(mesh_.grid().num_blocks());
  return taken;
}

double Simulation::advance_retrying(double dt) {
  if (!granular()) {
    advance(dt);
    return dt;
  }
  if (backup_.extent(0) != fields_.U.extent(0)) backup_ = make_field("U_backup", mesh_.grid(), layout_.num_conserved());
  Kokkos::deep_copy(backup_, fields_.U);
  const double t0 = time_, clipped0 = clipped_mass_;
  const long step0 = step_;
  for (int attempt = 0; attempt < 5; ++attempt) {
    advance(dt);
    if (max_signal_rate() < kNonPhysicalRate) return dt;
    if (attempt == 4) break;
    Kokkos::deep_copy(fields_.U, backup_);
    time_ = t0;
    step_ = step0;
    clipped_mass_ = clipped0;
    primitives_current_ = false;
    ++retried_steps_;
    dt *= 0.25;
  }
  throw RunError(describe_nonphysical_cell() + " (after retrying the step with dt down to " + std::to_string(dt) +
                 " s)");
}

std::vector<double> Simulation::totals() const {
  std::vector<double> t = conserved_totals(fields_.U, mesh_.grid(), mesh_.geometry(), layout_.num_conserved());
  Communicator::sum(t.data(), static_cast<int>(t.size()));
  return t;
}

std::vector<double> Simulation::conserved_copy() const {
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.U);
  const size_t per_block = host.size() / host.extent(0);
  return std::vector<double>(host.data(), host.data() + per_block * mesh_.grid().num_blocks());
}

void Simulation::restore(const std::vector<double>& U, double time, long step, double clipped_mass,
                         long retried_steps, long regrid_fallback_cells) {
  auto host = Kokkos::create_mirror_view(fields_.U);
  const size_t own = host.size() / host.extent(0) * mesh_.grid().num_blocks();
  if (U.size() != own)
    throw std::invalid_argument("state of " + std::to_string(U.size()) + " values for fields of " +
                                std::to_string(own));
  std::copy(U.begin(), U.end(), host.data());
  Kokkos::deep_copy(fields_.U, host);
  time_ = time;
  step_ = step;
  clipped_mass_ = clipped_mass;
  retried_steps_ = retried_steps;
  regrid_fallback_cells_ = regrid_fallback_cells;
  primitives_current_ = false;
  rate_current_ = false;
}

}  // namespace grainshock
