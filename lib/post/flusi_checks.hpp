#pragma once
/// \file flusi_checks.hpp
/// FLUSI's regression checks without FLUSI (MODEL.md §9): the "key values" of a field
/// (src/postprocessing/keyvalues.f90), their comparison (compare_key.f90) and the comparison
/// of two `.t` files (compare_timeseries.f90), with FLUSI's definitions and pass rules, so a
/// field or series of Wingbeat can be checked against a FLUSI `.ref`/`.key` file or `.t` file.

#include <array>
#include <string>

#include "fft/field.hpp"
#include "grid/grid.hpp"
#include "post/cycle_average.hpp"

namespace wingbeat::post {

/// time, max, min, mean, mean of f², and Q = mean((x + y + z) f) with x = ix·xl/nx etc.
struct KeyValues {
  double time = 0, max = 0, min = 0, mean = 0, mean_square = 0, q = 0;
  std::array<double, 6> values() const { return {time, max, min, mean, mean_square, q}; }
};

/// The key values of a physical field (collective).
KeyValues key_values(const grid::Grid& g, const fft::Field& f, double time);

/// FLUSI's key line: six numbers in es15.8 separated by one space.
std::string key_line(const KeyValues& k);
/// Reads a `.key` or `.ref` file (its first six numbers). Throws std::runtime_error naming the
/// file when it is missing or holds fewer than six numbers (or one that is not finite).
KeyValues read_key_file(const std::string& path);

/// compare_key.f90: per value |a − r|/|r|, or |a − r| where |r| < 1e-7; passes when every one
/// (time included) is below 1e-4.
struct KeyComparison {
  std::array<double, 6> errors{};
  bool pass = false;
};
KeyComparison compare_keys(const KeyValues& present, const KeyValues& reference);

/// compare_timeseries.f90's column count of a data line: 1 + the number of places where a blank
/// is followed by a non-blank, from the line's second character on. A line written as FLUSI
/// writes it, `(N(es15.8,1x))`, gives N; one that starts with two blanks gives N + 1.
std::size_t flusi_column_count(const std::string& line);

/// compare_timeseries.f90 over the rows both files have: per value |a − r|/|r| where |r| > 1e-4
/// and |a − r| > 1e-7, else 0; fails where any exceeds 1e-4, or the column counts differ (by
/// FLUSI's count on each file's second line, as FLUSI rejects them, and as read). Also
/// names the worst value (row, column, both numbers), which FLUSI does not, and fails a present
/// series with fewer rows than the reference (FLUSI compares the rows both have).
struct SeriesComparison {
  bool pass = false;
  bool same_columns = true;
  std::size_t rows = 0, reference_rows = 0;  ///< rows compared; rows of the reference
  double max_error = 0;
  std::size_t worst_row = 0, worst_column = 0;  ///< 0-based; column 0 is the time
  double worst_present = 0, worst_reference = 0;
};
SeriesComparison compare_series(const TimeSeries& present, const TimeSeries& reference);

}  // namespace wingbeat::post
