#include "post/flusi_checks.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "post/derived_fields.hpp"

namespace wingbeat::post {

KeyValues key_values(const grid::Grid& g, const fft::Field& f, double time) {
  const FieldStatistics s = statistics(g, f);
  const double* v = f.real();
  const double dx = g.length(grid::X) / g.n(grid::X), dy = g.length(grid::Y) / g.n(grid::Y),
               dz = g.length(grid::Z) / g.n(grid::Z);
  const int nz = g.z_count(), ny = g.n(grid::Y), nx = g.n(grid::X), z0 = g.z_begin();
  double sums[2] = {0.0, 0.0};  // Σ f², Σ (x + y + z) f
  double square = 0.0, weighted = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : square, weighted) schedule(static)
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y) {
      const double* row = v + g.physical_index(z, y, 0);
      const double yz = y * dy + (z0 + z) * dz;
      for (int x = 0; x < nx; ++x) {
        square += row[x] * row[x];
        weighted += (x * dx + yz) * row[x];
      }
    }
  sums[0] = square, sums[1] = weighted;
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, g.comm());
  const double n = static_cast<double>(g.points());
  return {time, s.max, s.min, s.mean, sums[0] / n, sums[1] / n};
}

std::string key_line(const KeyValues& k) {
  std::string line;
  char b[32];
  for (double v : k.values()) {
    std::snprintf(b, sizeof b, "%15.8e ", v);
    line += b;
  }
  line.pop_back();
  return line;
}

KeyValues read_key_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read key file '" + path + "'");
  std::array<double, 6> v{};
  std::string word;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(in >> word)) throw std::runtime_error(path + ": a key file holds six numbers, found " + std::to_string(i));
    std::size_t used = 0;
    try {
      v[i] = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(v[i]))
      throw std::runtime_error(path + ": value " + std::to_string(i + 1) + " '" + word + "' is not a finite number");
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

KeyComparison compare_keys(const KeyValues& present, const KeyValues& reference) {
  KeyComparison c;
  c.pass = true;
  const auto a = present.values(), r = reference.values();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double diff = std::abs(a[i] - r[i]);
    c.errors[i] = std::abs(r[i]) >= 1e-7 ? diff / std::abs(r[i]) : diff;
    if (!(c.errors[i] < 1e-4)) c.pass = false;
  }
  return c;
}

std::size_t flusi_column_count(const std::string& line) {
  const std::size_t end = line.find_last_not_of(' ') == std::string::npos ? 0 : line.find_last_not_of(' ') + 1;
  std::size_t columns = 1;
  for (std::size_t i = 1; i + 1 < end; ++i)
    if (line[i] == ' ' && line[i + 1] != ' ') ++columns;
  return columns;
}

SeriesComparison compare_series(const TimeSeries& present, const TimeSeries& reference) {
  SeriesComparison c;
  c.reference_rows = reference.rows.size();
  c.rows = std::min(present.rows.size(), reference.rows.size());
  const std::size_t columns = reference.rows.empty() ? reference.columns.size() : reference.rows.front().size();
  const std::size_t present_columns = present.rows.empty() ? present.columns.size() : present.rows.front().size();
  c.same_columns = columns == present_columns &&
                   flusi_column_count(present.second_line) == flusi_column_count(reference.second_line);
  if (!c.same_columns) return c;
  for (std::size_t i = 0; i < c.rows; ++i)
    for (std::size_t j = 0; j < columns; ++j) {
      const double a = present.rows[i][j], r = reference.rows[i][j], diff = std::abs(a - r);
      const double e = std::abs(r) > 1e-4 && diff > 1e-7 ? diff / std::abs(r) : 0.0;
      if (e > c.max_error) c.max_error = e, c.worst_row = i, c.worst_column = j, c.worst_present = a, c.worst_reference = r;
    }
  // Stricter than FLUSI, which compares only the rows both files have: a series cut short fails.
  c.pass = c.rows > 0 && present.rows.size() >= reference.rows.size() && c.max_error <= 1e-4;
  return c;
}

}  // namespace wingbeat::post
