#include "insect/drosophila_hovering_fry.hpp"

#include <cmath>
#include <numbers>

namespace wingbeat::insect {

namespace {
// FLUSI writes these literals without d0 (single precision): keep their rounding.
constexpr double f(float v) { return static_cast<double>(v); }
}  // namespace

const FrySeries& fry_phi() {
  static const FrySeries s{f(25.4649398f),
                           {f(71.1061858f), f(2.1685448f), f(-0.1986978f), f(0.6095268f), f(-0.0311298f),
                            f(-0.1255648f), f(-0.0867778f), f(0.0543518f), 0.0, 0.0},
                           {f(5.4547058f), f(-3.5461688f), f(0.6260698f), f(0.1573728f), f(-0.0360498f),
                            f(-0.0205348f), f(-0.0083818f), f(-0.0076848f), 0.0, 0.0}};
  return s;
}

const FrySeries& fry_alpha() {
  static const FrySeries s{f(-0.3056968f),
                           {f(3.3288788f), f(0.6303878f), f(-10.9780518f), f(2.1123398f), f(-3.2301198f),
                            f(-1.4473158f), f(0.6141758f), f(-0.3071608f), f(0.1458498f), f(0.0848308f)},
                           {f(67.5430838f), f(0.6566888f), f(9.9226018f), f(3.9183988f), f(-2.6882828f),
                            f(0.6433518f), f(-0.8792398f), f(-0.4817838f), f(0.0300078f), f(-0.1015118f)}};
  return s;
}

const FrySeries& fry_theta() {
  // FLUSI's signs of θ were flipped on 10 Nov 2013 (its comment: "- sign (Dmitry)").
  static const FrySeries s{f(-17.8244658f),
                           {f(-3.9750378f), f(-8.2808998f), f(0.0611208f), f(0.3906598f), f(-0.4488778f),
                            f(0.120087f), f(0.0717048f), f(-0.0699578f), 0.0, 0.0},
                           {f(-2.2839398f), f(-3.5213068f), f(1.9296668f), f(-1.0832488f), f(-0.3011748f),
                            f(0.1786648f), f(-0.1228608f), f(0.0004808f), 0.0, 0.0}};
  return s;
}

namespace {

constexpr double kPi = std::numbers::pi;

/// FLUSI fseries_eval, in its order of operations; then deg2rad (deg π / 180).
void evaluate(const FrySeries& s, double t, double& u, double& u_dt) {
  const double w = 2.0 * kPi;
  u = 0.5 * s.a0, u_dt = 0.0;
  for (int i = 1; i <= 10; ++i) {
    const double sn = std::sin(w * i * t), cs = std::cos(w * i * t);
    u = u + s.a[i - 1] * cs + s.b[i - 1] * sn;
    u_dt = u_dt + w * i * (-s.a[i - 1] * sn + s.b[i - 1] * cs);
  }
  u = u * kPi / 180.0, u_dt = u_dt * kPi / 180.0;
}

class DrosophilaHoveringFry : public WingMotion {
 public:
  std::string name() const override { return "Drosophila_hovering_fry"; }
  WingAngles at(double t) const override {
    WingAngles w;
    evaluate(fry_phi(), t, w.phi, w.dphi);
    evaluate(fry_alpha(), t, w.alpha, w.dalpha);
    evaluate(fry_theta(), t, w.theta, w.dtheta);
    return w;
  }
};

}  // namespace

WingMotionPtr make_drosophila_hovering_fry() { return std::make_shared<DrosophilaHoveringFry>(); }

}  // namespace wingbeat::insect
