#pragma once
// The output directory of a run: templates that make it unique per run, and
// the rule that one run never silently mixes its files with another's.
#include <functional>
#include <string>
#include <vector>

namespace grainshock {

// Expands "{timestamp}" (local time, YYYYmmdd-HHMMSS) and "{KEY}" (the value
// of deck key KEY, e.g. {granular.bins[0].diameter}, through `lookup`) in an
// output.dir template; substituted text keeps only [A-Za-z0-9._+-]. Throws
// std::invalid_argument naming a key `lookup` does not know.
std::string expand_output_dir(const std::string& pattern, const std::function<std::string(const std::string&)>& lookup);

// Files in `dir` that a grainshock run writes (snapshots, XDMF, history.csv,
// deck echoes); not the *.tmp leftovers of a killed run.
std::vector<std::string> run_files_in(const std::string& dir);

// Removes what run_files_in lists (and *.tmp leftovers); other files stay.
void clear_run_files(const std::string& dir);

}  // namespace grainshock
