#pragma once
/// \file dt_rule.hpp
/// The time-step rule of MODEL.md §6.3: a fixed dt, or dt = CFL·min(dx)/max|u| rounded to
/// FLUSI's es7.1 precision (one decimal in scientific notation: 1.246e-2 -> 1.2e-2, so the
/// step changes rarely and the integrating factor is seldom recomputed), then capped by dt_max
/// and by every extra cap a layer registers (penalization adds CFL_eta·C_eta). land() then
/// shortens the step so a run ends exactly at Tmax and, with FLUSI's intelligent_dt, lands
/// exactly on the output times.

#include <string>
#include <vector>

namespace wingbeat::time {

struct DtCap {
  std::string name;  ///< shown in logs, e.g. "CFL_eta*C_eta"
  double value;
};

class DtRule {
 public:
  /// CFL rule; dt_max <= 0 means no cap.
  static DtRule cfl(double cfl, double dt_max = 0.0);
  /// Fixed step.
  static DtRule fixed(double dt);

  void add_cap(const std::string& name, double value) { caps_.push_back({name, value}); }
  /// The run ends at tmax: no step goes past it (FLUSI's adamsbashforth does this always).
  void end_at(double tmax) { tmax_ = tmax; }
  /// intelligent_dt: never step over a multiple of `interval` once t >= from, and never take
  /// more than 0.98 of it (FLUSI's adjust_dt, for tsave and tintegral).
  void land_on(double interval, double from = 0.0) { landings_.push_back({interval, from}); }

  /// dt (as chosen, after every cap) shortened for time t by end_at and land_on.
  double land(double t, double dt) const;

  /// The step for a velocity maximum umax on spacing dx_min.
  double choose(double umax, double dx_min) const;
  bool is_fixed() const { return fixed_ > 0.0; }
  double cfl_number() const { return cfl_; }

 private:
  double cfl_ = 0.0, fixed_ = 0.0, dt_max_ = 0.0;
  std::vector<DtCap> caps_;
  struct Landing {
    double interval, from;
  };
  std::vector<Landing> landings_;
  double tmax_ = 0.0;  // 0: no end
};

/// x rounded to one decimal in scientific notation (Fortran es7.1 write then read).
double round_es71(double x);

}  // namespace wingbeat::time
