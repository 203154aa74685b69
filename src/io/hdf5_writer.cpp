#include "grainshock/io/hdf5_writer.hpp"

#include "grainshock/mesh/geometry.hpp"

#include <hdf5.h>

#include "hdf5_util.hpp"

#include <cstdio>
#include <vector>

#include "grainshock/core/error.hpp"
#include "grainshock/io/durable_file.hpp"
#include "grainshock/io/field_descriptions.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock {

using namespace h5;

namespace {

constexpr size_t kMaxAttributeBytes = 60000;

void write_blocks(hid_t file, const Snapshot& snap, const RowSlab& slab, const std::string& path) {
  const BlockGrid& g = snap.grid;
  const int nb = static_cast<int>(slab.count);
  std::vector<int> level(nb);
  std::vector<double> lower(nb * 3), upper(nb * 3), size(nb * 3);
  std::vector<double> coords[3];
  for (int d = 0; d < 3; ++d) coords[d].resize(static_cast<size_t>(nb) * g.cells[d]);
  for (int b = 0; b < nb; ++b) {
    const BlockBox& box = snap.boxes[slab.first + b];
    level[b] = box.level;
    for (int d = 0; d < 3; ++d) {
      const bool active = d < g.dim;
      lower[b * 3 + d] = active ? box.lower[d] : g.lower[d];
      upper[b * 3 + d] = active ? box.upper(d, g.cells[d]) : g.upper[d];
      size[b * 3 + d] = active ? box.dx[d] : g.upper[d] - g.lower[d];
      for (int c = 0; c < g.cells[d]; ++c)
        coords[d][static_cast<size_t>(b) * g.cells[d] + c] =
            active ? box.center(d, c, 0) : 0.5 * (g.lower[d] + g.upper[d]);
    }
  }
  const hsize_t nbh = slab.total;
  H5Handle blocks{make_group(file, "blocks"), H5Gclose};
  if (blocks.id < 0) throw RunError("HDF5: cannot create /blocks in " + path);
  write_dataset_rows(blocks.id, "lower", {nbh, 3}, slab, lower.data(), {"m", "lower corner of each block (x, y, z)"},
                     path);
  write_dataset_rows(blocks.id, "upper", {nbh, 3}, slab, upper.data(), {"m", "upper corner of each block (x, y, z)"},
                     path);
  write_dataset_rows(blocks.id, "cell_size", {nbh, 3}, slab, size.data(),
                     {"m", "cell size of each block (x, y, z; the domain extent in inactive dimensions)"}, path);
  write_int_dataset_rows(blocks.id, "level", slab, level.data(), {"1", "refinement level of each block (0: coarsest)"},
                         path);
  H5Handle cgroup{make_group(file, "coordinates"), H5Gclose};
  if (cgroup.id < 0) throw RunError("HDF5: cannot create /coordinates in " + path);
  const char* names[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d)
    write_dataset_rows(cgroup.id, names[d], {nbh, static_cast<hsize_t>(g.cells[d])}, slab, coords[d].data(),
                       {"m", std::string("cell-centre ") + names[d] + " coordinate of each block's cells"}, path);
}

// The particle bins' names and materials, one entry per bin in field order.
void write_bins(hid_t file, const Snapshot& snap, const std::string& path) {
  const int n = snap.bins.n;
  if (n == 0) return;
  H5Handle group{make_group(file, "bins"), H5Gclose};
  if (group.id < 0) throw RunError("HDF5: cannot create /bins in " + path);
  std::string names;
  for (int l = 0; l < n; ++l) names += (l ? "\n" : "") + snap.bin_names[l];
  write_string_dataset(group.id, "names", names, {"", "bin names, one per line (field binN is line N)"}, path);
  std::vector<double> d(n), rho(n), e(n), cv(n);
  for (int l = 0; l < n; ++l) {
    d[l] = snap.bins.mat[l].diameter;
    rho[l] = snap.bins.mat[l].density;
    e[l] = snap.bins.mat[l].restitution;
    cv[l] = snap.bins.mat[l].cv;
  }
  const std::vector<hsize_t> dims = {static_cast<hsize_t>(n)};
  write_dataset(group.id, "diameter", dims, d.data(), {"m", "grain diameter"}, path);
  write_dataset(group.id, "density", dims, rho.data(), {"kg/m^3", "grain material density"}, path);
  write_dataset(group.id, "restitution", dims, e.data(), {"1", "coefficient of restitution"}, path);
  write_dataset(group.id, "cv", dims, cv.data(), {"J/(kg K)", "specific heat of the grain material"}, path);
}

// Everything a snapshot file holds; `slab`: the blocks this process writes.
void fill_snapshot(hid_t file, const Snapshot& snap, const RunMetadata& meta, const RowSlab& slab,
                   const std::string& path) {
  const BlockGrid& g = snap.grid;
    const int64_t step = snap.step;
  const int dim = g.dim;
  const int cells[3] = {g.cells[0], g.cells[1], g.cells[2]};
  write_attribute(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &snap.time, 1, path);
  write_attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step, 1, path);
  write_attribute(file, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, &dim, 1, path);
  write_attribute(file, "block_cells", H5T_STD_I32LE, H5T_NATIVE_INT, cells, 3, path);
  // Attributes hold at most 64 kB: the deck always goes in a dataset, and
  // also in the attribute where it fits (older readers look there).
  write_string_dataset(file, "deck", meta.deck_yaml, {"", "the resolved deck of the run (YAML)"}, path);
  if (meta.deck_yaml.size() < kMaxAttributeBytes) write_string_attribute(file, "deck", meta.deck_yaml, path);
  write_string_attribute(file, "version", meta.version, path);
  write_string_attribute(file, "geometry", geometry_name(snap.grid.geometry), path);
  write_blocks(file, snap, slab, path);
  H5Handle fields{make_group(file, "fields"), H5Gclose};
  if (fields.id < 0) throw RunError("HDF5: cannot create /fields in " + path);
  const std::vector<hsize_t> dims = {slab.total, static_cast<hsize_t>(g.cells[2]), static_cast<hsize_t>(g.cells[1]),
                                     static_cast<hsize_t>(g.cells[0])};
  for (size_t f = 0; f < snap.names.size(); ++f)
    write_dataset_rows(fields.id, snap.names[f], dims, slab, snap.values[f].data(), describe_field(snap.names[f]),
                       path);
  write_bins(file, snap, path);
}

}  // namespace

void write_hdf5_snapshot(const std::string& path, const Snapshot& snap, const RunMetadata& meta) {
  const hsize_t total = static_cast<hsize_t>(snap.grid.num_blocks());
  const RowSlab slab = Communicator::parallel()
                           ? RowSlab{total, static_cast<hsize_t>(snap.first_block),
                                     static_cast<hsize_t>(snap.own_blocks), true}
                           : RowSlab::all(total);
  if (Communicator::parallel()) {
    write_parallel_file_durably(path, "snapshot", [&](hid_t file) { fill_snapshot(file, snap, meta, slab, path); });
    return;
  }
  // HDF5 reports most write errors only at close and then leaves its state
  // unsafe to exit with; building the file in memory keeps the disk away from
  // HDF5 entirely, and the bytes are written (and every failure caught) by
  // write_file_durably.
  const size_t field_bytes = snap.names.size() * snap.values.at(0).size() * sizeof(double);
  const std::vector<char> image =
      file_image(path, field_bytes, [&](hid_t file) { fill_snapshot(file, snap, meta, slab, path); });
  write_file_durably(path, image.data(), image.size(), "snapshot");
}

}  // namespace grainshock
