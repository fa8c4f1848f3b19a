#include "io/hdf5_handle.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <stdexcept>

namespace wingbeat::io::h5 {

namespace {
/// The system's reason for a failed write, where it is one of those a user can act on (a full
/// disk, a quota or file-size limit, a read-only or forbidden folder). errno may be stale from
/// an earlier call HDF5 made, so other values are not shown.
std::string reason() {
  const int e = errno;
  const bool telling = e == EFBIG || e == ENOSPC || e == EDQUOT || e == EROFS || e == EACCES;
  return telling ? std::string(" (") + std::strerror(e) + ")" : std::string();
}
}  // namespace

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5 error: " + what + reason());
}

hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5 error: " + what + reason());
  return id;
}

namespace {
Handle mpio_access(MPI_Comm comm) {
  Handle fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), "property list"), H5Pclose);
  check(H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
  return fapl;
}
}  // namespace

Handle create_file(const std::string& path, MPI_Comm comm) {
  Handle fapl = mpio_access(comm);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  if (f < 0) {
    // MPI-IO does not always leave the system's reason in errno (at one rank it does not), so a
    // folder the file cannot be created in is found out by asking.
    std::string why = reason();
    const auto slash = path.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
    if (why.empty() && faccessat(AT_FDCWD, folder.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
      why = " (its folder: " + std::string(std::strerror(errno)) + ")";
    throw std::runtime_error("cannot create HDF5 file '" + path + "'" + why);
  }
  return {f, H5Fclose};
}

Handle open_file(const std::string& path, MPI_Comm comm) {
  Handle fapl = mpio_access(comm);
  hid_t f = -1;
  H5E_BEGIN_TRY { f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl); }
  H5E_END_TRY;
  if (f < 0) throw std::runtime_error("cannot open HDF5 file '" + path + "'");
  return {f, H5Fclose};
}

bool is_hdf5_file(const std::string& path) {
  htri_t r = -1;
  H5E_BEGIN_TRY { r = H5Fis_hdf5(path.c_str()); }
  H5E_END_TRY;
  return r > 0;
}

Handle collective_transfer() {
  Handle dxpl(check_id(H5Pcreate(H5P_DATASET_XFER), "transfer property list"), H5Pclose);
  check(H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio");
  return dxpl;
}

namespace {
template <class T>
void write_numeric_attribute(hid_t object, const std::string& name, const std::vector<T>& v, hid_t type) {
  const hsize_t n = v.size();
  Handle space(check_id(H5Screate_simple(1, &n, nullptr), "dataspace"), H5Sclose);
  Handle attr(check_id(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                       "attribute " + name), H5Aclose);
  check(H5Awrite(attr, type, v.data()), "write attribute " + name);
}

template <class T>
std::vector<T> read_numeric_attribute(hid_t object, const std::string& name, hid_t type) {
  Handle attr(check_id(H5Aopen(object, name.c_str(), H5P_DEFAULT), "attribute " + name), H5Aclose);
  Handle space(check_id(H5Aget_space(attr), "attribute space " + name), H5Sclose);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  check(H5Aread(attr, type, v.data()), "read attribute " + name);
  return v;
}
}  // namespace

void write_attribute(hid_t object, const std::string& name, const std::vector<double>& values) {
  write_numeric_attribute(object, name, values, H5T_NATIVE_DOUBLE);
}

void write_attribute(hid_t object, const std::string& name, const std::vector<int>& values) {
  write_numeric_attribute(object, name, values, H5T_NATIVE_INT);
}

void write_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(check_id(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  check(H5Tset_size(type, value.empty() ? 1 : value.size()), "string size");
  Handle space(check_id(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle attr(check_id(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                       "attribute " + name), H5Aclose);
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr, type, v.data()), "write attribute " + name);
}

std::vector<double> read_double_attribute(hid_t object, const std::string& name) {
  return read_numeric_attribute<double>(object, name, H5T_NATIVE_DOUBLE);
}

std::vector<long long> read_integer_attribute(hid_t object, const std::string& name) {
  return read_numeric_attribute<long long>(object, name, H5T_NATIVE_LLONG);
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  Handle attr(check_id(H5Aopen(object, name.c_str(), H5P_DEFAULT), "attribute " + name), H5Aclose);
  Handle type(check_id(H5Aget_type(attr), "attribute type " + name), H5Tclose);
  std::string v(H5Tget_size(type), '\0');
  check(H5Aread(attr, type, v.data()), "read attribute " + name);
  while (!v.empty() && v.back() == '\0') v.pop_back();
  return v;
}

bool has_attribute(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

std::vector<hsize_t> dataset_dims(hid_t dataset) {
  Handle space(check_id(H5Dget_space(dataset), "dataset space"), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

}  // namespace wingbeat::io::h5
