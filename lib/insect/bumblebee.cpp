#include "insect/bumblebee.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

namespace {

using penal::smooth_step;

// FLUSI writes these literals in single precision (e.g. 0.015*1.3, -0.74): keep the same
// rounding so the drawn mask matches FLUSI's to the last digits.
constexpr double f(float v) { return static_cast<double>(v); }

struct Leg {
  std::array<double, 5> x, y, z;
  std::array<double, 4> r;
};
const std::array<Leg, 3> kLegs = {{
    {{f(-0.74f), f(-0.63f), f(-0.4f), f(-0.1f), f(0.1f)}, {f(0.32f), f(0.32f), f(0.31f), f(0.3f), f(0.12f)},
     {f(-0.35f), f(-0.37f), f(-0.2f), f(-0.1f), f(-0.16f)}, {f(0.015f * 1.3f), f(0.03f * 1.3f), f(0.04f * 1.3f), f(0.03f * 1.3f)}},
    {{f(-0.24f), f(-0.15f), f(0.02f), f(0.17f), f(0.19f)}, {f(0.33f), f(0.33f), f(0.32f), f(0.3f), f(0.15f)},
     {f(-0.29f), f(-0.28f), f(-0.2f), f(-0.15f), f(-0.19f)}, {f(0.015f * 1.3f), f(0.03f * 1.3f), f(0.04f * 1.3f), f(0.03f * 1.3f)}},
    {{f(0.28f), f(0.35f), f(0.45f), f(0.4f), f(0.35f)}, {f(0.31f), f(0.30f), f(0.28f), f(0.2f), f(0.15f)},
     {f(-0.3f), f(-0.28f), f(-0.25f), f(-0.18f), f(-0.18f)}, {f(0.015f * 1.3f), f(0.02f * 1.3f), f(0.03f * 1.3f), f(0.02f * 1.3f)}},
}};
const std::array<double, 2> kAntennaX{f(0.63f), f(0.8f)}, kAntennaY{f(0.05f), f(0.27f)}, kAntennaZ{f(-0.03f), f(0.1f)};
const double kAntennaR = f(0.015f * 1.3f);
const std::array<double, 2> kProboscisX{f(0.43f), f(0.6f)}, kProboscisZ{f(-0.28f), f(-0.23f)};
const double kProboscisR = f(0.017f * 1.3f);

/// The box of each leg's points (its side y > 0) and its largest radius, in kLegs' order.
struct LegBox {
  Vec3 lo, hi;
  double r;
};
const std::array<LegBox, 3>& leg_boxes() {
  static const std::array<LegBox, 3> boxes = [] {
    std::array<LegBox, 3> out{};
    for (std::size_t k = 0; k < kLegs.size(); ++k) {
      const Leg& l = kLegs[k];
      const std::array<double, 5>* axes[3] = {&l.x, &l.y, &l.z};
      for (int a = 0; a < 3; ++a) {
        out[k].lo[a] = *std::min_element(axes[a]->begin(), axes[a]->end());
        out[k].hi[a] = *std::max_element(axes[a]->begin(), axes[a]->end());
      }
      out[k].r = *std::max_element(l.r.begin(), l.r.end());
    }
    return out;
  }();
  return boxes;
}

/// FLUSI draw_cylinder: the segment's cylinder, tested inside the sphere over the segment,
/// and spheres of the same radius at both end points.
double cylinder(const Vec3& p, const Vec3& a, const Vec3& b, double r0, double h, double safety) {
  double chi = 0.0;
  const Vec3 mid = 0.5 * (a + b) - p, ab = a - b;
  if (mid.squaredNorm() < 0.25 * ab.squaredNorm()) {
    const Vec3 u = b - a, d = p - a;
    const double R = d.cross(u).norm() / u.norm();
    if (R <= r0 + safety) chi = std::max(chi, smooth_step(R, r0, h));
  }
  for (const Vec3& e : {a, b}) {
    const Vec3 d = p - e;
    if (std::abs(d[0]) <= r0 + safety && std::abs(d[1]) <= r0 + safety && std::abs(d[2]) <= r0 + safety) {
      const double R = d.norm();
      if (R <= r0 + safety) chi = std::max(chi, smooth_step(R, r0, h));
    }
  }
  return chi;
}

double trunk(const Vec3& p, double h, double safety) {
  const double x = p[0], y = p[1], z = p[2];
  const double rbc = 1.3, th1 = 112.0 * std::numbers::pi / 180.0, th2 = 53.0 * std::numbers::pi / 180.0;
  const double x0 = 0.0782301255230126, z0 = -1.26512552301255;
  // Cheap tests first, each 0 only where the full test at the end is: the tube's radius R0 is
  // below 1.2 (1 + 0.6 (1 + safety)²) 0.2005 (its profile polynomials peak at 0.2000, and s >=
  // −safety), R >= |y|, and R >= 0.97 |d − rbc| (the flattening a >= 0.97 wherever R0 > 0;
  // the test takes 0.9 for room).
  const double reach = 1.2 * (1.0 + 0.6 * (1.0 + safety) * (1.0 + safety)) * 0.2005 + safety;
  if (std::abs(y) >= reach) return 0.0;
  const double d = std::sqrt((x - x0) * (x - x0) + (z - z0) * (z - z0));
  if (0.9 * std::abs(d - rbc) >= reach) return 0.0;
  const double s = (std::atan2(z - z0, -(x - x0)) - th1) / (th2 - th1);
  if (s < -safety || s > 1.075 + safety) return 0.0;
  const double xcs = x0 + (x - x0) * rbc / d, zcs = z0 + (z - z0) * rbc / d;
  double s1 = 1.0 - (s + 0.08 * std::tanh(30.0 * s)) / (1.0 + 0.08 * std::tanh(30.0));
  s1 = (s1 + 0.04 * std::tanh(60.0 * s1)) / (1.0 + 0.04 * std::tanh(60.0));
  s1 = std::sin(1.2 * s1) / std::sin(1.2);
  s1 = std::copysign(std::pow(std::abs(s1), 1.25), s1);
  const double x1 = 1.075 * s1;
  double R0 = 0.0, a = 1.0;
  if (x1 < 0.6333) {
    R0 = std::max(-1.2990 * x1 * x1 + 0.9490 * x1 + 0.0267, 0.0);
    a = 1.0 - 0.07 * (x1 - 0.6333) * x1 / 0.0488;  // flattened abdomen
  } else if (x1 <= 1.075) {
    R0 = std::max(-2.1667 * x1 * x1 + 3.4661 * x1 - 1.2194, 0.0);
  }
  R0 = 1.2 * (1.0 + 0.6 * (1.0 - s) * (1.0 - s)) * R0;
  const double R = std::sqrt((x - xcs) * (x - xcs) + y * y + (a * (z - zcs)) * (a * (z - zcs)));
  return (R < R0 + safety && R0 > 0.0) ? smooth_step(R, R0, h) : 0.0;
}

double head(const Vec3& p, double h, double safety) {
  const double xh = 0.58125, zh = -0.1, dxh = 0.5 * 0.2035, dzh = 0.5 * 0.297, a = 1.04;
  if (std::abs(p[1]) > dzh + safety || std::abs(p[2] - zh) > dzh + safety || std::abs(p[0] - xh) >= dxh + safety)
    return 0.0;
  const double q = (p[0] - xh) / dxh;
  if (q * q > 1.0) return 0.0;
  const double R = std::sqrt((a * p[1]) * (a * p[1]) + (p[2] - zh) * (p[2] - zh)), R0 = dzh * std::sqrt(1.0 - q * q);
  return R < R0 + safety ? smooth_step(R, R0, h) : 0.0;
}

double details(const Vec3& p, double h, double safety, BodyDetails what) {
  if (p[0] < -0.74 - safety || p[0] > 0.8 + safety || p[1] < -0.35 - safety || p[1] > 0.35 + safety ||
      p[2] < -0.38 - safety || p[2] > 0.1 + safety)
    return 0.0;
  const double side = p[1] > 0 ? 1.0 : -1.0;  // legs and antennae of the side the point is on
  const bool legs = what == BodyDetails::all || what == BodyDetails::legs;
  const bool antennae = what == BodyDetails::all || what == BodyDetails::antennae_proboscis;
  double chi = 0.0;
  if (legs)
    for (std::size_t l = 0; l < kLegs.size(); ++l) {
      // A segment's cylinder and end spheres lie within r + safety of the segment, so within
      // the box of the leg's points widened by its largest r + safety.
      const Leg& leg = kLegs[l];
      const LegBox& box = leg_boxes()[l];
      const double margin = box.r + safety;
      const Vec3 q{p[0], side * p[1], p[2]};  // mirrored to the leg's side
      bool outside = false;
      for (int a = 0; a < 3; ++a) outside = outside || q[a] < box.lo[a] - margin || q[a] > box.hi[a] + margin;
      if (outside) continue;
      for (int j = 0; j < 4; ++j)
        chi = std::max(chi, cylinder(p, {leg.x[j], side * leg.y[j], leg.z[j]},
                                     {leg.x[j + 1], side * leg.y[j + 1], leg.z[j + 1]}, leg.r[j], h, safety));
    }
  if (antennae) {
    chi = std::max(chi, cylinder(p, {kAntennaX[0], side * kAntennaY[0], kAntennaZ[0]},
                                 {kAntennaX[1], side * kAntennaY[1], kAntennaZ[1]}, kAntennaR, h, safety));
    chi = std::max(chi, cylinder(p, {kProboscisX[0], 0.0, kProboscisZ[0]}, {kProboscisX[1], 0.0, kProboscisZ[1]},
                                 kProboscisR, h, safety));
  }
  return chi;
}

// Wing outline coefficients (FLUSI wings_geometry.f90, case 'bumblebee'): R0 = a0/2 + Σ a_i cos + b_i sin.
constexpr double kWingA0 = 0.594557593733011;
constexpr std::array<double, 25> kWingA = {
    -0.0128037920989526, -0.106777418654552, 0.0380851289321982, 0.0330548081081197, -0.0178496286355627,
    -0.00328588543359649, 0.0108246924336137, -0.00489302388329943, -0.00708808441172961, 0.00518244772891516,
    0.00445979960844562, -0.000108072056165527, 0.00204437845603716, 0.00147176382618797, -0.00229559463098105,
    -0.000514633972391526, 0.00134150515430486, -0.000149860228261824, 9.01456938813568e-05, 0.00150639712261487,
    0.000914624010720407, -0.000737650894315551, -0.000843849923321745, -0.000354971670482499, -0.000382956472432449};
constexpr std::array<double, 25> kWingB = {
    -0.0158061138788171, 0.0308243584184200, -0.00903330410923372, -0.0185758334697500, -0.000924452934252486,
    -0.00242101213359519, -0.00204549530064489, 0.00291468131401423, -0.000140755032337495, -0.00135036427128534,
    0.00141285439042451, -0.000334215276598231, -0.00161521722061879, -0.000164055684312904, -0.000256278551727569,
    -0.000740258481681094, 0.000847498161852221, 0.00157442110960973, -0.000559835622451578, -0.000617498559228280,
    0.00115413452523474, 0.000322564770099778, -0.000917375185844477, 4.44819399488798e-05, 0.000710028654602170};

}  // namespace

double bumblebee_body(const Vec3& x, double h, double safety, BodyDetails what) {
  double chi = std::max(trunk(x, h, safety), head(x, h, safety));
  if (what != BodyDetails::none) chi = std::max(chi, details(x, h, safety, what));
  return chi;
}

namespace {

class BumblebeeBody : public BodyShape {
 public:
  explicit BumblebeeBody(BodyDetails d) : details_(d) {}
  std::string name() const override { return "bumblebee"; }
  double chi(const Vec3& x, const DrawScale& s) const override { return bumblebee_body(x, s.h, s.safety, details_); }
  // BB1 with legs and antennae: χ > 0 within 0.90 R + 0.9 h of x_c (sampled at h = R/16, R/32, R/192).
  double extent(const DrawScale&) const override { return 0.9; }

 private:
  BodyDetails details_;
};

}  // namespace

BodyShapePtr make_bumblebee_body(BodyDetails details) { return std::make_shared<BumblebeeBody>(details); }

const FourierWing& bumblebee_wing() {
  static const FourierWing w("bumblebee", {kWingA0, {kWingA.begin(), kWingA.end()}, {kWingB.begin(), kWingB.end()},
                                           -0.1, 0.501549263807117});
  return w;
}

const WingRadiusBounds& wing_radius_bounds() { return bumblebee_wing().bounds(); }

WingShapePtr make_bumblebee_wing() {
  // The one outline, shared: its tables are built once.
  return std::shared_ptr<const WingShape>(&bumblebee_wing(), [](const WingShape*) {});
}

}  // namespace wingbeat::insect
