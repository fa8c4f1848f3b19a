#pragma once
/// \file ab2.hpp
/// Second-order Adams–Bashforth with variable step, shared by the fluid and the rigid body:
///   y^{n+1} = y^n + b10 f^n + b11 f^{n−1},
///   b10 = dt1/dt0 (dt1/2 + dt0),  b11 = −dt1²/(2 dt0)      (dt1 = this step, dt0 = the last),
/// and the explicit Euler step (b10 = dt1, b11 = 0) when there is no history (MODEL.md §6.2).

#include <cstddef>
#include <stdexcept>

namespace wingbeat::time {

struct Ab2Weights {
  double current = 0.0;   ///< b10, multiplies f^n
  double previous = 0.0;  ///< b11, multiplies f^{n−1}
};

/// Weights of a step of length dt1 after a step of length dt0; dt0 <= 0 means "no history"
/// and gives the Euler step.
inline Ab2Weights ab2_weights(double dt1, double dt0) {
  if (!(dt1 > 0.0)) throw std::invalid_argument("AB2 step size must be > 0");
  if (!(dt0 > 0.0)) return {dt1, 0.0};
  return {dt1 / dt0 * (0.5 * dt1 + dt0), -dt1 * dt1 / (2.0 * dt0)};
}

/// Step counter and time of an AB2-integrated system: it remembers the last step size so
/// each caller only supplies the new one.
class Ab2Clock {
 public:
  Ab2Clock() = default;
  Ab2Clock(double t, long step, double last_dt) : t_(t), step_(step), last_dt_(last_dt) {}

  /// Weights for a step of length dt taken now (Euler on the first step).
  Ab2Weights weights(double dt) const { return ab2_weights(dt, last_dt_); }
  /// Records that a step of length dt was taken.
  void advance(double dt) {
    t_ += dt;
    ++step_;
    last_dt_ = dt;
  }

  double time() const { return t_; }
  long step() const { return step_; }
  double last_dt() const { return last_dt_; }  ///< 0 before the first step

 private:
  double t_ = 0.0;
  long step_ = 0;
  double last_dt_ = 0.0;
};

/// y += b10 f_now + b11 f_prev, component-wise, for any indexable state (std::array, Eigen).
template <class State>
void ab2_update(State& y, const State& f_now, const State& f_prev, const Ab2Weights& w) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(y.size()); ++i)
    y[i] += w.current * f_now[i] + w.previous * f_prev[i];
}

}  // namespace wingbeat::time
