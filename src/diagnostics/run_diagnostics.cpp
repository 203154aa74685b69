#include "grainshock/diagnostics/run_diagnostics.hpp"

#include <limits>

#include "grainshock/driver/simulation.hpp"
#include "grainshock/mesh/block_reduction.hpp"

namespace grainshock {

HistoryRow history_row(Simulation& sim, double edge_alpha, double shock_alpha) {
  sim.update_primitives();
  const VariableLayout& v = sim.layout();
  const BlockGrid& g = sim.grid();
  const int n = v.num_conserved() + 3 * v.nbins + 2;
  const std::vector<double> r = reduce_in_block_order(
      "diagnostics::mixture_totals", g,
      MixtureDiagnosticsKernel{sim.fields().U, sim.fields().W, sim.geometry(), v, edge_alpha, shock_alpha, n});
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
  if (v.nbins > 0 && shock_alpha > 0) {
    const int f = v.num_conserved() + 3 * v.nbins;
    row.names.insert(row.names.end(), {"granular_shock_radius", "contact_radius"});
    row.values.insert(row.values.end(), {r[f] > -1e299 ? r[f] : nan, r[f + 1] > -1e299 ? -r[f + 1] : nan});
  }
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
