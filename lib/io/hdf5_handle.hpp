#pragma once
/// \file hdf5_handle.hpp
/// RAII ownership of HDF5 C-API identifiers (files, dataspaces, datasets, property lists,
/// attributes) and the few collective helpers the field and checkpoint files share. The C API
/// is used directly because it exposes the MPI-IO property lists (REFERENCES/ECOSYSTEM §10).

#include <hdf5.h>
#include <mpi.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace wingbeat::io::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    reset();
    id_ = std::exchange(o.id_, -1), close_ = o.close_;
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

/// Creates (truncates) a file for collective parallel I/O on comm; throws naming the path.
Handle create_file(const std::string& path, MPI_Comm comm);
/// Opens a file read-only for parallel I/O; throws naming the path.
Handle open_file(const std::string& path, MPI_Comm comm);
/// True if path is an existing, readable HDF5 file (any rank may call it alone).
bool is_hdf5_file(const std::string& path);
/// Collective-transfer property list.
Handle collective_transfer();

/// Attribute writers (collective: every rank calls with the same value).
void write_attribute(hid_t object, const std::string& name, const std::vector<double>& values);
void write_attribute(hid_t object, const std::string& name, const std::vector<int>& values);
void write_attribute(hid_t object, const std::string& name, const std::string& value);
std::vector<double> read_double_attribute(hid_t object, const std::string& name);
std::vector<long long> read_integer_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name);
bool has_attribute(hid_t object, const std::string& name);

/// Dimensions of a dataset (C order).
std::vector<hsize_t> dataset_dims(hid_t dataset);

/// Throws std::runtime_error "what: path" when status < 0.
void check(herr_t status, const std::string& what);
hid_t check_id(hid_t id, const std::string& what);

}  // namespace wingbeat::io::h5
