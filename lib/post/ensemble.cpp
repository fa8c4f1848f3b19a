#include "post/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wingbeat::post {

std::array<double, 8> normalized_loads(const std::vector<double>& m, const Bumblebee& bee) {
  if (m.size() < 14) throw std::invalid_argument("a forces beat needs FLUSI's 14 columns after the time");
  const double mg = bee.weight(), wkg = bee.watts_per_kg();  // mgR = mg in units of R = 1
  return {(m[0] + m[3]) / mg, (m[1] + m[4]) / mg, (m[2] + m[5]) / mg, (m[6] + m[9]) / mg,
          (m[7] + m[10]) / mg, (m[8] + m[11]) / mg, m[12] * wkg, m[13] * wkg};
}

namespace {
/// The p-quantile of sorted samples, linear between order statistics at (n − 1) p (numpy's default).
double quantile(const std::vector<double>& sorted, double p) {
  const double at = p * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}
}  // namespace

BoxStatistics box_statistics(std::vector<double> v) {
  if (v.empty()) throw std::invalid_argument("box statistics of no samples");
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("box statistics: a sample is not finite");
  std::sort(v.begin(), v.end());
  BoxStatistics s;
  s.n = v.size();
  const MeanStd m = mean_std(v);
  s.mean = m.mean, s.std = m.std;
  s.cv = s.mean != 0 ? s.std / std::abs(s.mean) : 0.0;
  s.median = quantile(v, 0.5), s.q1 = quantile(v, 0.25), s.q3 = quantile(v, 0.75);
  const double reach = 1.5 * (s.q3 - s.q1), low = s.q1 - reach, high = s.q3 + reach;
  s.whisker_low = s.q3, s.whisker_high = s.q1;
  for (double x : v) {
    if (x < low || x > high) {
      s.outliers.push_back(x);
      continue;
    }
    s.whisker_low = std::min(s.whisker_low, x), s.whisker_high = std::max(s.whisker_high, x);
  }
  return s;
}

std::vector<double> column_at(const TimeSeries& series, std::size_t column, const std::vector<double>& times) {
  if (series.rows.empty() || column == 0 || column >= series.rows.front().size())
    throw std::invalid_argument("column_at: no such column (or no rows)");
  const auto& rows = series.rows;
  std::vector<double> out;
  out.reserve(times.size());
  std::size_t i = 0;
  for (double t : times) {
    if (t < rows.front()[0] || t > rows.back()[0]) throw std::invalid_argument("column_at: a time outside the series");
    while (i + 1 < rows.size() && rows[i + 1][0] < t) ++i;  // times ascending: one pass
    if (i + 1 >= rows.size() || rows[i][0] >= t) {
      out.push_back(rows[i][column]);
      continue;
    }
    const double w = (t - rows[i][0]) / (rows[i + 1][0] - rows[i][0]);
    out.push_back((1.0 - w) * rows[i][column] + w * rows[i + 1][column]);
  }
  return out;
}

std::vector<double> unwrapped_degrees(const TimeSeries& series, std::size_t column) {
  std::vector<double> out;
  double shift = 0.0;
  for (std::size_t r = 0; r < series.rows.size(); ++r) {
    const double v = series.rows[r].at(column);
    if (r > 0) {
      const double step = v + shift - out.back();
      shift -= 360.0 * std::round(step / 360.0);
    }
    out.push_back(v + shift);
  }
  return out;
}

MeanStd mean_std(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("mean of no samples");
  MeanStd m;
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double spread = 0;
  for (double x : v) spread += (x - m.mean) * (x - m.mean);
  m.std = v.size() > 1 ? std::sqrt(spread / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

}  // namespace wingbeat::post
