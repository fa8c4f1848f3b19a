#pragma once
/// \file post_files.hpp
/// What the collective post commands share: the velocity components beside an ux file, a field file's grid, and the error handling that turns bad input into
/// exit 2 with a message naming the file.

#include <functional>
#include <string>
#include <vector>

#include "command_line.hpp"

#include "fft/field.hpp"
#include "fft/transform.hpp"
#include "grid/grid.hpp"
#include "io/field_file.hpp"

namespace wingbeat::app {

/// The file of component c (0, 1, 2) beside an ux file: its last "ux" replaced by uy or uz.
std::string component_file(const std::string& ux, int c);
/// The file name beside `input` with its field prefix replaced: ("out/ux_000100.h5", "vorx")
/// gives "out/vorx_000100.h5"; a name without '_' gets "_" + prefix before ".h5".
std::string derived_file(const std::string& input, const std::string& prefix);

/// The grid of a field file (its nxyz and domain_size); InputError without domain_size.
grid::Box box_of_file(const io::FieldShape& s, const std::string& path);

/// The three components of the velocity whose ux file is given, as a spectral field on g.
void read_velocity_hat(const grid::Grid& g, const fft::Transform& fft, const std::string& ux, fft::VectorField& uhat);

/// Writes a derived field as a double-precision FLUSI field file (time and viscosity of `from`,
/// `how` in its params attribute) with a one-field .xmf beside it, and says so. Collective.
void write_derived(const grid::Grid& g, const fft::Field& f, const std::string& path, const std::string& dataset,
                   const io::FieldShape& from, const std::string& how);

/// Runs a post command on every rank: InputError and std::invalid_argument become exit 2 with
/// the message (and the command's usage for the latter), any other failure aborts every rank
/// with exit 1.
int run_collective(const std::string& command, const std::function<int()>& body);

}  // namespace wingbeat::app
