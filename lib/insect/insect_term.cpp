#include "insect/insect_term.hpp"

#include <cstdio>

namespace wingbeat::insect {

InsectTerm::InsectTerm(const Insect& insect, penal::MaskRegion& region, penal::Penalization& penalization,
                       WingInertia inertia, BodyRedraw redraw)
    : insect_(insect), region_(region), penalization_(penalization), inertia_(inertia), redraw_(redraw) {
  // The tethered body does not move: draw it once and keep it.
  region_.clear();
  insect_.draw_body(region_);
  body_chi_.resize(region_.size());
  body_colour_.resize(region_.size());
  for (std::size_t k = 0; k < region_.size(); ++k) body_chi_[k] = region_.chi(k), body_colour_[k] = region_.colour(k);
  penalization_.set_centre({insect.parameters().centre[0], insect.parameters().centre[1], insect.parameters().centre[2]});
  before_rhs(0.0);
}

std::string InsectTerm::name() const {
  char b[160];
  std::snprintf(b, sizeof b, "insect: bumblebee, tethered, %zu mask points on this rank, wing thickness %.4g",
                region_.size(), insect_.parameters().wing_thickness);
  return b;
}

void InsectTerm::before_rhs(double t) {
  if (t == drawn_at_) return;
  if (redraw_ == BodyRedraw::keep) {
    for (std::size_t k = 0; k < region_.size(); ++k) region_.set_point(k, body_chi_[k], body_colour_[k]);
    insect_.draw_wings(region_, t);
  } else {
    insect_.redraw_like_flusi(region_, t, false);
  }
  drawn_at_ = t;
  const auto& p = insect_.parameters();
  const Mat3 to_global = rigidbody::global_to_body(p.attitude).transpose();
  const Vec3 hinge_l = p.centre + to_global * p.pivot_left, hinge_r = p.centre + to_global * p.pivot_right;
  penalization_.set_part_centre(1, {p.centre[0], p.centre[1], p.centre[2]});
  penalization_.set_part_centre(2, {hinge_l[0], hinge_l[1], hinge_l[2]});
  penalization_.set_part_centre(3, {hinge_r[0], hinge_r[1], hinge_r[2]});
}

void InsectTerm::add_spectral(const fft::VectorField&, fft::VectorField&, double t) {
  // The penalization has just measured the loads at t; the powers need the wings' motion at t.
  const InsectState s = insect_.state(t);
  const auto& p = insect_.parameters();
  Mat3 J;
  J << inertia_.xx, inertia_.xy, 0, inertia_.xy, inertia_.yy, 0, 0, 0, inertia_.zz;
  const Side sides[2] = {Side::left, Side::right};
  for (int w = 0; w < 2; ++w) {
    const auto& loads = penalization_.part(2 + w);
    const Vec3 omega_g = s.body.transpose() * s.wing[w].transpose() * s.omega_wing[w];
    Vec3 m;
    for (int c = 0; c < 3; ++c) m[c] = loads.moment[c] + loads.moment_unst[c];
    const Vec3 a = wing_angular_acceleration(sides[w], w == 0 ? p.left : p.right, t, p.eta, s.body);
    const Vec3& om = s.omega_wing[w];
    const double inertial = om.dot(J * a + om.cross(J * om));
    penalization_.set_power(2 + w, -m.dot(omega_g), inertial);
  }
}

std::vector<std::string> InsectTerm::kinematics_columns() {
  return {"time", "xc_body_g", "yc_body", "zc_body", "psi", "beta", "gamma", "eta_stroke", "alpha_l", "phi_l",
          "theta_l", "alpha_r", "phi_r", "theta_r", "rot_l_x", "rot_l_y", "rot_l_z", "rot_r_x", "rot_r_y", "rot_r_z",
          "rot_dt_l_x", "rot_dt_l_y", "rot_dt_l_z", "rot_dt_r_x", "rot_dt_r_y", "rot_dt_r_z"};
}

std::vector<double> InsectTerm::kinematics_row(double t) const {
  const auto& p = insect_.parameters();
  const InsectState s = insect_.state(t);
  std::vector<double> row{t, p.centre[0], p.centre[1], p.centre[2], p.attitude.roll, p.attitude.pitch,
                          p.attitude.yaw, p.eta};
  for (int w = 0; w < 2; ++w) row.insert(row.end(), {s.angles[w].alpha, s.angles[w].phi, s.angles[w].theta});
  for (int w = 0; w < 2; ++w) row.insert(row.end(), {s.omega_wing[w][0], s.omega_wing[w][1], s.omega_wing[w][2]});
  for (int w = 0; w < 2; ++w) {
    const Vec3 a = wing_angular_acceleration(w == 0 ? Side::left : Side::right, w == 0 ? p.left : p.right, t, p.eta, s.body);
    row.insert(row.end(), {a[0], a[1], a[2]});
  }
  return row;
}

}  // namespace wingbeat::insect
