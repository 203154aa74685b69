#pragma once
// The run's typed configuration, built from a resolved deck. Checks that
// need more than one key (lengths that must match the dimension, cells that
// blocks must divide) are done here, with the deck's file and line.
#include <string>
#include <vector>

#include "grainshock/core/deck.hpp"
#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/boundary.hpp"
#include "grainshock/mesh/refinement_indicator.hpp"
#include "grainshock/numerics/reconstruction.hpp"
#include "grainshock/numerics/runge_kutta.hpp"
#include "grainshock/physics/coupling/mixture_state.hpp"
#include "grainshock/physics/gas/ideal_gas.hpp"
#include "grainshock/physics/granular/friction.hpp"
#include "grainshock/physics/granular/radial_distribution.hpp"
#include "grainshock/problems/initial_conditions.hpp"

namespace grainshock {

struct OutputConfig {
  std::string dir = "output";
  std::string basename = "run";
  double dt = 0;
  long history_every = 10;
  double checkpoint_dt = 0;   // simulated time between checkpoints (0: none)
  long checkpoint_every = 0;  // steps between checkpoints (0: none)
  long log_every = 100;
  double edge_alpha = 5e-5;  // volume fraction marking a cloud edge
  double shock_alpha = 0;    // total solids fraction marking the granular shock front (0: not tracked)
  double contact_alpha = 5e-5;         // at or below it a cell inside the granular shock is in the cavity
  double blast_center[3] = {0, 0, 0};  // where the shock and contact rays start
  std::vector<double> blast_rays;      // 2D: ray directions [degrees from +x towards +y]
  bool ejecta = false;                 // 2D: track the ejecta front above surface_height
  double surface_height = 0;
  bool lifting = false;      // write lifting-height CSVs with each snapshot
  bool force_budget = false;  // snapshots gain each bin's acceleration per momentum term
  double lifting_layer_top = 0, lifting_shock_fraction = 0.05;
};

// The granular model of a run; bins.n == 0 means gas only.
struct GranularConfig {
  BinSet bins;
  std::vector<std::string> names;
  std::vector<std::string> kinds;  // per bin: unmarked, coal or rock
  double alpha_max_single = 0.65;
  double free_surface_alpha = 1e-6;
  granular::RdfModel rdf = granular::RdfModel::Lebowitz;
  bool friction_enabled = true;
  granular::FrictionParams friction;
  bool dense_dissipation = true, dense_modification = true;
  bool dense_dissipation_from_onset = true;  // F only past alpha_c (dense_packing.dissipation_onset: friction)
  bool drag = true, bin_drag = true, heat_transfer = true, pte = true, gravity_on = false;
  double gravity[3] = {0, 0, 0};
  bool lift = false;  // only in 2D/3D: the gas velocity has no curl in 1D
  double lift_coefficient = 0.5;
  double viscosity = 1.8e-5, conductivity = 0.026;
};

// Block AMR: how many levels above the root grid, and where they go.
struct RefinementConfig {
  int max_level = 0;
  struct Zone {
    Region region;  // blocks that overlap it ...
    int level = 0;  // ... are kept at this level at least
  };
  std::vector<Zone> zones;
  // Adaptive criteria (mesh.adapt); none: the mesh keeps its initial tree.
  struct Criterion {
    std::string field;  // gas.rho, gas.p, solid.alpha_total, binN.alpha
    IndicatorMethod method = IndicatorMethod::Loehner;
    double refine = 0.8, derefine = 0.4;
    int max_level = 64;  // refines up to this level and holds blocks there, not finer (deck default: mesh.max_level)
  };
  std::vector<Criterion> criteria;
  long every = 0;  // steps between regrids (0: never)
  int buffer = 2;
};

struct RunConfig {
  std::string name;
  double t_end = 0;
  long max_steps = 0;
  double wall_time = 0;  // wall-clock seconds before a clean stop with a checkpoint (0: none)
  BlockGrid grid;  // the root grid (level 0)
  RefinementConfig refinement;
  BoundarySet boundary;
  MixturePrimitive inflow[6];  // per face 2*d + side, used where boundary is inflow
  MixturePrimitive nonreflecting_target[6];  // per face, used where boundary is nonreflecting
  double nonreflecting_relaxation = 0.25;    // sigma of the entering acoustic wave (NSCBC)
  gas::IdealGas eos;         // the gas; with several species, the default species
  gas::SpeciesSet species;   // gas.species (one entry: the gas above)
  std::vector<std::string> species_names;
  GranularConfig granular;
  Reconstruction reconstruction = Reconstruction::Muscl;
  MusclScheme muscl;
  Integrator integrator = Integrator::SspRk3;
  double cfl = 0.8;
  double dt_max = 0;
  InitialCondition initial;
  OutputConfig output;
};

RunConfig make_run_config(Deck& deck);

}  // namespace grainshock
