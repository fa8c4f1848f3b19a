#include "time/dt_rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace wingbeat::time {

double round_es71(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1e", x);
  return std::strtod(buffer, nullptr);
}

DtRule DtRule::cfl(double cfl, double dt_max) {
  if (!(cfl > 0.0 && cfl <= 1.0)) throw std::invalid_argument("CFL must be in (0, 1]");
  DtRule r;
  r.cfl_ = cfl;
  r.dt_max_ = dt_max;
  return r;
}

DtRule DtRule::fixed(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("fixed dt must be > 0");
  DtRule r;
  r.fixed_ = dt;
  return r;
}

double DtRule::choose(double umax, double dx_min) const {
  if (fixed_ > 0.0) return fixed_;
  // A fluid at rest has no CFL limit; FLUSI then takes 1e-3 (MODEL.md §6.3).
  double dt = umax < 1e-8 ? 1e-3 : round_es71(cfl_ * dx_min / umax);
  if (dt_max_ > 0.0) dt = std::min(dt, dt_max_);
  for (const auto& cap : caps_) dt = std::min(dt, cap.value);
  return dt;
}

double DtRule::land(double t, double dt) const {
  // A target closer than 1e-6 counts as reached (FLUSI's tolerance), so round-off in the
  // accumulated time never produces a step of 1e-17.
  constexpr double kReached = 1e-6;
  if (fixed_ <= 0.0) {
    for (const auto& l : landings_) {
      if (t < l.from) continue;
      dt = std::min(dt, 0.98 * l.interval);
      const double next = std::ceil(t / l.interval) * l.interval;
      if (t + dt > next && std::abs(t - next) >= kReached) dt = next - t;
    }
  }
  if (tmax_ > 0.0 && dt > tmax_ - t && tmax_ - t > 0.0) dt = tmax_ - t;
  return dt;
}

}  // namespace wingbeat::time
