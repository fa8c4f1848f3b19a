#include "io/time_series.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace wingbeat::io {

TimeSeriesFile::TimeSeriesFile(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(columns.size()) {
  std::ofstream out(path_, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write time series '" + path_ + "'");
  out << '%';
  for (const auto& c : columns) out << ' ' << c;
  out << '\n';
}

TimeSeriesFile::~TimeSeriesFile() {
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; the explicit flush() reports errors.
  }
}

void TimeSeriesFile::append(const std::vector<double>& row) {
  if (row.size() != columns_)
    throw std::invalid_argument("time series '" + path_ + "': row of " + std::to_string(row.size()) +
                                " values, header has " + std::to_string(columns_));
  char cell[32];
  for (double v : row) {
    std::snprintf(cell, sizeof cell, " %15.8e", v);
    buffer_ += cell;
  }
  buffer_ += '\n';
}

void TimeSeriesFile::flush() {
  if (buffer_.empty()) return;
  std::ofstream out(path_, std::ios::app);
  if (!(out << buffer_)) throw std::runtime_error("cannot append to time series '" + path_ + "'");
  buffer_.clear();
}

}  // namespace wingbeat::io
