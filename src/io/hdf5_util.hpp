#pragma once
// HDF5 helpers shared by the snapshot and checkpoint writers and readers
// (internal to src/io: HDF5 stays a private dependency). Files are built as
// in-memory images and put on disk by write_file_durably, so HDF5 never
// touches the disk on the write path.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grainshock/io/field_descriptions.hpp"

namespace grainshock::h5 {

// Closes an HDF5 handle on scope exit.
struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

void check(herr_t status, const std::string& what, const std::string& path);
hid_t make_group(hid_t file, const char* name);
void write_string_attribute(hid_t obj, const char* name, const std::string& value, const std::string& path);
void describe(hid_t obj, const Described& what, const std::string& path);
void write_dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   const Described& what, const std::string& path);

// Rows [first, first + count) of a dataset of `total` rows (blocks) that this
// process writes: all of them in a file of one process; its own blocks in a
// file every rank writes at once (parallel_file), collectively.
struct RowSlab {
  hsize_t total = 0, first = 0, count = 0;
  bool collective = false;
  static RowSlab all(hsize_t n) { return {n, 0, n, false}; }
};
// A dataset of dims (dims[0] = slab.total rows); `rows` holds this
// process's rows, contiguous.
void write_dataset_rows(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, const RowSlab& slab,
                        const double* rows, const Described& what, const std::string& path);
void write_int_dataset_rows(hid_t parent, const std::string& name, const RowSlab& slab, const int* rows,
                            const Described& what, const std::string& path);

// An HDF5 file at `path` that every rank creates, writes and closes
// together (MPI-IO); `fill` writes into it. Only where several ranks run.
void parallel_file(const std::string& path, const std::function<void(hid_t)>& fill);
// The same, durably: every rank writes into path + ".tmp", then rank 0
// fsyncs and renames it (publish_durably). A failure on any rank is thrown
// on every rank as RunError; `what` names the file ("snapshot").
void write_parallel_file_durably(const std::string& path, const std::string& what,
                                 const std::function<void(hid_t)>& fill);
void write_int_dataset(hid_t parent, const std::string& name, const std::vector<int>& data, const Described& what,
                       const std::string& path);
void write_int64_dataset(hid_t parent, const std::string& name, const std::vector<std::int64_t>& data,
                         const Described& what, const std::string& path);
void write_string_dataset(hid_t parent, const char* name, const std::string& value, const Described& what,
                          const std::string& path);

[[noreturn]] void throw_create_failure(const std::string& what, const std::string& path);

template <class T>
void write_attribute(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const T* values, hsize_t n,
                     const std::string& path) {
  H5Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  H5Handle attr{H5Acreate2(obj, name, file_type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) throw_create_failure(std::string("attribute ") + name, path);
  check(H5Awrite(attr.id, mem_type, values), name, path);
}

// The bytes of an HDF5 file that `fill` writes into (a file handle), sized
// for about `payload_bytes` of data. `path` only names it in messages.
std::vector<char> file_image(const std::string& path, size_t payload_bytes, const std::function<void(hid_t)>& fill);

// Readers: each throws `fail(message)` naming what is missing or malformed.
using Failure = std::function<void(const std::string&)>;
double read_double_attribute(hid_t obj, const char* name, const Failure& fail);
std::int64_t read_int64_attribute(hid_t obj, const char* name, const Failure& fail);
std::string read_string_attribute(hid_t obj, const char* name, const Failure& fail);
std::string read_string_dataset(hid_t parent, const char* name, const Failure& fail);
// A dataset of `expected` values (any shape); fails on another size.
std::vector<double> read_double_dataset(hid_t parent, const char* name, size_t expected, const Failure& fail);
std::vector<std::int64_t> read_int64_dataset(hid_t parent, const char* name, size_t expected, const Failure& fail);
// Rows [first, first + count) of a dataset whose rows hold `row_values` values each.
std::vector<double> read_double_rows(hid_t parent, const char* name, hsize_t first, hsize_t count, size_t row_values,
                                     const Failure& fail);

}  // namespace grainshock::h5
