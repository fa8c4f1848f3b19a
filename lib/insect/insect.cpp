#include "insect/insect.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

Insect::Insect(const InsectParameters& p, std::array<double, 3> box) : p_(p), box_(box) {
  pose_.centre = p.centre;
  pose_.body = rigidbody::global_to_body(p.attitude);
}

Vec3 Insect::hinge(Side side) const {
  return pose_.centre + pose_.body.transpose() * (side == Side::left ? p_.pivot_left : p_.pivot_right);
}

double Insect::body_reach() const {
  const double extent = p_.body->extent(scale());
  return extent == 0.0 ? 0.0 : extent + safety() + 2.0 * p_.smooth;
}

double Insect::reach() const {
  // The wing's span beyond the hinge with 0.005 R of room (the outline is sampled), and at
  // least 1.01 R (what the bee always had: its span is 1.0003 R).
  const double span = std::max(1.01, p_.wing->span() + 0.005);
  double wings = 0.0;
  if (p_.left_wing) wings = std::max(wings, p_.pivot_left.norm() + span);
  if (p_.right_wing) wings = std::max(wings, p_.pivot_right.norm() + span);
  return std::max(p_.body->extent(scale()), wings) + safety() + 2.0 * p_.smooth;
}

std::array<std::array<int, 3>, 2> Insect::index_box(const std::array<double, 3>& spacing) const {
  const double r = reach();
  std::array<std::array<int, 3>, 2> box{};
  for (int a = 0; a < 3; ++a) {
    box[0][a] = static_cast<int>(std::floor((pose_.centre[a] - r) / spacing[a]));
    box[1][a] = static_cast<int>(std::ceil(2.0 * r / spacing[a])) + 2;
  }
  return box;
}

penal::RegionBall Insect::region_ball(const std::array<double, 3>& spacing) const {
  // index_box starts at floor((c − r)/h), so the centre c/h lies in the box's cells [r/h, r/h + 1).
  penal::RegionBall ball;
  for (int a = 0; a < 3; ++a) ball.radius[a] = ball.centre_lo[a] = reach() / spacing[a];
  return ball;
}

InsectState Insect::state(double t) const {
  InsectState s;
  s.body = pose_.body;
  const WingMotion* k[2] = {p_.left.get(), p_.right.get()};
  const Side sides[2] = {Side::left, Side::right};
  for (int w = 0; w < 2; ++w) {
    s.angles[w] = k[w]->at(t);
    s.wing[w] = wing_rotation(sides[w], s.angles[w], p_.eta);
    s.omega_wing[w] = wing_angular_velocity(sides[w], s.angles[w]);
  }
  return s;
}

Vec3 Insect::relative(double x, double y, double z) const {
  const Vec3& c = pose_.centre;
  Vec3 r{x - c[0], y - c[1], z - c[2]};
  if (p_.periodic)
    for (int a = 0; a < 3; ++a) r[a] = penal::periodic_offset(r[a] + c[a], c[a], box_[a]);
  return r;
}

void Insect::draw_body(penal::MaskRegion& region) const {
  const double r = body_reach();
  if (r == 0.0) return;
  const Mat3& body = pose_.body;
  const Mat3 to_global = body.transpose();
  const DrawScale scale = this->scale();
  // Only the body's bounding box: a free body is redrawn every right-hand side, and its box is
  // a fifth of the region the wings need.
  const Vec3& c = pose_.centre;
  const std::array<double, 3> lo{c[0] - r, c[1] - r, c[2] - r}, hi{c[0] + r, c[1] + r, c[2] + r};
  region.draw([&](double x, double y, double z) {
    const Vec3 xb = body * relative(x, y, z);
    penal::SolidPoint out{p_.body->chi(xb, scale), {0, 0, 0}, p_.first_colour};
    if (pose_.moving && out.chi > 0.0) {  // u_s = M^T (Ω_b × x_b) + v_c (FLUSI's draw_insect_body)
      const Vec3 us = to_global * pose_.omega.cross(xb) + pose_.velocity;
      out.us = {us[0], us[1], us[2]};
    }
    return out;
  }, false, lo, hi);
}

void Insect::draw_wings(penal::MaskRegion& region, double t) const {
  const InsectState s = state(t);
  const double h = p_.smooth, half = 0.5 * p_.wing_thickness;
  const WingShape& shape = *p_.wing;
  const WingBox extent = shape.box();
  const DrawScale scale = this->scale();
  const Mat3 body_to_global = s.body.transpose();
  const Vec3 pivots[2] = {p_.pivot_left, p_.pivot_right};
  const bool present[2] = {p_.left_wing, p_.right_wing};
  for (int w : {1, 0}) {  // right wing first, then left (FLUSI's order)
    if (!present[w]) continue;
    // Where χ > 0 in the wing frame: within h of the outline's box in x and y, and |x_w,z| <
    // half + h (the thickness step is 0 beyond; WingShape's contract). The shape is only
    // evaluated there; the global bounding box of that plate, through the wing's rotation, is
    // all the region draws.
    const Vec3 lo_w{extent.x_min - h, extent.y_min - h, -half - h};
    const Vec3 hi_w{extent.x_max + h, extent.y_max + h, half + h};
    const Mat3 wing_to_global = body_to_global * s.wing[w].transpose();
    const Vec3 hinge = this->hinge(w == 0 ? Side::left : Side::right);
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 xw{corner & 1 ? hi_w[0] : lo_w[0], corner & 2 ? hi_w[1] : lo_w[1], corner & 4 ? hi_w[2] : lo_w[2]};
      const Vec3 x = hinge + wing_to_global * xw;
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], x[a]), hi[a] = std::max(hi[a], x[a]);
    }
    for (int a = 0; a < 3; ++a) lo[a] -= 1e-9, hi[a] += 1e-9;  // the rotation's round-off
    region.draw([&](double x, double y, double z) {
      penal::SolidPoint out{0.0, {0, 0, 0}, wing_colour(w == 0 ? Side::left : Side::right)};
      const Vec3 xb = s.body * relative(x, y, z);
      const Vec3 xw = s.wing[w] * (xb - pivots[w]);
      if (xw[0] < lo_w[0] || xw[0] > hi_w[0] || xw[1] < lo_w[1] || xw[1] > hi_w[1] || std::abs(xw[2]) > hi_w[2])
        return out;
      out.chi = shape.chi(xw, scale);
      if (out.chi == 0.0) return out;  // the region keeps what it has there
      // v_b = M_wing^T (ω_w × x_w), plus the body's motion M_body v_c + Ω_b × x_b (FLUSI's order)
      Vec3 vb = s.wing[w].transpose() * s.omega_wing[w].cross(xw);
      if (pose_.moving) vb += s.body * pose_.velocity + pose_.omega.cross(xb);
      const Vec3 us = body_to_global * vb;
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
    region.erase_colours_from(p_.first_colour + 1);  // the region holds this insect alone
  }
  draw_wings(region, t);
}

}  // namespace wingbeat::insect
