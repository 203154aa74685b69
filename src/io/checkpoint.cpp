#include "grainshock/io/checkpoint.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>

#include "grainshock/core/error.hpp"
#include "grainshock/core/version.hpp"
#include "grainshock/io/durable_file.hpp"
#include "grainshock/parallel/communicator.hpp"
#include "hdf5_util.hpp"

namespace grainshock {

using namespace h5;

namespace {

constexpr const char* kFormat = "grainshock checkpoint 2";  // 2: block levels of an adaptive tree, regrid counter
// XDMF entries are joined with this line (it cannot occur in XML text).
constexpr const char* kEntrySeparator = "\n\x1e\n";

std::string join_entries(const std::vector<std::string>& entries) {
  std::string s;
  for (size_t n = 0; n < entries.size(); ++n) s += (n ? kEntrySeparator : "") + entries[n];
  return s;
}

std::vector<std::string> split_entries(const std::string& s) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  const std::string sep = kEntrySeparator;
  size_t start = 0;
  for (;;) {
    const size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + sep.size();
  }
  return out;
}

// The blocks of the mesh as tree leaves, in slot order.
void block_locations(const Mesh& mesh, std::vector<int>& level, std::vector<std::int64_t>& loc) {
  for (const BlockBox& box : mesh.boxes()) {
    level.push_back(box.level);
    for (int d = 0; d < 3; ++d) loc.push_back(box.lx[d]);
  }
}

}  // namespace

void write_checkpoint(const std::string& path, Simulation& sim, const std::string& deck_yaml,
                      const RunProgress& progress) {
  // Every rank writes its blocks (rows of /state/U in global slot order).
  const std::vector<double> U = sim.conserved_copy();
  const auto& Uv = sim.fields().U;
  const hsize_t total = static_cast<hsize_t>(sim.mesh().num_global_blocks());
  const std::vector<hsize_t> dims = {total, Uv.extent(1), Uv.extent(2), Uv.extent(3), Uv.extent(4)};
  const bool parallel = Communicator::parallel();
  const RowSlab slab = parallel ? RowSlab{total, static_cast<hsize_t>(sim.mesh().first_block()),
                                          static_cast<hsize_t>(sim.grid().num_blocks()), true}
                                : RowSlab::all(total);
  // The loop's progress lives on rank 0 (it writes history and XDMF); every
  // rank writes the same attributes into a shared file.
  const std::string xdmf_entries = Communicator::broadcast(join_entries(progress.xdmf_entries), 0);
  const std::int64_t history_bytes = std::stoll(Communicator::broadcast(std::to_string(progress.history_bytes), 0));
  std::vector<int> level;
  std::vector<std::int64_t> loc;
  block_locations(sim.mesh(), level, loc);
  auto fill = [&](hid_t file) {
    write_string_attribute(file, "format", kFormat, path);
    write_string_attribute(file, "version", version(), path);
    const double time = sim.time(), clipped = sim.clipped_mass();
    const std::int64_t step = sim.step(), retried = sim.retried_steps();
    write_attribute(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time, 1, path);
    write_attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step, 1, path);
    write_attribute(file, "clipped_mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &clipped, 1, path);
    write_attribute(file, "retried_steps", H5T_STD_I64LE, H5T_NATIVE_INT64, &retried, 1, path);
    const std::int64_t fallback = sim.regrid_fallback_cells();
    write_attribute(file, "regrid_fallback_cells", H5T_STD_I64LE, H5T_NATIVE_INT64, &fallback, 1, path);
    const std::int64_t outputs = progress.outputs, last_history = progress.last_history_step;
    write_attribute(file, "outputs", H5T_STD_I64LE, H5T_NATIVE_INT64, &outputs, 1, path);
    write_attribute(file, "next_output", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &progress.next_output, 1, path);
    write_attribute(file, "last_output_time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &progress.last_output_time, 1,
                    path);
    write_attribute(file, "last_history_step", H5T_STD_I64LE, H5T_NATIVE_INT64, &last_history, 1, path);
    write_attribute(file, "history_bytes", H5T_STD_I64LE, H5T_NATIVE_INT64, &history_bytes, 1, path);
    write_string_dataset(file, "deck", deck_yaml, {"", "the resolved deck of the run (YAML)"}, path);
    write_string_dataset(file, "xdmf", xdmf_entries,
                         {"", "XDMF index entries of the snapshots written so far"}, path);
    H5Handle tree{make_group(file, "tree"), H5Gclose};
    if (tree.id < 0) throw_create_failure("/tree", path);
    write_int_dataset(tree.id, "level", level, {"1", "refinement level of each block"}, path);
    write_int64_dataset(tree.id, "location", loc, {"1", "logical location (x, y, z) of each block on its level"},
                        path);
    H5Handle state{make_group(file, "state"), H5Gclose};
    if (state.id < 0) throw_create_failure("/state", path);
    write_dataset_rows(state.id, "U", dims, slab, U.data(),
                       {"", "conserved variables (block, component, k, j, i), ghosts included"}, path);
  };
  if (parallel) {
    write_parallel_file_durably(path, "checkpoint", fill);
    return;
  }
  const std::vector<char> image = file_image(path, U.size() * sizeof(double), fill);
  write_file_durably(path, image.data(), image.size(), "checkpoint");
}

Checkpoint read_checkpoint(const std::string& path) {
  auto fail = [&](const std::string& why) -> void { throw InputError(path, "", why); };
  if (!std::filesystem::is_regular_file(path)) fail("no such checkpoint file");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) fail("not a readable HDF5 file (truncated or damaged?); restart from an earlier checkpoint");
  Checkpoint c;
  const std::string format = read_string_attribute(file.id, "format", fail);
  if (format != kFormat) fail("not a grainshock checkpoint (format '" + format + "', expected '" + kFormat + "')");
  c.version = read_string_attribute(file.id, "version", fail);
  if (c.version != version())
    fail("written by grainshock " + c.version + ", this is " + version() +
         "; a checkpoint restarts only with the version that wrote it");
  c.time = read_double_attribute(file.id, "time", fail);
  c.step = read_int64_attribute(file.id, "step", fail);
  c.clipped_mass = read_double_attribute(file.id, "clipped_mass", fail);
  c.retried_steps = read_int64_attribute(file.id, "retried_steps", fail);
  c.regrid_fallback_cells = read_int64_attribute(file.id, "regrid_fallback_cells", fail);
  c.progress.outputs = static_cast<int>(read_int64_attribute(file.id, "outputs", fail));
  c.progress.next_output = read_double_attribute(file.id, "next_output", fail);
  c.progress.last_output_time = read_double_attribute(file.id, "last_output_time", fail);
  c.progress.last_history_step = read_int64_attribute(file.id, "last_history_step", fail);
  c.progress.history_bytes = read_int64_attribute(file.id, "history_bytes", fail);
  c.deck_yaml = read_string_dataset(file.id, "deck", fail);
  c.progress.xdmf_entries = split_entries(read_string_dataset(file.id, "xdmf", fail));
  if (H5Lexists(file.id, "state", H5P_DEFAULT) <= 0 || H5Lexists(file.id, "tree", H5P_DEFAULT) <= 0)
    fail("incomplete checkpoint: no /state or /tree");
  H5Handle state{H5Gopen2(file.id, "state", H5P_DEFAULT), H5Gclose};
  H5Handle set{H5Dopen2(state.id, "U", H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail("incomplete checkpoint: no /state/U");
  H5Handle space{H5Dget_space(set.id), H5Sclose};
  hsize_t dims[5] = {0, 0, 0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.id) != 5 || H5Sget_simple_extent_dims(space.id, dims, nullptr) != 5)
    fail("/state/U is not a 5-dimensional array");
  for (int d = 0; d < 5; ++d) c.extents[d] = static_cast<std::int64_t>(dims[d]);
  c.path = path;
  H5Handle tree{H5Gopen2(file.id, "tree", H5P_DEFAULT), H5Gclose};
  const size_t nb = static_cast<size_t>(c.extents[0]);
  const auto level = read_int64_dataset(tree.id, "level", nb, fail);
  const auto loc = read_int64_dataset(tree.id, "location", 3 * nb, fail);
  for (size_t b = 0; b < nb; ++b) {
    c.level.push_back(static_cast<int>(level[b]));
    c.location.push_back({loc[3 * b], loc[3 * b + 1], loc[3 * b + 2]});
  }
  return c;
}

void restore_checkpoint(Simulation& sim, const Checkpoint& c, const std::string& path) {
  // An adaptive run continues on the tree it had; a static one must rebuild the same tree from its deck.
  if (!sim.config().refinement.criteria.empty()) {
    std::vector<LogicalLocation> leaves(c.level.size());
    for (size_t b = 0; b < leaves.size(); ++b) {
      leaves[b].level = c.level[b];
      leaves[b].lx = c.location[b];
    }
    BlockTree tree = sim.mesh().tree();
    try {
      tree.set_leaves(leaves);
    } catch (const std::invalid_argument& e) {
      throw InputError(path, "mesh", std::string("the checkpoint's block tree does not fit the deck's mesh (") +
                                         e.what() + "): a restart cannot change mesh.cells, mesh.block_cells or "
                                                    "lower mesh.max_level");
    }
    sim.set_tree(tree);
  }
  const auto& U = sim.fields().U;
  const std::array<std::int64_t, 5> run = {static_cast<std::int64_t>(sim.mesh().num_global_blocks()),
                                           static_cast<std::int64_t>(U.extent(1)),
                                           static_cast<std::int64_t>(U.extent(2)), static_cast<std::int64_t>(U.extent(3)),
                                           static_cast<std::int64_t>(U.extent(4))};
  std::vector<int> level;
  std::vector<std::int64_t> loc;
  block_locations(sim.mesh(), level, loc);
  bool same_tree = level == c.level;
  for (size_t b = 0; same_tree && b < c.location.size(); ++b)
    for (int d = 0; d < 3; ++d) same_tree = same_tree && c.location[b][d] == loc[3 * b + d];
  if (run != c.extents || !same_tree)
    throw InputError(path, "mesh",
                     "the checkpoint holds " + std::to_string(c.extents[0]) + " blocks of " +
                         std::to_string(c.extents[1]) + " variables on " + std::to_string(c.extents[4]) + "x" +
                         std::to_string(c.extents[3]) + "x" + std::to_string(c.extents[2]) +
                         " cells (with ghosts), the deck asks for " + std::to_string(run[0]) + " of " +
                         std::to_string(run[1]) + " on " + std::to_string(run[4]) + "x" + std::to_string(run[3]) +
                         "x" + std::to_string(run[2]) +
                         ": a restart cannot change the mesh or the bins (drop those overrides)");
  // This rank's blocks of the checkpoint's (global slot order).
  auto fail = [&](const std::string& why) -> void { throw InputError(path, "", why); };
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle file{H5Fopen(c.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) fail("not a readable HDF5 file (truncated or damaged?); restart from an earlier checkpoint");
  H5Handle state{H5Gopen2(file.id, "state", H5P_DEFAULT), H5Gclose};
  if (state.id < 0) fail("incomplete checkpoint: no /state");
  const size_t per_block = static_cast<size_t>(c.extents[1] * c.extents[2] * c.extents[3] * c.extents[4]);
  const std::vector<double> mine =
      read_double_rows(state.id, "U", static_cast<hsize_t>(sim.mesh().first_block()),
                       static_cast<hsize_t>(sim.grid().num_blocks()), per_block, fail);
  sim.restore(mine, c.time, c.step, c.clipped_mass, c.retried_steps, c.regrid_fallback_cells);
}

}  // namespace grainshock
