#pragma once
// The time loop: steps to t_end, hitting output times exactly, writing
// HDF5 + XDMF, history.csv and the progress line.
#include <string>

#include "grainshock/core/deck.hpp"
#include "grainshock/driver/simulation.hpp"

namespace grainshock {

struct RunProgress;

struct RunSummary {
  long steps = 0;
  double time = 0;
  int outputs = 0;
  double wall_seconds = 0;
  double cell_updates_per_second = 0;
  double cell_updates = 0;  // interior cells advanced, summed over steps
  std::string output_dir;
  std::string checkpoint;          // the last checkpoint written ("" if none)
  bool stopped_at_wall_time = false;
};

// The checkpoint file of a run's output.
std::string checkpoint_path(const OutputConfig& oc);

// `resume`: the run loop's progress from a checkpoint whose state `sim`
// already holds; the run then goes on as if it had never stopped (history.csv
// cut back to the checkpoint, later snapshots replaced).
RunSummary run_to_end(Simulation& sim, const Deck& deck, bool show_progress = true,
                      const RunProgress* resume = nullptr);

}  // namespace grainshock
