#include "insect/insect.hpp"

#include <cmath>
#include <numbers>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

Insect::Insect(const InsectParameters& p, std::array<double, 3> box) : p_(p), box_(box) {}

InsectState Insect::state(double t) const {
  InsectState s;
  s.body = rigidbody::global_to_body(p_.attitude);
  const FourierKinematics* k[2] = {&p_.left, &p_.right};
  const Side sides[2] = {Side::left, Side::right};
  for (int w = 0; w < 2; ++w) {
    s.angles[w] = k[w]->at(t);
    s.wing[w] = wing_rotation(sides[w], s.angles[w], p_.eta);
    s.omega_wing[w] = wing_angular_velocity(sides[w], s.angles[w]);
  }
  return s;
}

Vec3 Insect::relative(double x, double y, double z) const {
  Vec3 r{x - p_.centre[0], y - p_.centre[1], z - p_.centre[2]};
  if (p_.periodic)
    for (int a = 0; a < 3; ++a) r[a] = penal::periodic_offset(r[a] + p_.centre[a], p_.centre[a], box_[a]);
  return r;
}

void Insect::draw_body(penal::MaskRegion& region) const {
  if (!p_.body) return;
  const Mat3 body = rigidbody::global_to_body(p_.attitude);
  const double h = p_.smooth, safety = this->safety();
  region.draw([&](double x, double y, double z) {
    return penal::SolidPoint{bumblebee_body(body * relative(x, y, z), h, safety, p_.details), {0, 0, 0}, 1};
  });
}

void Insect::draw_wings(penal::MaskRegion& region, double t) const {
  const InsectState s = state(t);
  const double h = p_.smooth, safety = this->safety(), half = 0.5 * p_.wing_thickness;
  const WingOutline& outline = bumblebee_wing();
  const Mat3 body_to_global = s.body.transpose();
  const Vec3 pivots[2] = {p_.pivot_left, p_.pivot_right};
  const bool present[2] = {p_.left_wing, p_.right_wing};
  for (int w : {1, 0}) {  // right wing first, then left (FLUSI's order)
    if (!present[w]) continue;
    // The wing's bounding box in global coordinates: its outline's extent in the wing frame,
    // the thickness and the smoothing margin, through the wing's rotation (drawing only there).
    const Vec3 lo_w{wing_extent().x_min - safety, wing_extent().y_min - safety, -half - safety};
    const Vec3 hi_w{wing_extent().x_max + safety, wing_extent().y_max + safety, half + safety};
    const Mat3 wing_to_global = body_to_global * s.wing[w].transpose();
    const Vec3 hinge = p_.centre + body_to_global * pivots[w];
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 xw{corner & 1 ? hi_w[0] : lo_w[0], corner & 2 ? hi_w[1] : lo_w[1], corner & 4 ? hi_w[2] : lo_w[2]};
      const Vec3 x = hinge + wing_to_global * xw;
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], x[a]), hi[a] = std::max(hi[a], x[a]);
    }
    region.draw([&](double x, double y, double z) {
      penal::SolidPoint out{0.0, {0, 0, 0}, 2 + w};
      const Vec3 xw = s.wing[w] * (s.body * relative(x, y, z) - pivots[w]);
      if (xw[1] < -safety || xw[1] > 1.0 + safety || std::abs(xw[0]) > 1.0 + safety ||
          std::abs(xw[2]) > half + safety)
        return out;
      const double theta = (std::atan2(xw[1] - outline.yc, xw[0] - outline.xc) + std::numbers::pi) /
                           (2.0 * std::numbers::pi);
      const double R = std::hypot(xw[0] - outline.xc, xw[1] - outline.yc);
      out.chi = penal::smooth_step(R, outline.radius(theta), h) * penal::smooth_step(std::abs(xw[2]), half, h);
      const Vec3 us = body_to_global * (s.wing[w].transpose() * s.omega_wing[w].cross(xw));  // ω × x_w
      out.us = {us[0], us[1], us[2]};
      return out;
    }, true, lo, hi);
  }
}

void Insect::draw(penal::MaskRegion& region, double t) const {
  region.clear();
  draw_body(region);
  draw_wings(region, t);
}

void Insect::redraw_like_flusi(penal::MaskRegion& region, double t, bool first) const {
  if (first) {
    region.clear();
    draw_body(region);
  } else {
    region.erase_colours_from(2);
  }
  draw_wings(region, t);
}

}  // namespace wingbeat::insect
