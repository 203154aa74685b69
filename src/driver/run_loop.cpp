#include "grainshock/driver/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "grainshock/core/error.hpp"
#include "grainshock/core/progress.hpp"
#include "grainshock/core/version.hpp"
#include "grainshock/diagnostics/lifting_height.hpp"
#include "grainshock/diagnostics/run_diagnostics.hpp"
#include "grainshock/driver/interrupt.hpp"
#include "grainshock/driver/stall_detector.hpp"
#include "grainshock/io/checkpoint.hpp"
#include "grainshock/io/durable_file.hpp"
#include "grainshock/io/field_descriptions.hpp"
#include "grainshock/io/hdf5_writer.hpp"
#include "grainshock/io/history_csv.hpp"
#include "grainshock/io/xdmf_writer.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock {

namespace {

std::string snapshot_name(const std::string& base, int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ".%05d.h5", index);
  return base + buf;
}

// Writes the deck a run used (overrides applied, defaults filled) beside its output.
void echo_deck(const std::string& path, const Deck& deck) {
  std::string text = "# resolved deck of " + deck.file();
  for (const auto& o : deck.overrides()) text += " " + o;
  write_file_durably(path, text + "\n" + deck.resolved_yaml(), "deck echo");
}

// name,units,description of every history.csv column, for tools and readers.
std::string history_column_table(const std::vector<std::string>& columns, int dim) {
  std::string table = "name,units,description\n";
  std::vector<std::string> all = {"step", "time", "dt"};
  all.insert(all.end(), columns.begin(), columns.end());
  for (const auto& c : all) {
    const Described d = describe_history_column(c, dim);
    table += c + "," + d.units + ",\"" + d.description + "\"\n";
  }
  return table;
}

// A step planned to end within this fraction of itself past a target is
// stretched to end exactly on it, so that no sliver step follows.
constexpr double kTargetSnap = 1e-6;

std::string signal_name(int s) { return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : std::to_string(s); }

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g s", t);
  return buf;
}

std::string lifting_name(const std::string& base, int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ".lifting.%05d.csv", index);
  return base + buf;
}

// Removes the snapshots (and their lifting tables) numbered `first` and
// later: a continued run writes them again.
void remove_snapshots_from(const std::string& dir, const std::string& basename, int first) {
  for (int n = first;; ++n) {
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(dir) / lifting_name(basename, n), ec);
    if (!std::filesystem::remove(std::filesystem::path(dir) / snapshot_name(basename, n), ec)) break;
  }
}

}  // namespace

std::string checkpoint_path(const OutputConfig& oc) {
  return (std::filesystem::path(oc.dir) / (oc.basename + ".checkpoint")).string();
}

RunSummary run_to_end(Simulation& sim, const Deck& deck, bool show_progress, const RunProgress* resume) {
  const RunConfig& cfg = sim.config();
  const OutputConfig& oc = cfg.output;
  const std::string base = (std::filesystem::path(oc.dir) / oc.basename).string();
  // Rank 0 writes every file; the others take part in gathering what it writes.
  write_on_root([&]() {
    std::error_code ec;
    std::filesystem::create_directories(oc.dir, ec);
    if (ec) throw RunError("cannot create output directory '" + oc.dir + "': " + ec.message());
    const auto stale = remove_stale_temporaries(oc.dir);
    if (!stale.empty())
      std::fprintf(stderr, "grainshock: removed %zu temporary file(s) left in %s by an interrupted run (e.g. %s)\n",
                   stale.size(), oc.dir.c_str(), stale.front().c_str());
    echo_deck(base + (resume ? ".restart.deck.yaml" : ".deck.yaml"), deck);
  });
  show_progress = show_progress && Communicator::root();

  RunMetadata meta{deck.resolved_yaml(), version()};
  XdmfIndex xdmf(base + ".xdmf", resume ? resume->xdmf_entries : std::vector<std::string>{});
  auto record = [&]() { return history_row(sim, oc.edge_alpha, oc.shock_alpha).values; };
  const HistoryRow initial = history_row(sim, oc.edge_alpha, oc.shock_alpha);  // its names are the columns
  const std::vector<std::string>& columns = initial.names;
  const std::string history_path = (std::filesystem::path(oc.dir) / "history.csv").string();
  std::unique_ptr<HistoryCsv> history;
  write_on_root([&]() {
    history = resume ? std::make_unique<HistoryCsv>(history_path, resume->history_bytes)
                     : std::make_unique<HistoryCsv>(history_path, columns);
    if (resume) remove_snapshots_from(oc.dir, oc.basename, resume->outputs);
    write_file_durably((std::filesystem::path(oc.dir) / "history.columns.csv").string(),
                       history_column_table(columns, measured_dimensions(cfg.grid)), "history column table");
  });
  auto append_history = [&](double dt, const std::vector<double>& values) {
    write_on_root([&]() { history->append(sim.step(), sim.time(), dt, values); });
  };
  RunSummary summary;
  summary.output_dir = oc.dir;
  summary.outputs = resume ? resume->outputs : 0;
  std::string last_written = summary.outputs ? snapshot_name(oc.basename, summary.outputs - 1) : "none";

  // Nothing is written from a state that has not passed the admissibility check.
  auto write_output = [&]() {
    sim.require_admissible();
    const Snapshot snap = take_snapshot(sim);
    const std::string name = snapshot_name(oc.basename, summary.outputs);
    // Every rank writes its blocks (parallel HDF5 with several ranks).
    write_hdf5_snapshot((std::filesystem::path(oc.dir) / name).string(), snap, meta);
    // The lifting table reads the whole mesh: rank 0 gathers it.
    const Snapshot whole = oc.lifting ? gather_snapshot(snap) : Snapshot();
    write_on_root([&]() {
    if (oc.lifting) {
      LiftingSettings ls;
      ls.layer_top = oc.lifting_layer_top;
      ls.edge_alpha = oc.edge_alpha;
      ls.ambient_pressure = cfg.initial.background.gas.p;
      ls.shock_fraction = oc.lifting_shock_fraction;
      write_file_durably((std::filesystem::path(oc.dir) / lifting_name(oc.basename, summary.outputs)).string(),
                         lifting_csv_header(cfg.granular.names) + lifting_csv_rows(lifting_profile(whole, ls)),
                         "lifting-height table");
    }
    xdmf.add(name, snap);
    });
    last_written = name;
    ++summary.outputs;
  };
  double next_output = resume ? resume->next_output : (oc.dt > 0 ? sim.time() + oc.dt : cfg.t_end);
  double last_output_time = resume ? resume->last_output_time : sim.time();
  long last_history_step = resume ? resume->last_history_step : sim.step();
  const std::string checkpoint_file = checkpoint_path(oc);
  // The checkpoint records the loop's progress as of now, so that the run
  // it restarts writes what this one would have written next.
  auto write_checkpoint_now = [&]() {
    RunProgress p;
    p.outputs = summary.outputs;
    p.next_output = next_output;
    p.last_output_time = last_output_time;
    p.last_history_step = last_history_step;
    p.history_bytes = history ? history->bytes() : 0;
    p.xdmf_entries = xdmf.entries();
    write_checkpoint(checkpoint_file, sim, deck.resolved_yaml(), p);
    summary.checkpoint = checkpoint_file;
  };
  auto restart_hint = [&]() { return "; continue with: grainshock --restart " + checkpoint_file; };
  auto stop_if_interrupted = [&]() {
    if (const int s = static_cast<int>(Communicator::max(static_cast<double>(pending_interrupt())))) {
      write_checkpoint_now();
      // The last snapshot is not part of the checkpoint's progress: a
      // continued run replaces it with what an uninterrupted one writes.
      write_output();
      throw Interrupted(s, "interrupted by " + signal_name(s) + " at step " + std::to_string(sim.step()) +
                               ", t = " + seconds(sim.time()) + "; the output written so far is complete (" +
                               std::to_string(summary.outputs) + " snapshot(s), the last " + last_written +
                               "), history.csv ends at a whole row, and the checkpoint is " + checkpoint_file +
                               restart_hint());
    }
  };
  double next_checkpoint = oc.checkpoint_dt > 0 ? (std::floor(sim.time() / oc.checkpoint_dt) + 1) * oc.checkpoint_dt
                                                : 0;
  auto checkpoint_due = [&]() {
    bool due = oc.checkpoint_every > 0 && sim.step() % oc.checkpoint_every == 0;
    if (oc.checkpoint_dt > 0 && sim.time() >= next_checkpoint) {
      due = true;
      while (next_checkpoint <= sim.time()) next_checkpoint += oc.checkpoint_dt;
    }
    return due;
  };

  const auto start = std::chrono::steady_clock::now();
  ProgressReporter progress(cfg.t_end, oc.log_every, stdout);
  double cell_updates = 0;
  if (!resume) {
    write_output();
    append_history(0.0, initial.values);
  }
  const long first_step = sim.step();
  StallDetector stall;
  double dt = 0;
  double slowest_step = 0;
  while (sim.time() < cfg.t_end && (cfg.max_steps == 0 || sim.step() - first_step < cfg.max_steps)) {
    stop_if_interrupted();
    const auto step_start = std::chrono::steady_clock::now();
    const double planned = sim.stable_dt();
    const double target = std::min(next_output, cfg.t_end);
    const double t0 = sim.time();
    const bool reaches_target = t0 + planned * (1 + kTargetSnap) >= target;
    cell_updates += static_cast<double>(sim.mesh().global_cells());
    dt = sim.advance_with_retry(reaches_target ? target - t0 : planned);
    // A retried step is shorter and no longer ends on the target.
    if (reaches_target && dt == target - t0) sim.set_time(target, sim.step());
    sim.require_admissible();
    sim.regrid_if_due();
    const std::string stalled = stall.observe(t0, sim.time(), dt, cfg.t_end);
    if (sim.step() % oc.history_every == 0 || !stalled.empty()) {
      append_history(dt, record());
      last_history_step = sim.step();
    }
    if (!stalled.empty()) {
      write_output();
      throw RunError(stalled + " (the state at t = " + seconds(sim.time()) + " is in " + last_written + ")");
    }
    if (sim.time() >= next_output && sim.time() < cfg.t_end) {
      write_output();
      last_output_time = sim.time();
      next_output += oc.dt > 0 ? oc.dt : cfg.t_end;
    }
    if (checkpoint_due() && sim.time() < cfg.t_end) write_checkpoint_now();
    if (show_progress) progress.update(sim.step(), sim.time(), dt, cell_updates);
    // Stop while one more step (twice the slowest so far) still fits.
    const auto now = std::chrono::steady_clock::now();
    slowest_step = std::max(slowest_step, std::chrono::duration<double>(now - step_start).count());
    if (cfg.wall_time > 0 && sim.time() < cfg.t_end &&
        Communicator::any(std::chrono::duration<double>(now - start).count() + 2 * slowest_step >= cfg.wall_time)) {
      write_checkpoint_now();
      summary.stopped_at_wall_time = true;
      break;
    }
  }
  if (!summary.stopped_at_wall_time) {
    if (sim.time() != last_output_time) {
      write_output();
      last_output_time = sim.time();
      // As the loop would have, had t_end been later.
      if (oc.dt > 0)
        while (next_output <= sim.time()) next_output += oc.dt;
      else
        next_output = std::numeric_limits<double>::infinity();
    }
    // A checkpoint at the end lets the run be extended (--restart with a
    // later t_end); it is taken before the closing history row, which a run
    // going on past this time would not have written.
    if (oc.checkpoint_dt > 0 || oc.checkpoint_every > 0) write_checkpoint_now();
    if (last_history_step != sim.step()) append_history(dt, record());
  }
  if (show_progress) progress.finish(sim.step(), sim.time(), dt, cell_updates);

  summary.steps = sim.step() - first_step;
  summary.time = sim.time();
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.cell_updates_per_second =
      summary.wall_seconds > 0 ? cell_updates / summary.wall_seconds : 0;
  summary.cell_updates = cell_updates;
  return summary;
}

}  // namespace grainshock
