#pragma once
/// \file field_file.hpp
/// FLUSI-compatible field files: one HDF5 file per field and snapshot (`ux_000100.h5`, dataset
/// `ux`), dims (nz, ny, nx) in C order — (nx, ny, nz) as Fortran and FLUSI see them — with the
/// attributes time, viscosity, epsi, domain_size, origin, nxyz on the dataset, plus `params`
/// (the effective parameter file). Written collectively with parallel HDF5.

#include <array>
#include <string>
#include <vector>

#include "fft/field.hpp"
#include "grid/grid.hpp"

namespace wingbeat::io {

struct FieldAttributes {
  double time = 0.0;
  double viscosity = 0.0;
  double epsi = 0.0;  ///< C_eta of penalization (0 without)
  std::string params; ///< effective parameters (FLUSI INI text)
};

enum class Precision { single, double_ };

/// FLUSI's file name: prefix + "_" + number zero-padded to 6 digits + extension.
std::string field_file_name(const std::string& prefix, long number, const std::string& extension = ".h5");

/// Writes the physical field f as dataset `name` of a new file `path` (collective). A stride
/// s > 1 keeps every s-th point in each direction, from index 0 (FLUSI's [Saving] striding):
/// dims ceil(n/s), attribute nxyz n/s rounded down, domain_size the box's, as FLUSI writes them.
void write_field(const grid::Grid& g, const fft::Field& f, const std::string& path,
                 const std::string& name, const FieldAttributes& a, Precision precision, int stride = 1);
/// The same, packing the values in f's own storage instead of a buffer of 4 or 8 B per point
/// (a snapshot's peak memory): f's values are lost (a work field, filled for this write only).
void write_field_in_place(const grid::Grid& g, fft::Field& f, const std::string& path, const std::string& name,
                          const FieldAttributes& a, Precision precision, int stride = 1);
/// The box a strided file describes: ceil(n/s) points, spacing s times the run's (its XDMF).
grid::Box strided_box(const grid::Box& box, int stride);

/// Reads a field file into the physical field f (collective). The dataset is `name` if given,
/// else the file's only dataset. Throws InputError naming the file when it is not HDF5, has no
/// such dataset, or its nxyz differs from the grid's.
void read_field(const grid::Grid& g, const std::string& path, const std::string& name, fft::Field& f);

/// The checks of read_field without reading the data (for `wingbeat check`): throws InputError.
void check_field_file(const grid::Grid& g, const std::string& path, const std::string& name);

/// What a field file holds, read from its dataset (dims) and attributes (collective on comm).
struct FieldShape {
  std::string dataset;
  std::array<int, 3> n{};             ///< nx, ny, nz
  std::array<double, 3> length{};     ///< domain_size (0 where the file has none)
  double time = 0.0, viscosity = 0.0; ///< the attributes (0 where absent)
};
/// Throws InputError naming the file when it is not HDF5, lacks the dataset (or, with an empty
/// name, has not exactly one) or the dataset is not three-dimensional.
FieldShape field_shape(const std::string& path, const std::string& name, MPI_Comm comm);

/// Reads the z planes [z_begin, z_begin + z_count) of a field file of any nx whose ny and nz are
/// the given ones (a frozen inflow field): values in C order (z_count, ny, nx). Collective.
/// Throws InputError naming the file and dataset for another ny or nz and for a value that
/// is not finite (NaN, ±inf; the first one's indices are named).
std::vector<double> read_field_planes(const std::string& path, const FieldShape& shape, int z_begin, int z_count,
                                      MPI_Comm comm);

}  // namespace wingbeat::io
