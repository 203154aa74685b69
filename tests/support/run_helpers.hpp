#pragma once
// Runs a deck given as text in-process (no files), for verification tests.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/io/snapshot.hpp"

namespace grainshock::testing {

inline Simulation make_simulation(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  Deck deck = Deck::from_string(yaml, "test-deck", overrides);
  return Simulation(make_run_config(deck));
}

// Steps to t_end (landing on it exactly), regridding as the deck says, as
// the run loop does; `each_step` sees the state after every step. Returns
// the cell updates taken (interior cells summed over steps).
template <class Callback>
double run_to(Simulation& sim, double t_end, Callback each_step) {
  double updates = 0;
  while (sim.time() < t_end * (1 - 1e-13)) {
    double dt = sim.stable_dt();
    if (sim.time() + dt > t_end) dt = t_end - sim.time();
    updates += static_cast<double>(sim.mesh().global_cells());
    sim.advance_with_retry(dt);
    sim.regrid_if_due();
    each_step(sim);
  }
  return updates;
}
inline double run_to(Simulation& sim, double t_end) {
  return run_to(sim, t_end, [](Simulation&) {});
}

// The value of `field` in the cell of snapshot `s` that holds (x, y)
// (whatever its level); NaN outside the mesh.
inline double sample(const Snapshot& s, const std::vector<double>& field, double x, double y = 0) {
  const BlockGrid& g = s.grid;
  const size_t per_block = static_cast<size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  for (size_t b = 0; b < s.boxes.size(); ++b) {
    const BlockBox& box = s.boxes[b];
    const double p[2] = {x, y};
    int idx[2] = {0, 0};
    bool inside = true;
    for (int d = 0; d < g.dim && d < 2; ++d) {
      const double f = (p[d] - box.lower[d]) / box.dx[d];
      inside = inside && f >= 0 && f < g.cells[d];
      idx[d] = inside ? static_cast<int>(f) : 0;
    }
    if (inside) return field[b * per_block + static_cast<size_t>(idx[1]) * g.cells[0] + idx[0]];
  }
  return std::nan("");
}

// Overwrites U, ghosts included, with the mixture state state_at(x, y, z) at
// each cell centre, through the solver's own primitive-to-conserved map; for
// initial conditions no deck region can paint (smooth waves).
template <class StateAt>
void paint_state(Simulation& sim, StateAt state_at) {
  const BlockGrid g = sim.grid();
  const VariableLayout v = sim.layout();
  auto U = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.fields().U);
  double u[kMaxConserved];
  for (int b = 0; b < g.num_blocks(); ++b) {
    const BlockBox& box = sim.mesh().stored_box(b);
    for (int k = 0; k < g.extent(2); ++k)
      for (int j = 0; j < g.extent(1); ++j)
        for (int i = 0; i < g.extent(0); ++i) {
          const MixturePrimitive w =
              state_at(box.center(0, i, g.ghosts(0)), box.center(1, j, g.ghosts(1)), box.center(2, k, g.ghosts(2)));
          mixture_to_conserved(w, v, sim.config().granular.bins, sim.config().species, u);
          for (int c = 0; c < v.num_conserved(); ++c) U(b, c, k, j, i) = u[c];
        }
  }
  Kokkos::deep_copy(sim.fields().U, U);
}

// A dense disc (rho 4, one 50 um bin at alpha 0.05) carried at (2, 1) m/s
// across a periodic unit box; `mesh` is the deck's mesh line ("mesh: {...}").
// Its trailing edge clips bin mass, and on an adaptive mesh its edge moves
// the refined blocks.
inline std::string advected_dusty_disc_deck(const std::string& mesh, double t_end) {
  return "problem: {t_end: " + std::to_string(t_end) + "}\n" + mesh +
         "\n"
         "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}\n"
         "granular:\n"
         "  bins: [{diameter: 50.0e-6, density: 2500.0, cv: 800.0}]\n"
         "initial:\n"
         "  state: {rho: 1.0, p: 2.5, u: 2.0, v: 1.0}\n"
         "  regions:\n"
         "    - {shape: sphere, center: [0.3, 0.4], radius: 0.12,\n"
         "       state: {rho: 4.0, p: 2.5, u: 2.0, v: 1.0, bins: [{alpha: 0.05, u: 2.0, v: 1.0}]}}\n";
}

inline int field_index(const Snapshot& s, const std::string& name) {
  for (size_t f = 0; f < s.names.size(); ++f)
    if (s.names[f] == name) return static_cast<int>(f);
  return -1;
}

// The values of one snapshot field; throws where the snapshot has no such field.
inline const std::vector<double>& field_values(const Snapshot& s, const std::string& name) {
  const int f = field_index(s, name);
  if (f < 0) throw std::runtime_error("no snapshot field " + name);
  return s.values[f];
}

// Cell-centre coordinate along d of flat interior index o of a snapshot.
inline double snapshot_center(const Snapshot& s, size_t o, int d) {
  const BlockGrid& g = s.grid;
  const size_t per_block = static_cast<size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  const int b = static_cast<int>(o / per_block);
  size_t r = o % per_block;
  const int idx[3] = {static_cast<int>(r % g.cells[0]), static_cast<int>((r / g.cells[0]) % g.cells[1]),
                      static_cast<int>(r / (static_cast<size_t>(g.cells[0]) * g.cells[1]))};
  return s.boxes[b].center(d, idx[d], 0);
}

// Mean of a field over the cells whose centre x lies in [x0, x1] (1D).
inline double window_mean(const Snapshot& s, const std::string& name, double x0, double x1) {
  const auto& v = field_values(s, name);
  double sum = 0;
  int n = 0;
  for (size_t o = 0; o < v.size(); ++o) {
    const double x = snapshot_center(s, o, 0);
    if (x >= x0 && x <= x1) sum += v[o], ++n;
  }
  return n ? sum / n : std::nan("");
}

// L1 norm (mean absolute difference) of a field against f(x, y, z).
template <class Exact>
double l1_error(const Snapshot& s, const std::string& field, Exact exact) {
  const int f = field_index(s, field);
  double sum = 0, volume = 0;
  const size_t n = s.values[f].size();
  const size_t per_block = static_cast<size_t>(s.grid.cells[0]) * s.grid.cells[1] * s.grid.cells[2];
  for (size_t o = 0; o < n; ++o) {
    const double x = snapshot_center(s, o, 0), y = snapshot_center(s, o, 1), z = snapshot_center(s, o, 2);
    double v = 1;  // the cell's (planar) volume: blocks of different levels weigh by their size
    for (int d = 0; d < s.grid.dim; ++d) v *= s.boxes[o / per_block].dx[d];
    sum += v * std::fabs(s.values[f][o] - exact(x, y, z));
    volume += v;
  }
  return sum / volume;
}

}  // namespace grainshock::testing
