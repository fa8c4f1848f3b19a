#pragma once
/// \file cycle_average.hpp
/// Per-wing-beat means of a FLUSI `.t` time series (forces.t, forces_partN.t), normalized as
/// the paper plots them (forces by the weight mg, moments by mgR, powers per body mass in W/kg,
/// from insect/bee_units.hpp). The means integrate the rows with the trapezoidal rule over
/// each beat [t0 + kT, t0 + (k+1)T], the boundary values interpolated linearly, so rows at
/// uneven times (itdrag and tintegral mixed) weigh what they cover.

#include <string>
#include <vector>

#include "insect/bee_units.hpp"

namespace wingbeat::post {

/// A `.t` file read back: the header's column names and the rows.
struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string second_line;  ///< the file's second line as written (FLUSI counts columns on it)
};

/// Reads a `.t` file (header `% name ...`, then numbers). Throws std::runtime_error naming the
/// file and line for a missing file, a ragged row or a non-number; rows must increase in time
/// unless `any_order` (FLUSI's judge compares row by row: a FLUSI run resumed from a backup
/// repeats the times since that backup).
TimeSeries read_time_series(const std::string& path, bool any_order = false);

/// The model bumblebee behind the normalizations: one struct for the whole project.
using Bumblebee = insect::PhysicalBee;

struct CycleMean {
  int cycle = 0;                ///< 1, 2, ... counted from t0
  double t_begin = 0.0, t_end = 0.0;
  std::vector<double> means;    ///< one per column after time
};

/// Means over every complete period of the series starting at t0. Throws std::invalid_argument
/// for period <= 0 or when the series covers no complete period.
std::vector<CycleMean> cycle_means(const TimeSeries& series, double period, double t0 = 0.0);

}  // namespace wingbeat::post
