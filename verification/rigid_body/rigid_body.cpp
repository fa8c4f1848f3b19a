// Rigid-body verification (REFERENCES.md §A4): the project's 13-ODE right-hand side and its
// variable-step AB2 against Boost.Odeint's controlled Dormand–Prince 5(4) (abs = rel = 1e-12)
// and against exact solutions.
//   top_*      torque-free asymmetric top J = (1, 2, 3), Ω0 = (0.3, 0, 1): Jacobi solution
//   forced_*   wing-beat-like force and moment (period 1, several harmonics) with gravity
//   free_fall  gravity only: x(t), v(t) exact
//   dof_mask   disabled degrees of freedom stay at their initial values
// Usage: rigid_body [--json FILE] [--series rigidsolidsolver.t] [--plot-data FILE]
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../common/summary.hpp"
#include "io/time_series.hpp"
#include "rigidbody/rigid_body.hpp"

using namespace wingbeat;
using rigidbody::State;
using rigidbody::Vec3;
using verification::Summary;

namespace {

using Loads = std::pair<Vec3, Vec3>;  // force, moment (global)
using LoadFunction = Loads (*)(double);

Loads no_loads(double) { return {Vec3::Zero(), Vec3::Zero()}; }

/// A prescribed, wing-beat-like load: period 1, harmonics 1..3, mean lift against gravity.
Loads flapping_loads(double t) {
  const double w = 2.0 * M_PI * t;
  const Vec3 f{0.3 * std::sin(w) + 0.1 * std::cos(2 * w), 0.05 * std::sin(3 * w + 0.2),
               1.0 + 0.8 * std::cos(2 * w) + 0.2 * std::sin(w)};
  const Vec3 m{0.02 * std::sin(w + 0.5), 0.05 * std::cos(2 * w) + 0.01, 0.03 * std::sin(3 * w)};
  return {f, m};
}

/// Integrates with controlled dopri5 from 0 to t_end.
State dopri5(const rigidbody::RigidBodyParameters& p, State s, double t_end, LoadFunction loads) {
  namespace odeint = boost::numeric::odeint;
  auto system = [&](const State& x, State& dxdt, double t) {
    const auto [f, m] = loads(t);
    dxdt = rigidbody::rigid_body_rhs(x, f, m, t, p);
  };
  auto stepper = odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>());
  odeint::integrate_adaptive(stepper, system, s, 0.0, t_end, 1e-3);
  return s;
}

/// Integrates with the project's AB2 at fixed dt from 0 to t_end.
State ab2(const rigidbody::RigidBodyParameters& p, const State& s0, double t_end, double dt,
          LoadFunction loads) {
  rigidbody::RigidBody body(p, s0);
  const long steps = std::lround(t_end / dt);
  for (long k = 0; k < steps; ++k) {
    const auto [f, m] = loads(body.time());
    body.step(dt, f, m);
  }
  return body.state();
}

/// Landau & Lifshitz §37: the torque-free asymmetric top, J1 < J2 < J3, L² > 2E J2.
Vec3 jacobi_top(const Vec3& J, const Vec3& w0, double t) {
  const double E = 0.5 * (J.array() * w0.array() * w0.array()).sum();
  const double L2 = (J.array() * J.array() * w0.array() * w0.array()).sum();
  const double A1 = std::sqrt((2 * E * J[2] - L2) / (J[0] * (J[2] - J[0])));
  const double A2 = std::sqrt((2 * E * J[2] - L2) / (J[1] * (J[2] - J[1])));
  const double A3 = std::sqrt((L2 - 2 * E * J[0]) / (J[2] * (J[2] - J[0])));
  const double lambda = std::sqrt((J[2] - J[1]) * (L2 - 2 * E * J[0]) / (J[0] * J[1] * J[2]));
  const double k2 = (J[1] - J[0]) * (2 * E * J[2] - L2) / ((J[2] - J[1]) * (L2 - 2 * E * J[0]));
  double cn = 0, dn = 0;
  const double sn = boost::math::jacobi_elliptic(std::sqrt(k2), lambda * t, &cn, &dn);
  return {A1 * cn, A2 * sn, A3 * dn};
}

/// States at t = 0.1, 0.2, ... t_end (a multiple of 0.1), from dopri5 segment by segment.
std::vector<State> dopri5_samples(const rigidbody::RigidBodyParameters& p, State s, double t_end,
                                  LoadFunction loads) {
  namespace odeint = boost::numeric::odeint;
  auto system = [&](const State& x, State& dxdt, double t) {
    const auto [f, m] = loads(t);
    dxdt = rigidbody::rigid_body_rhs(x, f, m, t, p);
  };
  auto stepper = odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>());
  std::vector<State> out;
  const long n = std::lround(t_end / 0.1);
  for (long k = 0; k < n; ++k) {
    odeint::integrate_adaptive(stepper, system, s, 0.1 * k, 0.1 * (k + 1), 1e-3);
    out.push_back(s);
  }
  return out;
}

/// The same sample times from the project's AB2 at step dt (0.1 a multiple of dt).
std::vector<State> ab2_samples(const rigidbody::RigidBodyParameters& p, const State& s0,
                               double t_end, double dt, LoadFunction loads,
                               io::TimeSeriesFile* series) {
  rigidbody::RigidBody body(p, s0);
  std::vector<State> out;
  const long per_sample = std::lround(0.1 / dt), steps = std::lround(t_end / dt);
  for (long k = 1; k <= steps; ++k) {
    const auto [f, m] = loads(body.time());
    body.step(dt, f, m);
    if (series) series->append(body.row());
    if (k % per_sample == 0) out.push_back(body.state());
  }
  return out;
}

Vec3 omega(const State& s) { return {s[10], s[11], s[12]}; }

double max_abs_diff(const State& a, const State& b, int i) { return std::abs(a[i] - b[i]); }

}  // namespace

int main(int argc, char** argv) {
  std::string json, series_path = "rigidsolidsolver.t", plot_path = "rigid_body_convergence.dat";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--json") json = argv[i + 1];
    else if (a == "--series") series_path = argv[i + 1];
    else if (a == "--plot-data") plot_path = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option '%s'\nusage: rigid_body [--json FILE] [--series FILE] [--plot-data FILE]\n", argv[i]);
      return 2;
    }
  }
  Summary s("rigid_body");
  io::TimeSeriesFile plot(plot_path, {"dt", "top_error", "forced_error_max_component"});

  // ---- torque-free asymmetric top ----
  rigidbody::RigidBodyParameters top;
  top.inertia = {1.0, 2.0, 3.0};
  State top0 = rigidbody::initial_state(Vec3::Zero(), Vec3::Zero(), {});
  top0[10] = 0.3, top0[12] = 1.0;
  const Vec3 given{0.161465008198, 0.252841948908, 0.989287782342};  // REFERENCES.md §A4
  const Vec3 jacobi20 = jacobi_top(top.inertia, omega(top0), 20.0);
  s.add("top_jacobi_vs_given", (jacobi20 - given).norm(), "Boost.Math Jacobi vs the 12-digit vector");
  const State top_dp = dopri5(top, top0, 20.0, no_loads);
  s.add("top_dopri5_error", (omega(top_dp) - jacobi20).norm(), "|Omega(20) - Jacobi|; target <= 1e-9");

  std::vector<double> dts{1e-2, 5e-3, 2.5e-3, 1.25e-3}, top_errors, forced_errors[13];
  const double e0 = rigidbody::rotational_energy(top0, top), l0 = rigidbody::angular_momentum_norm(top0, top);
  for (double dt : dts) {
    const State sN = ab2(top, top0, 20.0, dt, no_loads);
    top_errors.push_back((omega(sN) - jacobi20).norm());
    std::printf("  top AB2 dt = %-8g |Omega - Jacobi| = %.4e\n", dt, top_errors.back());
    if (dt == dts.back()) {
      s.add("top_ab2_energy_drift", std::abs(rigidbody::rotational_energy(sN, top) - e0) / e0, "relative, dt=1.25e-3");
      s.add("top_ab2_L_drift", std::abs(rigidbody::angular_momentum_norm(sN, top) - l0) / l0, "relative, dt=1.25e-3");
      s.add("top_ab2_q_norm_drift", std::abs(rigidbody::attitude(sN).norm() - 1.0), "| |q| - 1 |, dt=1.25e-3");
    }
  }
  s.add("top_ab2_order", verification::fitted_order(dts, top_errors), "dt = 1e-2 .. 1.25e-3; target 2.0 +- 0.1");

  // ---- forced body with gravity, all 13 components against dopri5 ----
  rigidbody::RigidBodyParameters forced;
  forced.mass = 2.0, forced.gravity = -0.5, forced.inertia = {0.3, 0.7, 0.9};
  const State forced0 = rigidbody::initial_state({1.0, 2.0, 3.0}, {0.2, 0.0, -0.1}, {0.3, -0.4, 0.2});
  // Errors are maxima over the trajectory (t = 0.1 ... 2): at the end of whole periods alone the
  // leading error term of the periodic components partly cancels and the fit reads high.
  const auto forced_dp = dopri5_samples(forced, forced0, 2.0, flapping_loads);
  std::vector<double> worst_per_dt;
  for (double dt : dts) {
    io::TimeSeriesFile series(series_path, rigidbody::RigidBody::columns());
    const auto samples = ab2_samples(forced, forced0, 2.0, dt, flapping_loads, &series);
    double worst = 0.0;
    for (int i = 0; i < 13; ++i) {
      double e = 0.0;
      for (std::size_t k = 0; k < samples.size(); ++k) e = std::max(e, max_abs_diff(samples[k], forced_dp[k], i));
      forced_errors[i].push_back(e);
      worst = std::max(worst, e);
    }
    worst_per_dt.push_back(worst);
  }
  double order_min = 1e9, order_max = -1e9;
  for (int i = 0; i < 13; ++i) {
    const double o = verification::fitted_order(dts, forced_errors[i]);
    std::printf("  forced AB2 component %2d: errors %.3e .. %.3e, order %.4f\n", i,
                forced_errors[i].front(), forced_errors[i].back(), o);
    order_min = std::min(order_min, o), order_max = std::max(order_max, o);
  }
  s.add("forced_ab2_order_min", order_min, "over the 13 components; target 2.0 +- 0.1");
  s.add("forced_ab2_order_max", order_max);
  s.add("forced_ab2_order", verification::fitted_order(dts, worst_per_dt), "max over components");
  for (std::size_t k = 0; k < dts.size(); ++k) plot.append({dts[k], top_errors[k], worst_per_dt[k]});

  // ---- free fall: x = x0 + v0 t + g t²/2, v = v0 + g t ----
  rigidbody::RigidBodyParameters fall;
  fall.gravity = -0.032167;  // g R⁻¹ f⁻² of the bumblebee (MODEL.md §5.6)
  const State fall0 = rigidbody::initial_state({0.5, 1.0, 2.0}, {0.1, -0.2, 0.3}, {});
  const double T = 3.0;
  auto fall_error = [&](const State& sN, double offset) {
    double e = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double g = i == 2 ? fall.gravity : 0.0;
      const double x = fall0[i] + fall0[3 + i] * T + 0.5 * g * T * T;
      e = std::max({e, std::abs(sN[i] - x - (i == 2 ? offset : 0.0)), std::abs(sN[3 + i] - fall0[3 + i] - g * T)});
    }
    return e;
  };
  s.add("free_fall_error", fall_error(dopri5(fall, fall0, T, no_loads), 0.0), "dopri5; target <= 1e-12");
  // AB2 is exact for this linear-in-time velocity except its Euler start, whose x error is
  // exactly g dt²/2 and is carried unchanged: check that prediction to round-off.
  const double dt_fall = 1e-2;
  s.add("free_fall_ab2_error_vs_euler_start", fall_error(ab2(fall, fall0, T, dt_fall, no_loads), -0.5 * fall.gravity * dt_fall * dt_fall),
        "|AB2 - (exact + g dt^2/2 in z)|; target <= 1e-12");

  // ---- DoF mask: y, yaw, roll disabled ----
  rigidbody::RigidBodyParameters masked = forced;
  masked.dof = rigidbody::DofMask::parse("101010");
  const State masked0 = rigidbody::initial_state({1.0, 2.0, 3.0}, {0.2, 0.0, -0.1}, {});
  const State m_ab2 = ab2(masked, masked0, 2.0, 1e-3, flapping_loads);
  const State m_dp = dopri5(masked, masked0, 2.0, flapping_loads);
  double frozen = 0.0;
  for (int i : {1, 4, 10, 12}) frozen = std::max({frozen, max_abs_diff(m_ab2, masked0, i), max_abs_diff(m_dp, masked0, i)});
  s.add("dof_mask", frozen, "max change of y, vy, Omega_x, Omega_z with DoF 101010; target == 0");
  s.add("dof_mask_moving", std::abs(m_ab2[2] - masked0[2]) + std::abs(m_ab2[11] - masked0[11]),
        "change of z and Omega_y (free): must be > 0");

  s.print();
  if (!json.empty()) s.write_json(json);
  return 0;
}
