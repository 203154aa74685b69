#include "grainshock/driver/banner.hpp"

#include <Kokkos_Core.hpp>

#include <sstream>

#include "grainshock/core/version.hpp"

namespace grainshock {

namespace {

std::string times(const int* n, int dim) {
  std::string s;
  for (int d = 0; d < dim; ++d) s += (d ? " x " : "") + std::to_string(n[d]);
  return s;
}

}  // namespace

std::string startup_banner(const RunConfig& cfg, const Deck& deck) {
  const BlockGrid& g = cfg.grid;
  int total[3];
  for (int d = 0; d < 3; ++d) total[d] = g.total_cells(d);
  std::ostringstream b;
  b << "grainshock " << version() << "\n"
    << "  deck     " << deck.file();
  for (const auto& o : deck.overrides()) b << " " << o;
  b << "\n  backend  Kokkos " << Kokkos::DefaultExecutionSpace::name() << ", "
    << Kokkos::DefaultExecutionSpace().concurrency() << " thread(s) (set with --kokkos-threads=N or OMP_NUM_THREADS)\n"
    << "  mesh     " << g.dim << "D, " << times(total, g.dim) << " cells in " << times(g.blocks, g.dim)
    << " blocks of " << times(g.cells, g.dim);
  const RefinementConfig& r = cfg.refinement;
  if (r.max_level > 0) {
    int finest[3];
    for (int d = 0; d < 3; ++d) finest[d] = total[d] << (d < g.dim ? r.max_level : 0);
    b << " on level 0; up to " << r.max_level << " more (finest as " << times(finest, g.dim) << "), "
      << r.zones.size() << " zone(s)";
    if (!r.criteria.empty()) b << ", " << r.criteria.size() << " criteria every " << r.every << " steps";
  }
  b << "\n  physics  ";
  if (cfg.granular.bins.n == 0) b << "gas only";
  for (int l = 0; l < cfg.granular.bins.n; ++l) {
    const auto& m = cfg.granular.bins.mat[l];
    b << (l ? ", " : "") << "bin" << l + 1 << " " << cfg.granular.names[l] << " (" << m.diameter * 1e6 << " um, "
      << m.density << " kg/m^3)";
  }
  if (cfg.species.n > 1) {
    b << "\n  gases    ";
    for (int s = 0; s < cfg.species.n; ++s)
      b << (s ? ", " : "") << cfg.species_names[s] << " (gamma " << cfg.species.gamma[s] << ")" << (s ? "" : " default");
    if (cfg.species.conservative_energy_factor) b << "; gamma from the mass fractions (gas.interface: conservative)";
  }
  b << "\n  run      to t = " << cfg.t_end << " s" << (cfg.max_steps ? " or " + std::to_string(cfg.max_steps) + " steps" : "")
    << "\n  output   " << cfg.output.dir << " (" << cfg.output.basename << ".NNNNN.h5 ";
  if (cfg.output.dt > 0) b << "every " << cfg.output.dt << " s)\n";
  else b << "at the start and the end)\n";
  return b.str();
}

}  // namespace grainshock
