#include "grainshock/io/snapshot.hpp"

#include "grainshock/diagnostics/force_budget.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock {

std::vector<std::string> snapshot_field_names(const VariableLayout& v, const std::vector<std::string>& species) {
  const char* vel[3] = {"gas.u", "gas.v", "gas.w"};
  const char* bvel[3] = {".u", ".v", ".w"};
  std::vector<std::string> names = {"gas.rho"};
  for (int d = 0; d < v.dim; ++d) names.push_back(vel[d]);
  names.push_back("gas.p");
  names.push_back("gas.T");
  if (v.multigas()) {
    for (int sp = 0; sp < v.nspecies; ++sp) names.push_back("gas.Y_" + species.at(sp));
    names.push_back("gas.gamma");
  }
  for (int l = 0; l < v.nbins; ++l) {
    const std::string b = "bin" + std::to_string(l + 1);
    names.push_back(b + ".alpha");
    for (int d = 0; d < v.dim; ++d) names.push_back(b + bvel[d]);
    for (const char* f : {".theta", ".T", ".p_s", ".p_fric"}) names.push_back(b + f);
  }
  if (v.nbins > 0) names.push_back("solid.alpha_total");
  return names;
}

namespace {

// binN.accel_TERM_AXIS for every bin, term and axis (diagnostics/force_budget.hpp).
void append_force_budget(Simulation& sim, Snapshot& s) {
  const VariableLayout& v = sim.layout();
  const BlockGrid& g = sim.grid();
  const auto B = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.force_budget());
  const char* axes[3] = {"x", "y", "z"};
  const size_t per_block = static_cast<size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  const int gx = g.ghosts(0), gy = g.ghosts(1), gz = g.ghosts(2);
  for (int l = 0; l < v.nbins; ++l)
    for (int t = 0; t < kForceTerms; ++t)
      for (int d = 0; d < v.dim; ++d) {
        s.names.push_back("bin" + std::to_string(l + 1) + ".accel_" + force_term_name(t) + "_" + axes[d]);
        std::vector<double> values(per_block * g.num_blocks());
        const int c = force_budget_component(t, l, d, v);
        for (int b = 0; b < g.num_blocks(); ++b)
          for (int k = 0; k < g.cells[2]; ++k)
            for (int j = 0; j < g.cells[1]; ++j)
              for (int i = 0; i < g.cells[0]; ++i)
                values[b * per_block + (static_cast<size_t>(k) * g.cells[1] + j) * g.cells[0] + i] =
                    B(b, c, k + gz, j + gy, i + gx);
        s.values.push_back(std::move(values));
      }
}

}  // namespace

Snapshot take_snapshot(Simulation& sim) {
  sim.update_primitives();
  const BlockGrid& g = sim.grid();
  const VariableLayout& v = sim.layout();
  const auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.fields().W);
  const bool granular = v.nbins > 0;
  const auto C = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.fields().C);
  Snapshot s;
  s.time = sim.time();
  s.step = sim.step();
  s.grid = g;
  s.names = snapshot_field_names(v, sim.config().species_names);
  s.bins = sim.config().granular.bins;
  s.bin_names = sim.config().granular.names;
  const size_t per_block = static_cast<size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  s.values.assign(s.names.size(), std::vector<double>(per_block * g.num_blocks()));
  const auto& eos = sim.config().eos;
  const auto& species = sim.config().species;
  const int gx = g.ghosts(0), gy = g.ghosts(1), gz = g.ghosts(2);
  for (int b = 0; b < g.num_blocks(); ++b)
    for (int k = 0; k < g.cells[2]; ++k)
      for (int j = 0; j < g.cells[1]; ++j)
        for (int i = 0; i < g.cells[0]; ++i) {
          const size_t o = b * per_block + (static_cast<size_t>(k) * g.cells[1] + j) * g.cells[0] + i;
          const int K = k + gz, J = j + gy, I = i + gx;
          const double rho = W(b, v.prim_density(), K, J, I);
          const double p = W(b, v.prim_pressure(), K, J, I);
          size_t f = 0;
          s.values[f++][o] = rho;
          for (int d = 0; d < g.dim; ++d) s.values[f++][o] = W(b, v.prim_velocity(d), K, J, I);
          s.values[f++][o] = p;
          if (v.multigas()) {
            double extra[gas::kMaxSpecies], Y[gas::kMaxSpecies];
            for (int sp = 1; sp < v.nspecies; ++sp) extra[sp - 1] = W(b, v.prim_mass_fraction(sp), K, J, I);
            gas::complete_mass_fractions(v.nspecies, extra, Y);
            const double factor = W(b, v.prim_energy_factor(), K, J, I);
            s.values[f++][o] = p / (rho * gas::mixture_gas_constant(species, Y));
            for (int sp = 0; sp < v.nspecies; ++sp) s.values[f++][o] = Y[sp];
            s.values[f++][o] = 1.0 + 1.0 / factor;
          } else {
            s.values[f++][o] = eos.temperature(rho, p);
          }
          double alpha_total = 0;
          for (int l = 0; l < v.nbins; ++l) {
            const double alpha = W(b, v.prim_alpha(l), K, J, I);
            alpha_total += alpha;
            s.values[f++][o] = alpha;
            for (int d = 0; d < g.dim; ++d) s.values[f++][o] = W(b, v.prim_bin_velocity(l, d), K, J, I);
            s.values[f++][o] = W(b, v.prim_theta(l), K, J, I);
            s.values[f++][o] = W(b, v.prim_temperature(l), K, J, I);
            s.values[f++][o] = C(b, v.closure_solids_pressure(l), K, J, I);
            s.values[f++][o] = C(b, v.closure_friction_pressure(l), K, J, I);
          }
          if (granular) s.values[f++][o] = alpha_total;
        }
  if (sim.layout().force_budget) append_force_budget(sim, s);
  s.grid.nblocks = sim.mesh().num_global_blocks();
  s.grid.nhalo = 0;
  s.boxes = sim.mesh().boxes();
  s.first_block = sim.mesh().first_block();
  s.own_blocks = g.num_blocks();
  return s;
}

Snapshot gather_snapshot(const Snapshot& local) {
  if (!Communicator::parallel()) return local;
  Snapshot s = local;
  // Ranks hold consecutive blocks in rank order.
  for (auto& field : s.values) field = Communicator::gather_to_root(field);
  s.first_block = 0;
  s.own_blocks = Communicator::root() ? s.grid.num_blocks() : 0;
  return s;
}

}  // namespace grainshock
