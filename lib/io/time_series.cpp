#include "io/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

TimeSeriesFile::TimeSeriesFile(std::string path, std::vector<std::string> columns, double t_restart)
    : path_(std::move(path)), columns_(columns.size()) {
  std::ifstream in(path_);
  if (!in) {
    TimeSeriesFile fresh(path_, columns);
    return;
  }
  std::string kept, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '%') {
      // A row belongs to the continued run if its time is not after the checkpoint's.
      const double t = std::strtod(line.c_str(), nullptr);
      if (t > t_restart + 1e-12 * std::max(1.0, std::abs(t_restart))) continue;
    }
    kept += line + '\n';
  }
  in.close();
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!(out << kept)) throw std::runtime_error("cannot rewrite time series '" + path_ + "'");
  }
  if (std::rename(tmp.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path_ + "'");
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
