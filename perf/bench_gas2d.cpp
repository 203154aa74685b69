// Gas-only 2D cell-update rate: a Kelvin-Helmholtz-like shear layer (smooth,
// all faces active) at N x N cells, timed over a fixed number of steps after
// a warm-up. Prints one CSV row: cells,threads,steps,seconds,cell_updates_per_s.
// usage: bench_gas2d [N=256] [steps=20] [block=32] [--kernel-times] [--species K] [--dim 3]
// --species K (K >= 2): K ideal gases, the band holding an equal mix of
// species 2..K and the rest species 1 (the cost of each extra species).
// --dim 3: the same shear layer on N^3 cells in blocks of block^3.
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <string>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/driver/simulation.hpp"
#include "kernel_timer.hpp"

static std::string exact_decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

int main(int argc, char** argv) {
  Kokkos::initialize(argc, argv);
  {
    const int n = argc > 1 ? std::stoi(argv[1]) : 256;
    const int steps = argc > 2 ? std::stoi(argv[2]) : 20;
    const int block = argc > 3 ? std::stoi(argv[3]) : 32;
    bool per_kernel = false;
    int species = 1, dim = 2;
    for (int a = 4; a < argc; ++a) {
      const std::string flag = argv[a];
      if (flag == "--kernel-times") per_kernel = true;
      if (flag == "--species" && a + 1 < argc) species = std::stoi(argv[++a]);
      if (flag == "--dim" && a + 1 < argc) dim = std::stoi(argv[++a]);
    }
    if (dim != 2 && dim != 3) {
      std::fprintf(stderr, "bench_gas2d: --dim %d: expected 2 or 3\n", dim);
      Kokkos::finalize();
      return 2;
    }
    const std::string N = std::to_string(n), B = std::to_string(block);
    const std::string mesh =
        dim == 3 ? "mesh: {dim: 3, cells: [" + N + ", " + N + ", " + N + "], block_cells: [" + B + ", " + B + ", " + B +
                       "], lower: [0, 0, 0], upper: [1, 1, 1]}\n"
                 : "mesh: {dim: 2, cells: [" + N + ", " + N + "], block_cells: [" + B + ", " + B +
                       "], lower: [0, 0], upper: [1, 1]}\n";
    const std::string z_bc = dim == 3 ? ", z_lower: periodic, z_upper: periodic" : "";
    const std::string band = dim == 3 ? "lower: [0, 0.25, 0], upper: [1, 0.75, 1]" : "lower: [0, 0.25], upper: [1, 0.75]";
    std::string gas, band_fractions;
    if (species > 1) {
      gas = "gas:\n  default_species: s1\n  species:\n";
      band_fractions = ", mass_fractions: {";
      for (int s = 1; s <= species; ++s) {
        gas += "    - {name: s" + std::to_string(s) + ", gamma: " + std::to_string(1.4 + 0.05 * (s - 1)) +
               ", molecular_weight: " + std::to_string(0.029 / s) + "}\n";
        if (s > 1)
          band_fractions += (s > 2 ? ", s" : "s") + std::to_string(s) + ": " + exact_decimal(1.0 / (species - 1));
      }
      band_fractions += "}";
    }
    const std::string deck_text =
        "problem: {t_end: 1.0}\n" + mesh +
        "boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic" + z_bc + "}\n" + gas +
        "initial:\n  state: {rho: 1.0, p: 2.5, u: -0.5}\n"
        "  regions:\n    - {shape: box, " + band + ", state: {rho: 2.0, p: 2.5, u: 0.5, v: 0.01" +
        band_fractions + "}}\n";
    grainshock::Deck deck = grainshock::Deck::from_string(deck_text, "bench_gas2d");
    grainshock::Simulation sim(grainshock::make_run_config(deck));
    const double sec = grainshock::perf::time_steps(sim, steps, per_kernel);
    const long long cells = dim == 3 ? 1LL * n * n * n : 1LL * n * n;
    std::printf("%lld,%d,%d,%.6f,%.6e\n", cells, Kokkos::DefaultExecutionSpace::concurrency(), steps, sec,
                static_cast<double>(cells) * steps / sec);
    if (per_kernel) grainshock::perf::print_kernel_times(stdout);
  }
  Kokkos::finalize();
  return 0;
}
