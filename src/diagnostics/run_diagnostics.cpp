#include "grainshock/diagnostics/run_diagnostics.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "grainshock/diagnostics/blast_rays.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/mesh/block_reduction.hpp"

namespace grainshock {

namespace {

// "granular_shock_radius" in 1D; "granular_shock_radius_-45deg" per 2D ray.
std::string ray_column(const std::string& stem, const RunConfig& cfg, size_t ray) {
  if (cfg.grid.dim == 1) return stem;
  char angle[32];
  std::snprintf(angle, sizeof angle, "_%gdeg", cfg.output.blast_rays.at(ray));
  return stem + angle;
}

// The granular shock and contact radii per ray, then the ejecta height
// (diagnostics/blast_rays.hpp). NaN while a front is not there.
void append_blast_fronts(Simulation& sim, double edge_alpha, double shock_alpha, HistoryRow& row) {
  const RunConfig& cfg = sim.config();
  const VariableLayout& v = sim.layout();
  const bool shock = shock_alpha > 0 && v.dim <= 2, ejecta = cfg.output.ejecta && v.dim == 2;
  if (!shock && !ejecta) return;
  const double deg = kPi / 180.0, nan = std::numeric_limits<double>::quiet_NaN();
  RayOuterFront outer{sim.fields().W, sim.geometry(), v, {}, {}, 0};
  const int nshock = shock ? (v.dim == 1 ? 1 : static_cast<int>(cfg.output.blast_rays.size())) : 0;
  for (int r = 0; r < nshock; ++r) {
    BlastRay& ray = outer.rays[r];
    for (int d = 0; d < v.dim; ++d) ray.origin[d] = cfg.output.blast_center[d];
    if (v.dim == 2) {
      ray.direction[0] = std::cos(cfg.output.blast_rays[r] * deg);
      ray.direction[1] = std::sin(cfg.output.blast_rays[r] * deg);
    }
    outer.above[r] = shock_alpha;
  }
  outer.value_count = nshock;
  if (ejecta) {  // straight up from the surface on the line x = blast_center[0]
    BlastRay& up = outer.rays[outer.value_count];
    up.origin[0] = cfg.output.blast_center[0];
    up.origin[1] = cfg.output.surface_height;
    up.direction[0] = 0;
    up.direction[1] = 1;
    outer.above[outer.value_count++] = edge_alpha;
  }
  const std::vector<double> front = reduce_in_block_order("diagnostics::ray_fronts", sim.grid(), outer);
  if (nshock > 0) {
    RayInnerEdge inner{sim.fields().W, sim.geometry(), v, {}, {}, cfg.output.contact_alpha, nshock};
    for (int r = 0; r < nshock; ++r) {
      inner.rays[r] = outer.rays[r];
      inner.limit[r] = front[r] > -1e299 ? front[r] : -1.0;  // no shock: no contact either
    }
    const std::vector<double> edge = reduce_in_block_order("diagnostics::ray_inner_edges", sim.grid(), inner);
    for (int r = 0; r < nshock; ++r) {
      row.names.push_back(ray_column("granular_shock_radius", cfg, r));
      row.values.push_back(front[r] > -1e299 ? front[r] : nan);
      row.names.push_back(ray_column("contact_radius", cfg, r));
      row.values.push_back(edge[r] > -1e299 ? edge[r] : nan);
    }
  }
  if (ejecta) {
    row.names.push_back("ejecta_height");
    row.values.push_back(front[nshock] > -1e299 ? front[nshock] : 0.0);
  }
}

}  // namespace

HistoryRow history_row(Simulation& sim, double edge_alpha, double shock_alpha) {
  sim.update_primitives();
  const VariableLayout& v = sim.layout();
  const BlockGrid& g = sim.grid();
  const int n = v.num_conserved() + 3 * v.nbins;
  const std::vector<double> r = reduce_in_block_order(
      "diagnostics::mixture_totals", g,
      MixtureDiagnosticsKernel{sim.fields().U, sim.fields().W, sim.geometry(), v, edge_alpha, n});
  const char* axes[3] = {"x", "y", "z"};
  HistoryRow row;
  double mass = r[v.gas_density()], energy = r[v.gas_energy()], momentum[3] = {0, 0, 0};
  for (int d = 0; d < v.dim; ++d) momentum[d] = r[v.gas_momentum(d)];
  for (int l = 0; l < v.nbins; ++l) {
    mass += r[v.bin_density(l)];
    for (int d = 0; d < v.dim; ++d) momentum[d] += r[v.bin_momentum(l, d)];
    energy += r[v.bin_pte(l)] + r[v.bin_internal(l)] + r[v.num_conserved() + l];
  }
  row.names.push_back("mass");
  row.values.push_back(mass);
  for (int d = 0; d < v.dim; ++d) {
    row.names.push_back(std::string("momentum_") + axes[d]);
    row.values.push_back(momentum[d]);
  }
  row.names.push_back("energy");
  row.values.push_back(energy);
  if (v.multigas()) {
    const auto& names = sim.config().species_names;
    double rest = r[v.gas_density()];
    for (int s = 1; s < v.nspecies; ++s) rest -= r[v.gas_species_density(s)];
    for (int s = 0; s < v.nspecies; ++s) {
      row.names.push_back("gas.mass_" + names.at(s));
      row.values.push_back(s == 0 ? rest : r[v.gas_species_density(s)]);
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int l = 0; l < v.nbins; ++l) {
    const std::string b = "bin" + std::to_string(l + 1);
    const double m = r[v.bin_density(l)];
    const double xmin = -r[v.num_conserved() + v.nbins + 2 * l], xmax = r[v.num_conserved() + v.nbins + 2 * l + 1];
    const bool seen = xmax > -1e299;
    row.names.insert(row.names.end(), {b + ".mass", b + ".u_mean", b + ".x_min", b + ".x_max"});
    row.values.insert(row.values.end(),
                      {m, m > 0 ? r[v.bin_momentum(l, 0)] / m : 0.0, seen ? xmin : nan, seen ? xmax : nan});
  }
  if (v.nbins > 0) append_blast_fronts(sim, edge_alpha, shock_alpha, row);
  const RunConfig& cfg = sim.config();
  if (v.nbins > 0 && cfg.output.lifting) {
    const std::vector<double> lifted = reduce_in_block_order(
        "diagnostics::lifted_mass", g,
        LiftedMassKernel{sim.fields().U, sim.geometry(), v, cfg.output.lifting_layer_top, v.nbins});
    double rock = 0, marked = 0;
    bool any_marked = false;
    for (int l = 0; l < v.nbins; ++l) {
      row.names.push_back("bin" + std::to_string(l + 1) + ".lifted_mass");
      row.values.push_back(lifted[l]);
      const std::string& kind = cfg.granular.kinds.at(l);
      if (kind == "unmarked") continue;
      any_marked = true;
      marked += lifted[l];
      if (kind == "rock") rock += lifted[l];
    }
    if (any_marked) {
      row.names.push_back("tic_lifted");
      row.values.push_back(marked > 0 ? rock / marked : nan);
    }
  }
  if (cfg.refinement.max_level > 0) {
    row.names.insert(row.names.end(), {"mesh.blocks", "mesh.cells", "mesh.finest_level"});
    row.values.insert(row.values.end(), {static_cast<double>(sim.mesh().num_global_blocks()), static_cast<double>(sim.mesh().global_cells()),
                                         static_cast<double>(sim.mesh().tree().finest_level())});
  }
  if (!cfg.refinement.criteria.empty()) {
    row.names.push_back("mesh.fallback_cells");
    row.values.push_back(static_cast<double>(sim.regrid_fallback_cells()));
  }
  if (v.nbins > 0) {
    row.names.push_back("solid.clipped_mass");
    row.values.push_back(sim.clipped_mass());
    row.names.push_back("retried_steps");
    row.values.push_back(static_cast<double>(sim.retried_steps()));
  }
  return row;
}

}  // namespace grainshock
