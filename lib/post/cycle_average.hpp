#pragma once
/// \file cycle_average.hpp
/// Per-wing-beat means of a FLUSI `.t` time series (forces.t, forces_partN.t), and the
/// paper's normalizations: forces by the weight mg, moments by mgR, powers per body mass in
/// W/kg (MODEL.md §4, last item). The means integrate the rows with the trapezoidal rule over
/// each beat [t0 + kT, t0 + (k+1)T], the boundary values interpolated linearly, so rows at
/// uneven times (itdrag and tintegral mixed) weigh what they cover.

#include <string>
#include <vector>

namespace wingbeat::post {

/// A `.t` file read back: the header's column names and the rows.
struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

/// Reads a `.t` file (header `% name ...`, then numbers). Throws std::runtime_error naming the
/// file and line for a missing file, a ragged row or a non-number; rows must increase in time.
TimeSeries read_time_series(const std::string& path);

/// The dimensional data of the model bumblebee behind the normalizations (defaults: the paper's
/// Bombus terrestris, m = 175 mg, R = 13.2 mm, f = 152 Hz, and air at ρ = 1.225 kg/m³, the
/// ISA sea-level value; the density the paper used is UNVERIFIED, MODEL.md §4).
struct Bumblebee {
  double mass_kg = 175e-6, wing_length_m = 13.2e-3, frequency_hz = 152.0;
  double air_density = 1.225, gravity = 9.81;
  /// m g in the code's units ρ R⁴ f² (forces): 2.00 with the defaults.
  double weight() const;
  /// W/kg of one code unit of power ρ R⁵ f³, per body mass: 9.85 with the defaults.
  double watts_per_kg() const;
};

struct CycleMean {
  int cycle = 0;                ///< 1, 2, ... counted from t0
  double t_begin = 0.0, t_end = 0.0;
  std::vector<double> means;    ///< one per column after time
};

/// Means over every complete period of the series starting at t0. Throws std::invalid_argument
/// for period <= 0 or when the series covers no complete period.
std::vector<CycleMean> cycle_means(const TimeSeries& series, double period, double t0 = 0.0);

}  // namespace wingbeat::post
