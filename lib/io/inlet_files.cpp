#include "io/inlet_files.hpp"

#include <filesystem>

#include "io/field_file.hpp"
#include "io/ini_file.hpp"

namespace wingbeat::io {

namespace {

constexpr const char* kKeys[3] = {"file_ux", "file_uy", "file_uz"};

/// The shape of file c, checked against the grid (and against the ux file's nx): InputError.
FieldShape checked_shape(const InletConfig& c, int component, const grid::Grid& g, int nx) {
  try {
    const FieldShape s = field_shape(c.files[component], "", g.comm());
    if (s.n[1] != g.n(grid::Y) || s.n[2] != g.n(grid::Z))
      throw InputError(c.files[component] + ": the frozen field has ny nz = " + std::to_string(s.n[1]) + " " +
                       std::to_string(s.n[2]) + " but the run has " + std::to_string(g.n(grid::Y)) + " " +
                       std::to_string(g.n(grid::Z)) + " (allowed: the run's ny and nz; nx is free)");
    if (s.n[0] < 2) throw InputError(c.files[component] + ": the frozen field has nx = " + std::to_string(s.n[0]) + " (allowed: >= 2)");
    if (nx > 0 && s.n[0] != nx)
      throw InputError(c.files[component] + ": nx = " + std::to_string(s.n[0]) + " differs from " + c.files[0] +
                       "'s nx = " + std::to_string(nx) + " (allowed: the three components on one grid)");
    return s;
  } catch (const InputError& e) {
    throw InputError(c.where[component] + e.what());
  }
}

}  // namespace

InletConfig read_inlet_config(const Parameters& p) {
  InletConfig c;
  c.turbulent = p.boolean("TurbulentInlet", "use_turbulent_inlet");
  c.rescale = p.real("TurbulentInlet", "rescale");
  namespace fs = std::filesystem;
  for (int i = 0; i < 3; ++i) {
    std::string file = p.text("TurbulentInlet", kKeys[i]);
    if (!fs::exists(file)) {
      const fs::path beside = fs::path(p.file()).parent_path() / file;
      if (fs::exists(beside)) file = beside.string();
    }
    c.files[i] = file;
    c.where[i] = p.where("TurbulentInlet", kKeys[i]);
  }
  return c;
}

void check_inlet_files(const InletConfig& c, const grid::Grid& g) {
  const int nx = checked_shape(c, 0, g, 0).n[0];
  for (int i = 1; i < 3; ++i) checked_shape(c, i, g, nx);
}

inflow::FrozenField load_frozen_field(const InletConfig& c, const grid::Grid& g) {
  std::array<FieldShape, 3> shapes;
  shapes[0] = checked_shape(c, 0, g, 0);
  for (int i = 1; i < 3; ++i) shapes[i] = checked_shape(c, i, g, shapes[0].n[0]);
  std::array<std::vector<double>, 3> values;
  for (int i = 0; i < 3; ++i) {
    try {
      values[i] = read_field_planes(c.files[i], shapes[i], g.z_begin(), g.z_count(), g.comm());
    } catch (const InputError& e) {
      throw InputError(c.where[i] + e.what());
    }
  }
  const int nx = shapes[0].n[0];
  const double length = g.length(grid::Y) * nx / g.n(grid::Y);  // FLUSI: the spacing of y
  inflow::FrozenField field(nx, length, g.n(grid::Y), g.z_count(), std::move(values));
  field.scale(c.rescale);
  return field;
}

}  // namespace wingbeat::io
