#pragma once
// One HDF5 file per output time (layout in the README's output section),
// built in memory and written with write_file_durably, so a full disk or a
// killed run never leaves a torn or half-valid file under the final name.
#include <string>

#include "grainshock/io/snapshot.hpp"

namespace grainshock {

struct RunMetadata {
  std::string deck_yaml;  // resolved deck with overrides applied
  std::string version;
};

void write_hdf5_snapshot(const std::string& path, const Snapshot& snap, const RunMetadata& meta);

}  // namespace grainshock
