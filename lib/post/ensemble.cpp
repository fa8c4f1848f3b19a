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
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(s.n);
  double spread = 0;
  for (double x : v) spread += (x - s.mean) * (x - s.mean);
  s.std = s.n > 1 ? std::sqrt(spread / static_cast<double>(s.n - 1)) : 0.0;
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

}  // namespace wingbeat::post
