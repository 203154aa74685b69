// grainshock DECK.yaml [section.key=value ...] [--check] [--keys]
// grainshock --restart CHECKPOINT.h5 [section.key=value ...]
// mpirun -np N grainshock DECK.yaml ...   (the blocks split over N ranks)
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/core/deck_schema.hpp"
#include "grainshock/core/error.hpp"
#include "grainshock/core/kokkos_arguments.hpp"
#include "grainshock/core/version.hpp"
#include "grainshock/driver/banner.hpp"
#include "grainshock/driver/interrupt.hpp"
#include "grainshock/driver/memory_estimate.hpp"
#include "grainshock/driver/run_loop.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/io/checkpoint.hpp"
#include "grainshock/io/output_dir.hpp"
#include "grainshock/mesh/block_exchange.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace {

// Exit codes: 0 success, 1 run failure, 2 bad input or usage, 128 + N
// stopped by signal N (SIGINT 130, SIGTERM 143).
constexpr int kExitRunError = 1;
constexpr int kExitInputError = 2;

// A failure every rank meets alike (the deck, the numerics' collective
// checks, output on rank 0): rank 0 says it, every rank exits with `code`.
int report(const char* kind, const std::string& message, int code) {
  if (grainshock::Communicator::root()) std::fprintf(stderr, "grainshock: %s: %s\n", kind, message.c_str());
  return code;
}

// A failure only this rank may have met: it says so, and with several
// ranks stops them all (the others would wait for it forever).
int report_and_stop_all(const char* kind, const std::string& message, int code) {
  if (!grainshock::Communicator::parallel()) return report(kind, message, code);
  std::fprintf(stderr, "grainshock: rank %d: %s: %s\n", grainshock::Communicator::rank(), kind, message.c_str());
  std::fflush(stderr);
  grainshock::Communicator::abort_all(code);
}

// The ranks' compute seconds per block-step (driver/load_meter.hpp): equal
// where equal block counts balance the work.
void print_load_balance(const std::vector<double>& per_block_step) {
  double sum = 0, slowest = 0;
  int n = 0, which = 0;
  for (size_t r = 0; r < per_block_step.size(); ++r) {
    if (per_block_step[r] < 0) continue;
    sum += per_block_step[r];
    ++n;
    if (per_block_step[r] > slowest) slowest = per_block_step[r], which = static_cast<int>(r);
  }
  if (n == 0 || !(sum > 0)) return;
  const double mean = sum / n;
  std::printf("grainshock: compute per block-step %.3g ms (mean of the ranks), slowest %.3fx the mean (rank %d)\n",
              1e3 * mean, slowest / mean, which);
}

int run_deck(grainshock::Deck& deck, const grainshock::RunConfig& cfg, const grainshock::Checkpoint* restart,
             const std::string& restart_path) {
  const bool root = grainshock::Communicator::root();
  if (root) std::fputs(grainshock::startup_banner(cfg, deck).c_str(), stdout);
  grainshock::Simulation sim(cfg);
  if (restart) {
    grainshock::restore_checkpoint(sim, *restart, restart_path);
    if (root)
      std::printf("grainshock: continuing from %s at step %ld, t = %.9g s\n", restart_path.c_str(), sim.step(),
                sim.time());
  }
  std::fflush(stdout);
  const auto summary = grainshock::run_to_end(sim, deck, true, restart ? &restart->progress : nullptr);
  const auto& traffic = grainshock::exchange_statistics();
  const double exchange_seconds = grainshock::Communicator::max(traffic.seconds);
  const double exchange_bytes = grainshock::Communicator::sum(static_cast<double>(traffic.bytes_sent));
  const double messages = grainshock::Communicator::sum(static_cast<double>(traffic.messages));
  const std::vector<double> per_block_step =
      grainshock::Communicator::all_gather({sim.load_meter().seconds_per_block_step()});
  if (!root) return 0;
  std::printf("grainshock: %ld steps to t = %.6g s in %.2f s (%.3e cell-updates/s); output in %s\n", summary.steps,
              summary.time, summary.wall_seconds, summary.cell_updates_per_second, summary.output_dir.c_str());
  if (cfg.refinement.max_level > 0)
    std::printf("grainshock: %d blocks (%lld cells) at the end, finest level %d; %ld regrids in %.2f s\n",
                sim.mesh().num_global_blocks(), sim.mesh().global_cells(), sim.mesh().tree().finest_level(), sim.regrids(),
                sim.regrid_seconds());
  if (grainshock::Communicator::parallel())
    std::printf("grainshock: %d ranks; halo exchange %.2f s (slowest rank), %.3g MB in %.0f messages\n",
                grainshock::Communicator::size(), exchange_seconds, exchange_bytes / 1e6, messages);
  if (grainshock::Communicator::parallel()) print_load_balance(per_block_step);
  if (summary.stopped_at_wall_time)
    std::printf("grainshock: stopped at problem.wall_time (%.6g s) before t_end; continue with: grainshock --restart "
                "%s\n",
                cfg.wall_time, summary.checkpoint.c_str());
  return 0;
}

// The deck of a restart: the checkpoint's own, with the command line's
// overrides; those may change anything but the mesh and the bins.
grainshock::Deck restart_deck(const std::string& path, const grainshock::Checkpoint& c,
                              const std::vector<std::string>& overrides) {
  const auto original = grainshock::Deck::from_string(c.deck_yaml, path + " (its deck)");
  auto deck = grainshock::Deck::from_string(c.deck_yaml, path + " (its deck)", overrides);
  for (const char* section : {"mesh", "granular.bins"}) {
    const bool had = original.has(section), has = deck.has(section);
    if (had != has || (had && YAML::Dump(original.node(section)) != YAML::Dump(deck.node(section))))
      throw grainshock::InputError("command line", section,
                                   "a restart cannot change the mesh or the bins; drop that override, or start a new "
                                   "run from a deck");
  }
  return deck;
}

// Kokkos is started only here, and every way a run can fail becomes a
// message and an exit code: nothing escapes to a crash or an abort.
int start_kokkos_and_run(int argc, char** argv, grainshock::Deck& deck, const grainshock::RunConfig& cfg,
                         bool ignore_memory, const grainshock::Checkpoint* restart, const std::string& restart_path) {
  // Kokkos warns without a binding policy; spread threads unless the user chose.
  setenv("OMP_PROC_BIND", "spread", 0);
  setenv("OMP_PLACES", "threads", 0);
  try {
    Kokkos::initialize(argc, argv);
  } catch (const std::exception& e) {
    return report_and_stop_all("error", std::string("cannot start Kokkos: ") + e.what(), kExitRunError);
  }
  // On a GPU the fields live in device memory, known only once Kokkos runs.
  const std::string device_shortfall = grainshock::Communicator::broadcast(
      grainshock::device_memory_shortfall(grainshock::estimate_memory(cfg), grainshock::available_device_memory()), 0);
  if (!device_shortfall.empty() && !ignore_memory) {
    Kokkos::finalize();
    return report("error", deck.file() + ": mesh: " + device_shortfall, kExitInputError);
  }
  int rc = 0;
  try {
    rc = run_deck(deck, cfg, restart, restart_path);
  } catch (const grainshock::InputError& e) {
    rc = report("error", e.what(), kExitInputError);
  } catch (const grainshock::Interrupted& e) {
    rc = report("stopped", e.what(), 128 + e.signal());
  } catch (const grainshock::RunError& e) {
    rc = report("error", e.what(), kExitRunError);
  } catch (const std::bad_alloc&) {
    rc = report_and_stop_all("error", "out of memory while running the deck (see --check for its estimate)",
                             kExitRunError);
  } catch (const std::exception& e) {
    rc = report_and_stop_all("error", e.what(), kExitRunError);
  }
  Kokkos::finalize();
  return rc;
}

}  // namespace

static int run_main(int argc, char** argv) {
  CLI::App app{"grainshock: compressible gas and granular multiphase flow solver"};
  std::string deck_path;
  std::vector<std::string> overrides;
  bool check_only = false, print_keys = false, print_version = false, ignore_memory = false, overwrite = false;
  app.add_option("deck", deck_path, "YAML input deck");
  app.add_option("overrides", overrides, "section.key=value overrides, applied after the deck");
  app.add_flag("--check", check_only, "validate the deck, print it fully resolved, and exit");
  app.add_flag("--keys", print_keys, "print the reference of every deck key (Markdown) and exit");
  app.add_flag("--version", print_version, "print the version and exit");
  app.add_flag("--ignore-memory-limit", ignore_memory,
               "run even where the deck's memory estimate exceeds the memory available");
  bool gpu_aware_mpi = false;
  app.add_flag("--gpu-aware-mpi", gpu_aware_mpi,
               "hand MPI device buffers directly (an MPI built GPU-aware); default: stage messages through host memory");
  app.add_flag("--overwrite", overwrite, "replace the files of an earlier run in output.dir (others are kept)");
  std::string restart_path;
  app.add_option("--restart", restart_path,
                 "continue the run a checkpoint (OUTPUT_DIR/NAME.checkpoint) holds; the positional arguments are "
                 "then overrides of its deck (e.g. problem.t_end=2e-3)");
  app.allow_extras(false);
  // Kokkos consumes its own --kokkos-* arguments first.
  std::vector<char*> app_args;
  std::vector<std::string> kokkos_args;
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]).rfind("--kokkos-", 0) == 0) kokkos_args.push_back(argv[i]);
    else app_args.push_back(argv[i]);
  try {
    app.parse(static_cast<int>(app_args.size()), app_args.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitInputError;
  }
  if (print_version) {
    std::printf("grainshock %s\n", grainshock::version());
    return 0;
  }
  if (print_keys) {
    std::cout << grainshock::deck_reference_markdown();
    return 0;
  }
  if (!restart_path.empty() && !deck_path.empty()) {
    // With --restart every positional argument is an override.
    if (deck_path.find('=') == std::string::npos)
      return report("error", "give a deck or --restart CHECKPOINT, not both ('" + deck_path + "')", kExitInputError);
    overrides.insert(overrides.begin(), deck_path);
    deck_path.clear();
  }
  if (deck_path.empty() && restart_path.empty()) {
    std::fprintf(stderr, "grainshock: no deck given\n%s", app.help().c_str());
    return kExitInputError;
  }
  if (const std::string why = grainshock::check_kokkos_arguments(kokkos_args, std::getenv("OMP_NUM_THREADS"));
      !why.empty())
    return report("error", why, kExitInputError);

  grainshock::Deck deck;
  grainshock::RunConfig cfg;
  grainshock::Checkpoint checkpoint;
  const bool restart = !restart_path.empty();
  try {
    if (restart) {
      checkpoint = grainshock::read_checkpoint(restart_path);
      deck = restart_deck(restart_path, checkpoint, overrides);
    } else {
      deck = grainshock::Deck::load(deck_path, overrides);
    }
    cfg = grainshock::make_run_config(deck);
  } catch (const grainshock::InputError& e) {
    return report("error", e.what(), kExitInputError);
  } catch (const std::exception& e) {
    // A deck that passed validation but still could not be read is a bug; say so.
    return report("internal error", "while reading " + (restart ? restart_path : deck_path) + ": " + e.what(),
                  kExitRunError);
  }
  std::string memory_source;
  const double available = grainshock::available_host_memory(&memory_source);
  const grainshock::MemoryEstimate need = grainshock::estimate_memory(cfg);
  // Rank 0 alone looks at memory and the output directory and tells the
  // others: free memory changes from one moment to the next, and rank 0 may
  // already be writing into output.dir while another rank looks.
  auto refusal = [&]() -> std::string {
    const std::string shortfall = grainshock::memory_shortfall(need, available, memory_source);
    if (!shortfall.empty() && !ignore_memory) return deck_path + ": mesh: " + shortfall;
    // A restart continues the files of its own run.
    if (const auto earlier = grainshock::run_files_in(cfg.output.dir); !earlier.empty() && !restart) {
      if (!overwrite)
        return deck_path + ": output.dir: '" + cfg.output.dir + "' holds the output of an earlier run (" +
               earlier.front() + (earlier.size() > 1 ? " and " + std::to_string(earlier.size() - 1) + " more" : "") +
               "); pass --overwrite to replace it, or make output.dir unique with a template such as "
               "output.dir=out/{name}-{timestamp}";
      if (!check_only) grainshock::clear_run_files(cfg.output.dir);
    }
    return std::string();
  };
  const std::string refused =
      grainshock::Communicator::broadcast(grainshock::Communicator::root() ? refusal() : std::string(), 0);
  if (!refused.empty()) return report("error", refused, kExitInputError);
  if (check_only) {
    if (grainshock::Communicator::root()) std::cout << deck.resolved_yaml() << "# memory: " << grainshock::describe_memory(need, available) << "\n";
    return 0;
  }
  grainshock::set_gpu_aware_mpi(gpu_aware_mpi);
  grainshock::install_interrupt_handlers();
  // Past a file-size limit (ulimit -f) writes fail with EFBIG, which the
  // writers report, instead of the process being killed mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  return start_kokkos_and_run(argc, argv, deck, cfg, ignore_memory, restart ? &checkpoint : nullptr, restart_path);
}

// Under mpirun every rank runs the same deck on its share of the blocks;
// without it the run is one rank and MPI is never started.
int main(int argc, char** argv) {
  grainshock::Communicator::start(&argc, &argv);
  const int rc = run_main(argc, argv);
  grainshock::Communicator::stop();
  return rc;
}
