#include "io/time_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace wingbeat::io {

TimeSeriesFile::TimeSeriesFile(std::string path, std::vector<std::string> columns, bool header)
    : path_(std::move(path)), columns_(columns.size()) {
  errno = 0;
  std::ofstream out(path_, std::ios::trunc);
  if (!out)
    throw std::runtime_error("cannot write time series '" + path_ + "'" +
                             (errno ? std::string(" (") + std::strerror(errno) + ")" : std::string()));
  if (!header) return;
  // FLUSI's layout: each name right-aligned above its column of 15 characters and a blank
  // (the first one after the '%', with at least one blank between them).
  out << '%';
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::size_t width = i == 0 ? 14 : 15;
    const std::size_t lead = columns[i].size() < width ? width - columns[i].size() : (i == 0 ? 1 : 0);
    out << std::string(lead, ' ') << columns[i] << ' ';
  }
  out << '\n';
}

namespace {

/// Whether a row holds exactly `columns` numbers (a row cut short by a kill holds fewer, or ends
/// in a cut number).
bool whole_row(const std::string& line, std::size_t columns) {
  const char* p = line.c_str();
  std::size_t n = 0;
  for (;;) {
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    std::strtod(p, &end);
    if (end == p || (*end != '\0' && *end != ' ' && *end != '\t')) return false;
    ++n;
    p = end;
  }
  return n == columns;
}

}  // namespace

TimeSeriesFile::TimeSeriesFile(std::string path, std::vector<std::string> columns, double t_restart, bool header)
    : path_(std::move(path)), columns_(columns.size()) {
  std::ifstream in(path_);
  if (!in) {
    TimeSeriesFile fresh(path_, columns, header);
    return;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::string kept;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // a last line without its newline: torn by a kill, dropped
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (!line.empty() && line[0] != '%') {
      // A row belongs to the continued run if it is whole and its time is not after the checkpoint's.
      if (!whole_row(line, columns_)) continue;
      const double t = std::strtod(line.c_str(), nullptr);
      if (t > t_restart + 1e-12 * std::max(1.0, std::abs(t_restart))) continue;
    }
    kept += line + '\n';
  }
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
  // FLUSI's (N(es15.8,1x)): each value in 15 characters, then one blank, so a line starts with
  // one blank before a positive number. FLUSI's compare-timeseries counts columns on that.
  char cell[32];
  for (double v : row) {
    std::snprintf(cell, sizeof cell, "%15.8E ", v);
    buffer_ += cell;
  }
  buffer_ += '\n';
}

void TimeSeriesFile::flush() {
  if (buffer_.empty()) return;
  errno = 0;
  std::ofstream out(path_, std::ios::app);
  out << buffer_;
  out.close();  // the data reach the file here: a full disk or a file-size limit shows now
  if (!out)
    throw std::runtime_error("cannot append to time series '" + path_ + "'" +
                             (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  buffer_.clear();
}

}  // namespace wingbeat::io
