#include "time/dt_rule.hpp"

#include <algorithm>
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

}  // namespace wingbeat::time
