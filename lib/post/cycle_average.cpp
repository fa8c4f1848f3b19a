#include "post/cycle_average.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wingbeat::post {

TimeSeries read_time_series(const std::string& path, bool any_order) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  TimeSeries s;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 2) s.second_line = line;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ss(line);
    if (line.find('%') != std::string::npos) {
      if (s.columns.empty() && s.rows.empty()) {
        std::string name;
        ss >> name;  // the "%"
        while (ss >> name) s.columns.push_back(name);
      }
      continue;
    }
    std::vector<double> row;
    std::string token;
    while (ss >> token) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + token + "' is not a finite number");
      row.push_back(v);
    }
    if (row.empty()) continue;  // only whitespace the blank test above does not know (\v, \f)
    if (!s.rows.empty() && row.size() != s.rows.front().size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(row.size()) +
                               " columns, the first row has " + std::to_string(s.rows.front().size()));
    if (!any_order && !s.rows.empty() && !(row[0] > s.rows.back()[0]))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": time " + token +
                               " does not increase (a restarted run's file should have been truncated)");
    s.rows.push_back(std::move(row));
  }
  if (s.rows.empty()) throw std::runtime_error(path + ": no rows");
  return s;
}

namespace {

/// Column c of the series at time t, linearly interpolated (t within the series).
double value_at(const TimeSeries& s, std::size_t c, double t, std::size_t& hint) {
  while (hint + 1 < s.rows.size() && s.rows[hint + 1][0] < t) ++hint;
  const auto& a = s.rows[hint];
  if (hint + 1 == s.rows.size()) return a[c];
  const auto& b = s.rows[hint + 1];
  const double w = (t - a[0]) / (b[0] - a[0]);
  return (1.0 - w) * a[c] + w * b[c];
}

}  // namespace

std::vector<CycleMean> cycle_means(const TimeSeries& s, double period, double t0) {
  if (!(period > 0.0)) throw std::invalid_argument("cycle period must be > 0");
  const std::size_t columns = s.rows.front().size();
  const double first = s.rows.front()[0], last = s.rows.back()[0];
  const double tolerance = 1e-9 * period;
  std::vector<CycleMean> out;
  // The whole beats [t0 + kT, t0 + (k+1)T], k >= 0, inside [first, last], counted without a loop
  // over beats the series does not cover (its times may be anything a file holds).
  const double k_begin = std::max(0.0, std::ceil((first - tolerance - t0) / period));
  const double k_end = std::floor((last + tolerance - t0) / period);  // beats k < k_end end in time
  if (k_end - k_begin > 1e6)
    throw std::invalid_argument("the series spans " + std::to_string(k_end - k_begin) + " periods of " +
                                std::to_string(period) + " (more than 10^6): is the period right?");
  for (double kk = k_begin; kk < k_end; kk += 1.0) {
    const int k = static_cast<int>(kk);
    const double a = t0 + k * period, b = a + period;
    if (b > last + tolerance || a < first - tolerance) continue;  // rounding at the ends
    CycleMean m{k + 1, a, b, std::vector<double>(columns - 1, 0.0)};
    // The beat's knots: its two ends and every row strictly inside (rows sorted by time).
    const auto inside = std::upper_bound(s.rows.begin(), s.rows.end(), a + tolerance,
                                         [](double t, const std::vector<double>& row) { return t < row[0]; });
    const std::size_t before = inside == s.rows.begin() ? 0 : static_cast<std::size_t>(inside - s.rows.begin()) - 1;
    std::size_t hint = before;
    for (std::size_t c = 1; c < columns; ++c) {
      double integral = 0.0, t_prev = a, v_prev = value_at(s, c, a, hint);
      for (auto row = inside; row != s.rows.end() && (*row)[0] < b - tolerance; ++row) {
        integral += 0.5 * (v_prev + (*row)[c]) * ((*row)[0] - t_prev);
        t_prev = (*row)[0], v_prev = (*row)[c];
      }
      integral += 0.5 * (v_prev + value_at(s, c, std::min(b, last), hint)) * (b - t_prev);
      m.means[c - 1] = integral / period;
      hint = before;
    }
    out.push_back(std::move(m));
  }
  if (out.empty())
    throw std::invalid_argument("the series (t = " + std::to_string(first) + " ... " + std::to_string(last) +
                                ") covers no complete period of " + std::to_string(period) + " from t0 = " +
                                std::to_string(t0));
  return out;
}

}  // namespace wingbeat::post
