#pragma once
/// \file ensemble.hpp
/// Ensemble statistics of a campaign (issue: campaigns; Engels et al. 2019, Figs. 6-8): the
/// paper's seven per-beat quantities of a forces.t beat, and the box-plot statistics of a
/// state's samples (every realization's beats), as the paper draws them: median, quartiles,
/// whiskers at 1.5 IQR, outliers beyond, plus mean, standard deviation and σ/mean.

#include <array>
#include <string>
#include <vector>

#include "post/cycle_average.hpp"

namespace wingbeat::post {

/// The quantities, in this order, with their units.
inline const std::array<std::string, 7> kBeatQuantities{"Fx/mg", "Fy/mg", "Fz/mg", "Mx/mgR", "My/mgR", "Mz/mgR",
                                                        "P_aero_W/kg"};

/// One beat's quantities from its means of FLUSI's 14 forces columns after the time (F, F_unst,
/// M, M_unst, P_aero, P_inert): forces (F + F_unst)/mg, moments (M + M_unst)/(mgR), P_aero in
/// W/kg; index 7 is the inertial power in W/kg. Throws std::invalid_argument for fewer columns.
std::array<double, 8> normalized_loads(const std::vector<double>& means, const Bumblebee& bee);

struct BoxStatistics {
  std::size_t n = 0;
  double mean = 0, std = 0, cv = 0;  ///< std: the sample standard deviation (N − 1); cv = std/|mean|
  double median = 0, q1 = 0, q3 = 0;  ///< quantiles interpolated linearly between order statistics
  double whisker_low = 0, whisker_high = 0;  ///< the extreme samples within [q1 − 1.5 IQR, q3 + 1.5 IQR]
  std::vector<double> outliers;      ///< the samples beyond, ascending
};

/// Throws std::invalid_argument for no samples or a sample that is not finite.
BoxStatistics box_statistics(std::vector<double> samples);

/// Free flight (the paper's Fig. 9): a column of a `.t` series at given times, linear between
/// its rows. Throws std::invalid_argument for a time outside the series or a missing column.
std::vector<double> column_at(const TimeSeries& series, std::size_t column, const std::vector<double>& times);

/// An angle column in degrees made continuous (a jump of more than 180° between rows taken as
/// a wrap, as numpy's unwrap), e.g. a yaw of 180° that the formulas report as −180°.
std::vector<double> unwrapped_degrees(const TimeSeries& series, std::size_t column);

struct MeanStd {
  double mean = 0, std = 0;  ///< std: the sample standard deviation (N − 1; 0 for one sample)
};
MeanStd mean_std(const std::vector<double>& samples);

}  // namespace wingbeat::post
