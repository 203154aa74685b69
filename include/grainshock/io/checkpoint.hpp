#pragma once
// Checkpoints: the whole run state, written atomically (a temporary beside
// the file, fsync, rename: the previous checkpoint stays valid until the new
// one is complete) and read back so that a restarted run continues bit for
// bit as if it had never stopped. One HDF5 file:
//   attributes  format, version, time, step, clipped_mass, retried_steps,
//               and the run loop's progress (outputs, next_output, ...)
//   /deck       the resolved deck (YAML)
//   /tree       each block's level and logical location (AMR-ready)
//   /state/U    every conserved variable of every block, ghosts included
//   /xdmf       the XDMF index entries of the snapshots written so far
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "grainshock/driver/simulation.hpp"

namespace grainshock {

// What the run loop needs to go on where it stopped.
struct RunProgress {
  int outputs = 0;                 // snapshots written (the next one's index)
  double next_output = 0;          // simulated time of the next snapshot
  double last_output_time = 0;
  long last_history_step = 0;
  long long history_bytes = 0;     // length of history.csv at the checkpoint
  std::vector<std::string> xdmf_entries;
};

struct Checkpoint {
  std::string version, deck_yaml;
  double time = 0;
  long step = 0;
  double clipped_mass = 0;
  long retried_steps = 0;
  long regrid_fallback_cells = 0;
  RunProgress progress;
  std::vector<int> level;
  std::vector<std::array<std::int64_t, 3>> location;
  std::array<std::int64_t, 5> extents = {0, 0, 0, 0, 0};  // U: block, component, k, j, i
  std::string path;  // U stays in the file: each rank reads its blocks on restore
};

// Writes the state of `sim` and `progress` to `path` atomically.
void write_checkpoint(const std::string& path, Simulation& sim, const std::string& deck_yaml,
                      const RunProgress& progress);
// Reads a checkpoint; an InputError naming the file and what is wrong where
// it is not a complete checkpoint of this version.
Checkpoint read_checkpoint(const std::string& path);
// Puts the checkpoint's state into `sim`; an InputError where its mesh or
// variables differ from the run's (a deck that changes the mesh).
void restore_checkpoint(Simulation& sim, const Checkpoint& c, const std::string& path);

}  // namespace grainshock
