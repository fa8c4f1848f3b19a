#include "io/field_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "io/hdf5_handle.hpp"
#include "io/ini_file.hpp"

namespace wingbeat::io {

std::string field_file_name(const std::string& prefix, long number, const std::string& extension) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06ld", number);
  return prefix + "_" + digits + extension;
}

namespace {

std::array<hsize_t, 3> file_dims(const grid::Grid& g) {
  return {static_cast<hsize_t>(g.n(grid::Z)), static_cast<hsize_t>(g.n(grid::Y)),
          static_cast<hsize_t>(g.n(grid::X))};
}

/// The local slab [z_begin, z_begin + z_count) of the (nz, ny, nx) file space.
h5::Handle slab_selection(const grid::Grid& g) {
  const auto dims = file_dims(g);
  h5::Handle space(h5::check_id(H5Screate_simple(3, dims.data(), nullptr), "file space"), H5Sclose);
  const hsize_t start[3] = {static_cast<hsize_t>(g.z_begin()), 0, 0};
  const hsize_t count[3] = {static_cast<hsize_t>(g.z_count()), dims[1], dims[2]};
  h5::check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  return space;
}

std::string dataset_name(hid_t dataset) {
  char buffer[256] = {};
  H5Iget_name(dataset, buffer, sizeof buffer);
  return buffer[0] == '/' ? buffer + 1 : buffer;
}

/// Collective: every rank throws the same InputError if any rank's values hold a NaN or inf,
/// naming the first such point (global indices ix, iy, iz).
void check_finite(const std::vector<double>& v, const std::string& path, const std::string& dataset, int nx, int ny,
                  int z_begin, MPI_Comm comm) {
  long long first = -1;
  for (std::size_t p = 0; p < v.size(); ++p)
    if (!std::isfinite(v[p])) {
      first = static_cast<long long>(p) + static_cast<long long>(z_begin) * ny * nx;
      break;
    }
  long long global = first < 0 ? std::numeric_limits<long long>::max() : first;
  MPI_Allreduce(MPI_IN_PLACE, &global, 1, MPI_LONG_LONG, MPI_MIN, comm);
  if (global == std::numeric_limits<long long>::max()) return;
  const long long ix = global % nx, iy = (global / nx) % ny, iz = global / (static_cast<long long>(nx) * ny);
  throw InputError(path + ": dataset '" + dataset + "' holds a value that is not finite (NaN or inf) at ix iy iz = " +
                   std::to_string(ix) + " " + std::to_string(iy) + " " + std::to_string(iz) +
                   " (allowed: finite numbers)");
}

/// Opens the dataset `name` (or the file's only one); throws InputError.
h5::Handle open_dataset(hid_t file, const std::string& path, std::string name) {
  if (name.empty()) {
    H5G_info_t info;
    h5::check(H5Gget_info(file, &info), "group info of " + path);
    if (info.nlinks != 1)
      throw InputError(path + ": expected exactly one dataset (FLUSI field file), found " +
                       std::to_string(info.nlinks));
    char buffer[256] = {};
    H5Lget_name_by_idx(file, ".", H5_INDEX_NAME, H5_ITER_INC, 0, buffer, sizeof buffer, H5P_DEFAULT);
    name = buffer;
  }
  hid_t d = -1;
  H5E_BEGIN_TRY { d = H5Dopen2(file, name.c_str(), H5P_DEFAULT); }
  H5E_END_TRY;
  if (d < 0) throw InputError(path + ": no dataset '" + name + "'");
  return h5::Handle(d, H5Dclose);
}

/// Opens the dataset `name` (or the only one) and checks its dims against the grid's.
h5::Handle open_checked(const grid::Grid& g, hid_t file, const std::string& path, const std::string& name) {
  h5::Handle dataset = open_dataset(file, path, name);
  const auto dims = h5::dataset_dims(dataset);
  const auto want = file_dims(g);
  if (dims.size() != 3 || dims[0] != want[0] || dims[1] != want[1] || dims[2] != want[2]) {
    std::string got;
    for (auto it = dims.rbegin(); it != dims.rend(); ++it) got += std::to_string(*it) + " ";
    throw InputError(path + ": dataset '" + dataset_name(dataset) + "' has nxyz = " + got + "but the run has " +
                     std::to_string(g.n(grid::X)) + " " + std::to_string(g.n(grid::Y)) + " " +
                     std::to_string(g.n(grid::Z)));
  }
  return dataset;
}

h5::Handle open_input(const std::string& path, MPI_Comm comm) {
  if (!h5::is_hdf5_file(path)) throw InputError(path + ": missing, unreadable or not an HDF5 file");
  try {
    return h5::open_file(path, comm);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": " + e.what());
  }
}

/// The points kept by a stride s: 0, s, 2s, … < n, so ceil(n/s) of them (FLUSI's
/// save_field_hdf5_strided); the local slab's kept planes [first, first + count) in that index.
struct Strided {
  std::array<hsize_t, 3> dims;  ///< (nz, ny, nx) of the file
  hsize_t first = 0, count = 0;
};
Strided strided(const grid::Grid& g, int s) {
  auto kept = [s](int n) { return static_cast<hsize_t>((n + s - 1) / s); };
  Strided out{{kept(g.n(grid::Z)), kept(g.n(grid::Y)), kept(g.n(grid::X))}};
  out.first = kept(g.z_begin());  // the first multiple of s at or after z_begin
  out.count = kept(g.z_begin() + g.z_count()) - out.first;
  return out;
}

/// Writes the local slab `data`, packed (kept local planes, ny/s, nx/s rounded up) in the file
/// precision, as dataset `name` of a new file `path` (collective), with the attributes. nxyz is
/// FLUSI's (nx, ny, nz) / stride, rounded down as its integer division does.
void write_packed(const grid::Grid& g, const void* data, const std::string& path, const std::string& name,
                  const FieldAttributes& a, Precision precision, int stride) {
  const Strided st = strided(g, stride);
  const hid_t type = precision == Precision::single ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
  h5::Handle file = h5::create_file(path, g.comm());
  const auto& dims = st.dims;
  h5::Handle space(h5::check_id(H5Screate_simple(3, dims.data(), nullptr), "file space"), H5Sclose);
  h5::Handle dataset(h5::check_id(H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT,
                                             H5P_DEFAULT), "dataset " + name + " in " + path), H5Dclose);
  h5::Handle selection(h5::check_id(H5Screate_simple(3, dims.data(), nullptr), "file space"), H5Sclose);
  const hsize_t start[3] = {st.first, 0, 0}, count[3] = {st.count, dims[1], dims[2]};
  const hsize_t mem_dims[3] = {std::max<hsize_t>(st.count, 1), dims[1], dims[2]};
  h5::Handle memory(h5::check_id(H5Screate_simple(3, mem_dims, nullptr), "memory space"), H5Sclose);
  if (st.count > 0) {
    h5::check(H5Sselect_hyperslab(selection, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  } else {  // a stride that skips all of this rank's planes: it writes nothing, collectively
    h5::check(H5Sselect_none(selection), "empty selection");
    h5::check(H5Sselect_none(memory), "empty selection");
  }
  h5::Handle xfer = h5::collective_transfer();
  h5::check(H5Dwrite(dataset, type, memory, selection, xfer, data), "write " + path);

  h5::write_attribute(dataset, "time", std::vector<double>{a.time});
  h5::write_attribute(dataset, "viscosity", std::vector<double>{a.viscosity});
  h5::write_attribute(dataset, "epsi", std::vector<double>{a.epsi});
  h5::write_attribute(dataset, "domain_size",
                      std::vector<double>{g.length(grid::X), g.length(grid::Y), g.length(grid::Z)});
  h5::write_attribute(dataset, "origin", std::vector<double>{0.0, 0.0, 0.0});
  h5::write_attribute(dataset, "nxyz",
                      std::vector<int>{g.n(grid::X) / stride, g.n(grid::Y) / stride, g.n(grid::Z) / stride});
  h5::write_attribute(dataset, "params", a.params);
}

/// Packs the physical field at `from` without the r2c padding into `to`, in the file precision
/// (no HDF5 type conversion, which would turn the collective write into an independent one).
/// `to` may be `from` itself: point p moves from index physical_index(p) >= p to p, forward,
/// so no value is overwritten before it is read. Bytes are moved with memcpy (the buffer holds
/// doubles and then floats).
/// With a stride s, only the points whose global indices are multiples of s are packed.
void pack(const grid::Grid& g, const double* from, unsigned char* to, Precision precision, int s) {
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.z_count(), z0 = g.z_begin();
  const auto* source = reinterpret_cast<const unsigned char*>(from);
  std::size_t p = 0;
  for (int z = (s - z0 % s) % s; z < nz; z += s)  // the first local plane whose global index s divides
    for (int y = 0; y < ny; y += s)
      for (int x = 0; x < nx; x += s, ++p) {
        double v;
        std::memcpy(&v, source + sizeof(double) * g.physical_index(z, y, x), sizeof v);
        if (precision == Precision::single) {
          const float s = static_cast<float>(v);
          std::memcpy(to + sizeof(float) * p, &s, sizeof s);
        } else {
          std::memcpy(to + sizeof(double) * p, &v, sizeof v);
        }
      }
}

}  // namespace

void write_field(const grid::Grid& g, const fft::Field& f, const std::string& path,
                 const std::string& name, const FieldAttributes& a, Precision precision, int stride) {
  const std::size_t local = static_cast<std::size_t>(g.z_count()) * g.n(grid::Y) * g.n(grid::X);
  std::vector<unsigned char> packed(local * (precision == Precision::single ? sizeof(float) : sizeof(double)));
  pack(g, f.real(), packed.data(), precision, stride);
  write_packed(g, packed.data(), path, name, a, precision, stride);
}

void write_field_in_place(const grid::Grid& g, fft::Field& f, const std::string& path, const std::string& name,
                          const FieldAttributes& a, Precision precision, int stride) {
  unsigned char* buffer = reinterpret_cast<unsigned char*>(f.real());
  pack(g, f.real(), buffer, precision, stride);
  write_packed(g, buffer, path, name, a, precision, stride);
}

void check_field_file(const grid::Grid& g, const std::string& path, const std::string& name) {
  h5::Handle file = open_input(path, g.comm());
  open_checked(g, file, path, name);
}

void read_field(const grid::Grid& g, const std::string& path, const std::string& name, fft::Field& f) {
  h5::Handle file = open_input(path, g.comm());
  h5::Handle dataset = open_checked(g, file, path, name);
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.z_count();
  std::vector<double> packed(static_cast<std::size_t>(nz) * ny * nx);
  h5::Handle selection = slab_selection(g);
  const hsize_t mem_dims[3] = {static_cast<hsize_t>(nz), static_cast<hsize_t>(ny), static_cast<hsize_t>(nx)};
  h5::Handle memory(h5::check_id(H5Screate_simple(3, mem_dims, nullptr), "memory space"), H5Sclose);
  h5::Handle xfer = h5::collective_transfer();
  h5::check(H5Dread(dataset, H5T_NATIVE_DOUBLE, memory, selection, xfer, packed.data()), "read " + path);
  check_finite(packed, path, dataset_name(dataset), nx, ny, g.z_begin(), g.comm());
  f.fill_zero();
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        f.real()[g.physical_index(z, y, x)] = packed[(static_cast<std::size_t>(z) * ny + y) * nx + x];
}

grid::Box strided_box(const grid::Box& box, int stride) {
  grid::Box out = box;
  for (int d = 0; d < 3; ++d) {
    out.n[d] = (box.n[d] + stride - 1) / stride;
    out.length[d] = box.length[d] / box.n[d] * stride * out.n[d];  // spacing stride dx
  }
  return out;
}

FieldShape field_shape(const std::string& path, const std::string& name, MPI_Comm comm) {
  h5::Handle file = open_input(path, comm);
  h5::Handle dataset = open_dataset(file, path, name);
  FieldShape shape;
  shape.dataset = dataset_name(dataset);
  const auto dims = h5::dataset_dims(dataset);
  if (dims.size() != 3)
    throw InputError(path + ": dataset '" + shape.dataset + "' has " + std::to_string(dims.size()) +
                     " dimensions (allowed: 3, a FLUSI field nz x ny x nx)");
  shape.n = {static_cast<int>(dims[2]), static_cast<int>(dims[1]), static_cast<int>(dims[0])};
  const auto attribute = [&](const char* key, std::size_t count) {
    std::vector<double> v;
    if (h5::has_attribute(dataset, key)) v = h5::read_double_attribute(dataset, key);
    if (!v.empty() && v.size() != count)
      throw InputError(path + ": attribute " + key + " of '" + shape.dataset + "' has " + std::to_string(v.size()) +
                       " values (allowed: " + std::to_string(count) + ")");
    return v;
  };
  if (const auto L = attribute("domain_size", 3); !L.empty()) shape.length = {L[0], L[1], L[2]};
  if (const auto t = attribute("time", 1); !t.empty()) shape.time = t[0];
  if (const auto nu = attribute("viscosity", 1); !nu.empty()) shape.viscosity = nu[0];
  return shape;
}

std::vector<double> read_field_planes(const std::string& path, const FieldShape& shape, int z_begin, int z_count,
                                      MPI_Comm comm) {
  h5::Handle file = open_input(path, comm);
  h5::Handle dataset = open_dataset(file, path, shape.dataset);
  const auto dims = h5::dataset_dims(dataset);
  const hsize_t want[3] = {static_cast<hsize_t>(shape.n[2]), static_cast<hsize_t>(shape.n[1]),
                           static_cast<hsize_t>(shape.n[0])};
  if (dims.size() != 3 || dims[0] != want[0] || dims[1] != want[1] || dims[2] != want[2])
    throw InputError(path + ": dataset '" + shape.dataset + "' changed its shape while being read");
  h5::Handle space(h5::check_id(H5Dget_space(dataset), "space of " + path), H5Sclose);
  const hsize_t start[3] = {static_cast<hsize_t>(z_begin), 0, 0};
  const hsize_t count[3] = {static_cast<hsize_t>(z_count), want[1], want[2]};
  h5::check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  h5::Handle memory(h5::check_id(H5Screate_simple(3, count, nullptr), "memory space"), H5Sclose);
  std::vector<double> v(static_cast<std::size_t>(z_count) * want[1] * want[2]);
  h5::Handle xfer = h5::collective_transfer();
  h5::check(H5Dread(dataset, H5T_NATIVE_DOUBLE, memory, space, xfer, v.data()), "read " + path);
  check_finite(v, path, shape.dataset, shape.n[0], shape.n[1], z_begin, comm);
  return v;
}

}  // namespace wingbeat::io
