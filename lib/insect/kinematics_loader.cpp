#include "insect/kinematics_loader.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wingbeat::insect {

namespace {

/// The Hermite basis on x ∈ [0, 1]: f(x) = 2x³ − 3x² + 1 weighs the left sample's value,
/// g(x) = x³ − 2x² + x its slope; the right sample's are f(1 − x) and −g(1 − x).
double f(double x) { return 2.0 * x * x * x - 3.0 * x * x + 1.0; }
double g(double x) { return x * x * x - 2.0 * x * x + x; }
double df(double x) { return 6.0 * x * x - 6.0 * x; }
double dg(double x) { return 3.0 * x * x - 4.0 * x + 1.0; }

double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }  // FLUSI's order of operations

}  // namespace

HermiteSample hermite_flusi(const std::vector<double>& t, const std::vector<double>& u,
                            const std::vector<double>& du, double ti) {
  const long n = static_cast<long>(t.size());
  const double dt = t[1] - t[0];
  long i = static_cast<long>(std::floor(ti / dt));
  if (i > n - 2) i = n - 2;  // ti = t_last: the last interval (FLUSI would read past its table)
  if (i < 0) i = 0;
  if (ti < t[i] && i > 0) {
    --i;
  } else if (ti > t[i + 1] && i + 1 < n - 1) {
    ++i;
  }
  if (ti < t[i] || ti > t[i + 1])
    throw std::out_of_range("kinematics_loader: t = " + std::to_string(ti) +
                            " lies in no interval of the table (its times are not uniform)");
  const double x = (ti - t[i]) / dt, z = 1.0 - x;
  HermiteSample s{};
  s.value = (u[i] * f(x) + u[i + 1] * f(z)) + dt * (du[i] * g(x) - du[i + 1] * g(z));
  if (i > 0 && i + 1 < n - 1) {
    // An inner interval: the rates interpolated, their slopes by central differences.
    const double d2_left = 0.5 * (du[i + 1] - du[i - 1]) / dt;
    const double d2_right = 0.5 * (du[i + 2] - du[i]) / dt;
    s.rate = (du[i] * f(x) + du[i + 1] * f(z)) + dt * (d2_left * g(x) - d2_right * g(z));
  } else {
    // The first or the last interval: the derivative of the value's cubic.
    s.rate = (u[i] * df(x) - u[i + 1] * df(z)) / dt + (du[i] * dg(x) + du[i + 1] * dg(z));
  }
  return s;
}

KinematicsLoaderMotion::KinematicsLoaderMotion(AngleTable table) : table_(std::move(table)) {
  const std::size_t n = table_.t.size();
  if (n < 2) throw std::invalid_argument("kinematics_loader: the table needs at least two times");
  for (const auto* c : {&table_.phi, &table_.alpha, &table_.theta, &table_.dphi, &table_.dalpha, &table_.dtheta})
    if (c->size() != n) throw std::invalid_argument("kinematics_loader: every column needs one value per time");
}

WingAngles KinematicsLoaderMotion::at(double t) const {
  if (t < 0.0 || t > last_time())
    throw std::out_of_range("kinematics_loader: t = " + std::to_string(t) + " is outside the table's [0, " +
                            std::to_string(last_time()) + "] (it is not periodic)");
  const AngleTable& k = table_;
  const HermiteSample phi = hermite_flusi(k.t, k.phi, k.dphi, t);
  const HermiteSample alpha = hermite_flusi(k.t, k.alpha, k.dalpha, t);
  const HermiteSample theta = hermite_flusi(k.t, k.theta, k.dtheta, t);
  // FLUSI's deviation is the file's elevation with the other sign.
  return {deg2rad(phi.value),  deg2rad(alpha.value),  deg2rad(-theta.value),
          deg2rad(phi.rate),   deg2rad(alpha.rate),   deg2rad(-theta.rate)};
}

WingMotionPtr kinematics_loader_motion(const AngleTable& table) {
  return std::make_shared<KinematicsLoaderMotion>(table);
}

}  // namespace wingbeat::insect
