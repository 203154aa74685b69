#include "hdf5_util.hpp"

#include <cstdio>

#include "grainshock/core/error.hpp"
#include "grainshock/io/durable_file.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock::h5 {

// Object creation properties without modification times: the same state
// gives the same file, byte for byte (restart and rank-count checks compare
// files).
hid_t untimed(hid_t list_class) {
  const hid_t p = H5Pcreate(list_class);
  H5Pset_obj_track_times(p, false);
  return p;
}

void throw_create_failure(const std::string& what, const std::string& path) {
  throw RunError("HDF5: cannot create " + what + " in " + path);
}

void check(herr_t status, const std::string& what, const std::string& path) {
  if (status < 0) throw RunError("HDF5: cannot write " + what + " to " + path);
}

void describe(hid_t obj, const Described& what, const std::string& path) {
  write_string_attribute(obj, "units", what.units, path);
  write_string_attribute(obj, "description", what.description, path);
}

void write_dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   const Described& what, const std::string& path) {
  H5Handle space{H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose};
  H5Handle dcpl{untimed(H5P_DATASET_CREATE), H5Pclose};
  H5Handle set{H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT),
               H5Dclose};
  if (set.id < 0) throw_create_failure("dataset " + name, path);
  check(H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name, path);
  describe(set.id, what, path);
}

namespace {

// The dataset `name` of dims over the file, this process's rows of it selected.
void write_rows(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type, const std::vector<hsize_t>& dims,
                const RowSlab& slab, const void* rows, const Described& what, const std::string& path) {
  H5Handle space{H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose};
  H5Handle dcpl{untimed(H5P_DATASET_CREATE), H5Pclose};
  H5Handle set{H5Dcreate2(parent, name.c_str(), file_type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw_create_failure("dataset " + name, path);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = slab.first;
  count[0] = slab.count;
  H5Handle memory{H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose};
  if (slab.count == 0) {
    H5Sselect_none(space.id);
    H5Sselect_none(memory.id);
  } else {
    check(H5Sselect_hyperslab(space.id, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), name, path);
  }
  H5Handle xfer{H5Pcreate(H5P_DATASET_XFER), H5Pclose};
#ifdef H5_HAVE_PARALLEL
  if (slab.collective) check(H5Pset_dxpl_mpio(xfer.id, H5FD_MPIO_COLLECTIVE), name, path);
#endif
  check(H5Dwrite(set.id, mem_type, memory.id, space.id, xfer.id, rows), name, path);
  describe(set.id, what, path);
}

}  // namespace

void write_dataset_rows(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, const RowSlab& slab,
                        const double* rows, const Described& what, const std::string& path) {
  write_rows(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, slab, rows, what, path);
}

void write_int_dataset_rows(hid_t parent, const std::string& name, const RowSlab& slab, const int* rows,
                            const Described& what, const std::string& path) {
  write_rows(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT, {slab.total}, slab, rows, what, path);
}

void parallel_file(const std::string& path, const std::function<void(hid_t)>& fill) {
#ifdef H5_HAVE_PARALLEL
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  check(H5Pset_fapl_mpio(fapl.id, MPI_COMM_WORLD, MPI_INFO_NULL), "the MPI-IO file driver", path);
  H5Handle file{H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id), H5Fclose};
  if (file.id < 0) throw RunError("HDF5: cannot create " + path);
  fill(file.id);
  const herr_t closed = H5Fclose(file.id);
  file.id = -1;
  check(closed, "the file (close)", path);
#else
  (void)fill;
  throw RunError("HDF5: " + path + ": this HDF5 has no parallel (MPI-IO) driver; install libhdf5-openmpi-dev");
#endif
}

void write_parallel_file_durably(const std::string& path, const std::string& what,
                                 const std::function<void(hid_t)>& fill) {
  const std::string temporary = path + ".tmp";
  std::string failure;
  try {
    parallel_file(temporary, fill);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const int failed = Communicator::first_rank_where(!failure.empty());
  if (failed >= 0) {
    if (Communicator::root()) std::remove(temporary.c_str());
    throw RunError(Communicator::broadcast(failure, failed));
  }
  write_on_root([&]() { publish_durably(temporary, path, what); });
}

namespace {

// A 1D dataset of integers, stored as `file_type`, read from `mem_type`.
template <class T>
void write_integer_dataset(hid_t parent, const std::string& name, const std::vector<T>& data, hid_t file_type,
                           hid_t mem_type, const Described& what, const std::string& path) {
  const hsize_t n = data.size();
  H5Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  H5Handle dcpl{untimed(H5P_DATASET_CREATE), H5Pclose};
  H5Handle set{H5Dcreate2(parent, name.c_str(), file_type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw_create_failure("dataset " + name, path);
  check(H5Dwrite(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), name, path);
  describe(set.id, what, path);
}

}  // namespace

void write_int_dataset(hid_t parent, const std::string& name, const std::vector<int>& data, const Described& what,
                       const std::string& path) {
  write_integer_dataset(parent, name, data, H5T_STD_I32LE, H5T_NATIVE_INT, what, path);
}

void write_int64_dataset(hid_t parent, const std::string& name, const std::vector<std::int64_t>& data,
                         const Described& what, const std::string& path) {
  write_integer_dataset(parent, name, data, H5T_STD_I64LE, H5T_NATIVE_INT64, what, path);
}

void write_string_dataset(hid_t parent, const char* name, const std::string& value, const Described& what,
                          const std::string& path) {
  H5Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  check(H5Tset_size(type.id, value.empty() ? 1 : value.size()), name, path);
  check(H5Tset_strpad(type.id, H5T_STR_NULLTERM), name, path);
  H5Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  H5Handle dcpl{untimed(H5P_DATASET_CREATE), H5Pclose};
  H5Handle set{H5Dcreate2(parent, name, type.id, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw_create_failure(std::string("dataset ") + name, path);
  check(H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.empty() ? "" : value.c_str()), name, path);
  describe(set.id, what, path);
}

void write_string_attribute(hid_t obj, const char* name, const std::string& value, const std::string& path) {
  H5Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  check(H5Tset_size(type.id, value.empty() ? 1 : value.size()), name, path);
  check(H5Tset_strpad(type.id, H5T_STR_NULLTERM), name, path);
  H5Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  H5Handle attr{H5Acreate2(obj, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) throw_create_failure(std::string("attribute ") + name, path);
  check(H5Awrite(attr.id, type.id, value.empty() ? "" : value.c_str()), name, path);
}

hid_t make_group(hid_t file, const char* name) {
  H5Handle gcpl{untimed(H5P_GROUP_CREATE), H5Pclose};
  return H5Gcreate2(file, name, H5P_DEFAULT, gcpl.id, H5P_DEFAULT);
}


std::vector<char> file_image(const std::string& path, size_t payload_bytes, const std::function<void(hid_t)>& fill) {
  // HDF5 reports most write errors only at close and then leaves its state
  // unsafe to exit with; building the file in memory keeps the disk away from
  // HDF5 entirely.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<char> image;
  H5Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  check(H5Pset_fapl_core(fapl.id, payload_bytes + (1u << 20), 0), "the in-memory file driver", path);
  H5Handle file{H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id), H5Fclose};
  if (file.id < 0) throw RunError("HDF5: cannot create the in-memory image of " + path);
  fill(file.id);
  check(H5Fflush(file.id, H5F_SCOPE_GLOBAL), "the file image", path);
  const ssize_t size = H5Fget_file_image(file.id, nullptr, 0);
  if (size <= 0) throw RunError("HDF5: cannot size the file image of " + path);
  image.resize(static_cast<size_t>(size));
  if (H5Fget_file_image(file.id, image.data(), image.size()) != size)
    throw RunError("HDF5: cannot copy the file image of " + path);
  const herr_t closed = H5Fclose(file.id);
  file.id = -1;
  check(closed, "the file image (close)", path);
  return image;
}

double read_double_attribute(hid_t obj, const char* name, const Failure& fail) {
  double v = 0;
  if (H5Aexists(obj, name) <= 0) fail(std::string("no attribute '") + name + "'");
  H5Handle attr{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Aread(attr.id, H5T_NATIVE_DOUBLE, &v) < 0) fail(std::string("cannot read attribute '") + name + "'");
  return v;
}

std::int64_t read_int64_attribute(hid_t obj, const char* name, const Failure& fail) {
  std::int64_t v = 0;
  if (H5Aexists(obj, name) <= 0) fail(std::string("no attribute '") + name + "'");
  H5Handle attr{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Aread(attr.id, H5T_NATIVE_INT64, &v) < 0) fail(std::string("cannot read attribute '") + name + "'");
  return v;
}

namespace {

std::string read_string(hid_t type_source, hid_t (*get_type)(hid_t), herr_t (*read)(hid_t, hid_t, void*),
                        const std::string& what, const Failure& fail) {
  H5Handle type{get_type(type_source), H5Tclose};
  if (type.id < 0 || H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) > 0)
    fail("'" + what + "' is not a fixed-length string");
  const size_t n = H5Tget_size(type.id);
  std::string s(n, '\0');
  if (read(type_source, type.id, s.data()) < 0) fail("cannot read '" + what + "'");
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

herr_t read_attr(hid_t a, hid_t t, void* buf) { return H5Aread(a, t, buf); }
herr_t read_set(hid_t d, hid_t t, void* buf) { return H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); }

template <class T>
std::vector<T> read_numbers(hid_t parent, const char* name, size_t expected, hid_t mem_type, const Failure& fail) {
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) fail(std::string("no dataset '") + name + "'");
  H5Handle set{H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(std::string("cannot open dataset '") + name + "'");
  H5Handle space{H5Dget_space(set.id), H5Sclose};
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  if (n < 0 || static_cast<size_t>(n) != expected)
    fail(std::string("dataset '") + name + "' holds " + std::to_string(n) + " values, expected " +
         std::to_string(expected));
  std::vector<T> v(expected);
  if (H5Dread(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(std::string("cannot read dataset '") + name + "' (truncated?)");
  return v;
}

}  // namespace

std::string read_string_attribute(hid_t obj, const char* name, const Failure& fail) {
  if (H5Aexists(obj, name) <= 0) fail(std::string("no attribute '") + name + "'");
  H5Handle attr{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) fail(std::string("cannot open attribute '") + name + "'");
  return read_string(attr.id, H5Aget_type, read_attr, name, fail);
}

std::string read_string_dataset(hid_t parent, const char* name, const Failure& fail) {
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) fail(std::string("no dataset '") + name + "'");
  H5Handle set{H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(std::string("cannot open dataset '") + name + "'");
  return read_string(set.id, H5Dget_type, read_set, name, fail);
}

std::vector<double> read_double_dataset(hid_t parent, const char* name, size_t expected, const Failure& fail) {
  return read_numbers<double>(parent, name, expected, H5T_NATIVE_DOUBLE, fail);
}

std::vector<std::int64_t> read_int64_dataset(hid_t parent, const char* name, size_t expected, const Failure& fail) {
  return read_numbers<std::int64_t>(parent, name, expected, H5T_NATIVE_INT64, fail);
}

std::vector<double> read_double_rows(hid_t parent, const char* name, hsize_t first, hsize_t count, size_t row_values,
                                     const Failure& fail) {
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) fail(std::string("no dataset '") + name + "'");
  H5Handle set{H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(std::string("cannot open dataset '") + name + "'");
  H5Handle space{H5Dget_space(set.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> dims(rank > 0 ? rank : 1, 0);
  if (rank < 1 || H5Sget_simple_extent_dims(space.id, dims.data(), nullptr) != rank || dims[0] < first + count)
    fail(std::string("dataset '") + name + "' holds fewer rows than " + std::to_string(first + count));
  std::vector<hsize_t> start(dims.size(), 0), extent = dims;
  start[0] = first;
  extent[0] = count;
  std::vector<double> v(count * row_values);
  if (count == 0) return v;
  H5Handle memory{H5Screate_simple(static_cast<int>(extent.size()), extent.data(), nullptr), H5Sclose};
  if (H5Sselect_hyperslab(space.id, H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr) < 0 ||
      static_cast<size_t>(H5Sget_select_npoints(space.id)) != v.size() ||
      H5Dread(set.id, H5T_NATIVE_DOUBLE, memory.id, space.id, H5P_DEFAULT, v.data()) < 0)
    fail(std::string("cannot read dataset '") + name + "' (truncated?)");
  return v;
}

}  // namespace grainshock::h5
