#pragma once
/// \file time_series.hpp
/// FLUSI's `.t` files: a first line `%` + column names, then rows written as FLUSI writes them,
/// `(N(es15.8,1x))` (15 characters a value, then one blank), so FLUSI's compare-timeseries and
/// the fixed-width readers users already have keep working. Rows are buffered and
/// written by flush() (and on destruction), not one write per step.

#include <string>
#include <vector>

namespace wingbeat::io {

class TimeSeriesFile {
 public:
  /// Creates (truncates) the file and writes the header (none with header = false: FLUSI's
  /// scalarJ.t has none). Throws std::runtime_error naming the path when it cannot be written.
  TimeSeriesFile(std::string path, std::vector<std::string> columns, bool header = true);
  /// Continues an existing file after a restart at time t_restart: rows with time > t_restart
  /// (written after the checkpoint by the run that died) are dropped, atomically; a missing
  /// file is created. Rows are then appended.
  TimeSeriesFile(std::string path, std::vector<std::string> columns, double t_restart, bool header = true);
  ~TimeSeriesFile();
  TimeSeriesFile(const TimeSeriesFile&) = delete;
  TimeSeriesFile& operator=(const TimeSeriesFile&) = delete;

  /// Appends one row; its length must equal the number of columns.
  void append(const std::vector<double>& row);
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t columns_;
  std::string buffer_;
};

}  // namespace wingbeat::io
