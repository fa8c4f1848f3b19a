#pragma once
/// \file inlet_files.hpp
/// The turbulent inlet's parameters ([TurbulentInlet]) and its frozen field files: FLUSI's
/// ux_turb.h5, uy_turb.h5, uz_turb.h5 (or the files `file_ux` … name), whose ny and nz must be
/// the run's and whose nx is free (the field's length is yl nx_t/ny, FLUSI's rule). Each rank
/// reads only its own z planes, once.

#include <array>
#include <string>

#include "grid/grid.hpp"
#include "inflow/frozen_field.hpp"
#include "io/parameters.hpp"

namespace wingbeat::io {

struct InletConfig {
  bool turbulent = false;                ///< use_turbulent_inlet
  double rescale = 1.0;                  ///< factor on u′
  std::array<std::string, 3> files{};    ///< resolved paths of ux, uy, uz
  std::array<std::string, 3> where{};    ///< the keys' places (Parameters::where), to prefix messages
};

/// Reads the keys; a file is looked for in the working folder (FLUSI), then beside the
/// parameter file.
InletConfig read_inlet_config(const Parameters& p);

/// Checks the three files against the grid without reading their values (`wingbeat check`,
/// before a run writes anything): throws InputError naming the key and file.
void check_inlet_files(const InletConfig& c, const grid::Grid& g);

/// Reads the rank's planes of the three files, checks every value is finite, multiplies by
/// rescale. Collective; throws InputError naming the key, file and what was expected.
inflow::FrozenField load_frozen_field(const InletConfig& c, const grid::Grid& g);

}  // namespace wingbeat::io
