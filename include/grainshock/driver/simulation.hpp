#pragma once
// One run's state and its time step: ghost exchange, fluxes, RK stages.
// Output and scheduling live in the run loop (driver/run_loop.hpp).
#include <string>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/driver/load_meter.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/mesh/ghost_fill.hpp"
#include "grainshock/mesh/mesh.hpp"
#include "grainshock/physics/coupling/multiphase_kernels.hpp"
#include "grainshock/physics/coupling/source_kernel.hpp"
#include "grainshock/state/fields.hpp"
#include "grainshock/state/variables.hpp"

namespace grainshock {

class Simulation {
 public:
  explicit Simulation(const RunConfig& config);

  // Largest stable step for the current state (from the CFL condition),
  // limited by dt_max. Throws RunError where a cell is non-physical.
  double stable_dt();
  // Throws RunError, naming the first offending cell, unless every interior
  // cell passes the admissibility check (numerics/admissibility.hpp).
  void require_admissible();
  // Advances the state by dt with the configured Runge-Kutta scheme.
  void advance(double dt);
  // Advances by dt, or (granular runs) by a smaller step where dt led to a
  // non-physical state; returns the step taken. Throws RunError if even
  // dt/256 fails.
  double advance_with_retry(double dt);
  long retried_steps() const { return retried_steps_; }
  // This rank's compute time in its steps (several ranks only; driver/load_meter.hpp).
  const LoadMeter& load_meter() const { return load_meter_; }

  double time() const { return time_; }
  long step() const { return step_; }
  void set_time(double t, long step) { time_ = t; step_ = step; }

  const RunConfig& config() const { return config_; }
  // The blocks' shape; num_blocks() is the number of this rank's blocks.
  const BlockGrid& grid() const { return mesh_.grid(); }
  const Mesh& mesh() const { return mesh_; }
  // Corners, cell sizes, volumes and face areas of every block (mesh/geometry.hpp).
  const BlockGeometry& geometry() const { return mesh_.geometry(); }
  const VariableLayout& layout() const { return layout_; }
  SolutionFields& fields() { return fields_; }

  // Refreshes W (primitives incl. ghosts) from U.
  void update_primitives();
  // Largest signal rate (1/s) of the current state; kNonPhysicalRate if a cell is not physical.
  double max_signal_rate();
  std::vector<double> totals() const;
  // Total bin mass added back where a stage left a bin's mass negative [kg
  // per unit area/length of the inactive dimensions].
  double clipped_mass() const { return clipped_mass_; }

  // Adaptive refinement (mesh.adapt). The flags the criteria and zones give
  // for the current state (driver/refinement.hpp).
  std::vector<int> adaptation_flags();
  // Changes the mesh by one adaptation and moves the state onto it
  // (mesh/regrid_transfer.hpp); false where the tree did not change.
  bool adapt_mesh(const std::vector<int>& flags);
  // After a step: regrids where mesh.adapt.every says one is due.
  bool regrid_if_due();
  long regrids() const { return regrids_; }
  // Wall seconds spent in regrid_if_due (criteria, tree, transfer).
  double regrid_seconds() const { return regrid_seconds_; }
  // Coarse cells whose prolonged children fell back to the coarse state.
  long regrid_fallback_cells() const { return regrid_fallback_cells_; }
  // Rebuilds the mesh as `tree` (a restart) and sizes the fields for it.
  void set_tree(const BlockTree& tree);

  // With output.force_budget: the acceleration each momentum term gives
  // every bin in the current state, interior cells, components as
  // force_budget_component (diagnostics/force_budget.hpp). Uses the step's
  // scratch fields (fluxes, face quantities, dU): call between steps.
  FieldView force_budget();

  // A host copy of this rank's blocks of U (block, component, k, j, i), ghosts included.
  std::vector<double> conserved_copy() const;
  // Continues from a saved state: U as conserved_copy() gave it, the time,
  // the step and the run's counters. Throws std::invalid_argument on a size
  // that does not match this run's fields.
  void restore(const std::vector<double>& U, double time, long step, double clipped_mass, long retried_steps,
               long regrid_fallback_cells = 0);

 private:
  bool granular() const { return layout_.nbins > 0; }
  double advance_retrying(double dt);
  void fill_ghosts_and_primitives();
  void convert_to_primitives(const CellRange& cells, ExchangeInFlight* in_flight);
  void fill_nonreflecting_ghosts();
  template <int DIR>
  void face_fluxes();
  void compute_rhs();
  void apply_sources(double dt, bool before_transport);
  std::string describe_nonphysical_cell() const;
  std::string first_nonphysical_cell() const;
  void paint_initial_state_on_mesh();
  // Refines the initial state where the criteria ask, repainting it on each new mesh.
  void adapt_initial_mesh();

  RunConfig config_;
  VariableLayout layout_;
  GranularModel model_;
  SourceModel sources_;
  Mesh mesh_;
  SolutionFields fields_;
  GhostComponentRules ghost_rules_;
  double time_ = 0;
  long step_ = 0;
  bool primitives_current_ = false;
  bool rate_current_ = false;  // signal_rate_ belongs to the current primitives
  double signal_rate_ = 0;
  double clipped_mass_ = 0;
  long retried_steps_ = 0;
  long regrids_ = 0, regrid_fallback_cells_ = 0;
  double regrid_seconds_ = 0;
  LoadMeter load_meter_;
  FieldView backup_;  // start-of-step state for retries (granular runs only)
};

}  // namespace grainshock
