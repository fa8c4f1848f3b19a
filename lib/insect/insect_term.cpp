#include "insect/insect_term.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "insect/bee_units.hpp"

namespace wingbeat::insect {

InsectTerm::InsectTerm(Insect& insect, penal::MaskRegion& region, penal::Penalization& penalization,
                       WingInertia inertia, BodyRedraw redraw, std::optional<FreeFlightParameters> free,
                       std::array<double, 3> spacing)
    : insect_(insect), region_(region), penalization_(penalization), inertia_(inertia), redraw_(redraw),
      spacing_(spacing) {
  if (insect_.body_colour() + penal::kColoursPerInsect > penalization_.colours())
    throw std::invalid_argument("insect term: colours " + std::to_string(insect_.body_colour()) + " .. " +
                                std::to_string(insect_.body_colour() + penal::kColoursPerInsect - 1) +
                                " but the penalization keeps loads for " + std::to_string(penalization_.colours()));
  const BodyMotion* motion = insect_.parameters().motion.get();
  prescribed_ = motion != nullptr && motion->moves() && !motion->free();
  if (free) {
    body_.emplace(free->body, free->initial);
    fluid_loads_ = free->fluid_loads;
  } else if (prescribed_) {
    // A prescribed moving body is drawn whole at each right-hand side (FLUSI's body_moves).
  } else {
    // The tethered body does not move: draw it once and keep it.
    region_.clear();
    insect_.draw_body(region_);
    for (std::size_t k = 0; k < region_.size(); ++k)
      if (region_.chi(k) != 0.0 || region_.colour(k) != 0) body_points_.push_back({k, region_.chi(k), region_.colour(k)});
    body_points_.shrink_to_fit();
  }
  before_rhs(0.0);
}

std::string InsectTerm::name() const {
  char b[200];
  const auto& p = insect_.parameters();
  const std::string body_name = p.body->name() == "nobody" ? "wings only" : p.body->name();
  const char* shape = body_name.c_str();
  const int k = number();
  if (body_)
    std::snprintf(b, sizeof b, "insect %d: %s, free flight (mass %.6g, inertia roll/pitch/yaw %.6g %.6g %.6g, "
                  "gravity %.6g%s), %zu mask points on this rank", k, shape, body_->parameters().mass,
                  body_->parameters().inertia[0], body_->parameters().inertia[1], body_->parameters().inertia[2],
                  body_->parameters().gravity, fluid_loads_ ? "" : ", fluid loads OFF", region_.size());
  else
    std::snprintf(b, sizeof b, "insect %d: %s, %s, %zu mask points on this rank, wing thickness %.4g", k, shape,
                  prescribed_ ? ("BodyMotion=" + p.motion->name()).c_str() : "tethered", region_.size(),
                  p.wing_thickness);
  return b;
}

namespace {

/// The body pose a free insect's rigid-body state describes.
BodyPose pose_of(const rigidbody::State& s) {
  BodyPose pose;
  pose.centre = {s[rigidbody::X], s[rigidbody::X + 1], s[rigidbody::X + 2]};
  pose.body = rigidbody::global_to_body(rigidbody::attitude(s));
  pose.velocity = {s[rigidbody::VX], s[rigidbody::VX + 1], s[rigidbody::VX + 2]};
  pose.omega = {s[rigidbody::OMEGA_X], s[rigidbody::OMEGA_X + 1], s[rigidbody::OMEGA_X + 2]};
  pose.moving = true;
  return pose;
}

}  // namespace

void InsectTerm::draw_free(double t) {
  const BodyPose pose = pose_of(body_->state());
  insect_.set_pose(pose);
  region_.move_to(insect_.index_box(spacing_)[0]);
  // The region may now share points with another insect's or the inlet's: the store lists them
  // anew when the box moves, and the max rule decides there (MaskStore).
  insect_.draw(region_, t);
}

void InsectTerm::before_rhs(double t) {
  if (t == drawn_at_) return;
  if (body_) {
    draw_free(t);
  } else if (prescribed_) {
    insect_.set_pose(insect_.parameters().motion->pose(t));
    region_.move_to(insect_.index_box(spacing_)[0]);
    insect_.draw(region_, t);
  } else if (redraw_ == BodyRedraw::keep) {
    region_.clear();  // what set_point leaves at a point the body does not reach
    for (const BodyPoint& b : body_points_) region_.set_point(b.k, b.chi, b.colour);
    insect_.draw_wings(region_, t);
  } else {
    insect_.redraw_like_flusi(region_, t, false);
  }
  drawn_at_ = t;
  // This insect's colours take their totals about its centre, the wings' moments about their hinges.
  const Vec3& c = insect_.pose().centre;
  const Vec3 hinge_l = insect_.hinge(Side::left), hinge_r = insect_.hinge(Side::right);
  const int body = insect_.body_colour();
  for (int col = body; col < body + penal::kColoursPerInsect; ++col) penalization_.set_owner_centre(col, {c[0], c[1], c[2]});
  penalization_.set_part_centre(body, {c[0], c[1], c[2]});
  penalization_.set_part_centre(insect_.wing_colour(Side::left), {hinge_l[0], hinge_l[1], hinge_l[2]});
  penalization_.set_part_centre(insect_.wing_colour(Side::right), {hinge_r[0], hinge_r[1], hinge_r[2]});
}

penal::PartLoads InsectTerm::loads() const {
  return penalization_.total(insect_.body_colour(), penal::kColoursPerInsect);
}

void InsectTerm::after_step(fft::VectorField&, double t) {
  if (!body_) return;
  // The loads of the step's right-hand side, at t_n (the fluid's old level, FLUSI's cal_drag).
  Vec3 force{0, 0, 0}, moment{0, 0, 0};
  if (fluid_loads_) {
    const penal::PartLoads total = loads();
    for (int c = 0; c < 3; ++c) {
      force[c] = total.force[c] + total.force_unst[c];
      moment[c] = total.moment[c] + total.moment_unst[c];  // about the centre x_c
    }
  }
  body_->step(t - body_->time(), force, moment);
}

std::string InsectTerm::state_name() const {
  if (!body_) return "";
  const int k = number();
  return k == 1 ? "free_flight" : "free_flight_insect" + std::to_string(k);
}

std::vector<double> InsectTerm::save_state() const {
  if (!body_) return {};
  const auto& s = body_->state();
  const auto& h = body_->rhs_history();
  std::vector<double> v(s.begin(), s.end());
  v.insert(v.end(), h.begin(), h.end());
  v.insert(v.end(), {body_->clock().time(), static_cast<double>(body_->clock().step()), body_->clock().last_dt()});
  return v;
}

void InsectTerm::restore_state(const std::vector<double>& v) {
  if (!body_) return;
  constexpr std::size_t n = std::tuple_size_v<rigidbody::State>;
  if (v.size() != 2 * n + 3)
    throw std::invalid_argument("free-flight state of " + std::to_string(v.size()) + " values, expected " +
                                std::to_string(2 * n + 3) + " (STATE, its AB2 history, time, step, last dt)");
  rigidbody::State s{}, h{};
  std::copy(v.begin(), v.begin() + n, s.begin());
  std::copy(v.begin() + n, v.begin() + 2 * n, h.begin());
  body_->restore(s, h, time::Ab2Clock(v[2 * n], static_cast<long>(v[2 * n + 1]), v[2 * n + 2]));
  // The restored pose at once (kinematics.t reads it before the first step), its mask at the
  // next right-hand side.
  insect_.set_pose(pose_of(s));
  drawn_at_ = -1e300;
}

void InsectTerm::add_spectral(const fft::VectorField&, fft::VectorField&, double t) {
  // The penalization has just measured the loads at t; the powers need the wings' motion at t.
  // A later stage of a Runge–Kutta step measures nothing: the powers stay the step start's too.
  if (penalization_.time() != t) return;
  const InsectState s = insect_.state(t);
  Mat3 J;
  J << inertia_.xx, inertia_.xy, 0, inertia_.xy, inertia_.yy, 0, 0, 0, inertia_.zz;
  const Side sides[2] = {Side::left, Side::right};
  for (int w = 0; w < 2; ++w) {
    const int colour = insect_.wing_colour(sides[w]);
    const auto& loads = penalization_.part(colour);
    const Vec3 omega_g = s.body.transpose() * s.wing[w].transpose() * s.omega_wing[w];
    Vec3 m;
    for (int c = 0; c < 3; ++c) m[c] = loads.moment[c] + loads.moment_unst[c];
    const Vec3 a = acceleration(sides[w], t, s.body);
    const Vec3& om = s.omega_wing[w];
    const double inertial = om.dot(J * a + om.cross(J * om));
    penalization_.set_power(colour, -m.dot(omega_g), inertial);
  }
}

std::vector<std::string> InsectTerm::insect_state_columns() {
  std::vector<std::string> c = rigidbody::RigidBody::columns();
  for (int k = 14; k <= 20; ++k) c.push_back("state" + std::to_string(k));
  return c;
}

std::vector<double> InsectTerm::insect_state_row() const {
  std::vector<double> row = body_->row();
  row.resize(row.size() + 7, 0.0);
  return row;
}

std::vector<std::string> InsectTerm::body_columns(bool with_u_inf) {
  std::vector<std::string> c{"time", "yaw_deg", "pitch_deg", "roll_deg", "Omega_roll_deg_s", "Omega_pitch_deg_s",
                             "Omega_yaw_deg_s", "Omega_abs_deg_s", "speed_Rf"};
  if (with_u_inf) c.push_back("speed/u_inf");
  return c;
}

std::vector<double> InsectTerm::body_row(double u_inf, double frequency) const {
  const rigidbody::State& s = body_->state();
  const rigidbody::YawPitchRoll a = rigidbody::yaw_pitch_roll(rigidbody::attitude(s));
  const double deg = 180.0 / std::numbers::pi;
  const Vec3 omega{s[rigidbody::OMEGA_X], s[rigidbody::OMEGA_X + 1], s[rigidbody::OMEGA_X + 2]};
  const double speed = Vec3{s[rigidbody::VX], s[rigidbody::VX + 1], s[rigidbody::VX + 2]}.norm();
  std::vector<double> row{body_->time(), a.yaw * deg, a.pitch * deg, a.roll * deg};
  for (int c = 0; c < 3; ++c) row.push_back(degrees_per_second(omega[c], frequency));
  row.push_back(degrees_per_second(omega.norm(), frequency));
  row.push_back(speed);
  if (u_inf > 0.0) row.push_back(speed / u_inf);
  return row;
}

Vec3 InsectTerm::acceleration(Side side, double t, const Mat3& body) const {
  const auto& p = insect_.parameters();
  const WingMotion& k = side == Side::left ? *p.left : *p.right;
  if (!prescribed_) return wing_angular_acceleration(side, k, t, p.eta, body);
  return wing_angular_acceleration(side, k, t, p.eta, body, p.motion->pose(t + kAccelerationStep).body);
}

std::vector<std::string> InsectTerm::kinematics_columns() {
  return {"time", "xc_body_g", "yc_body", "zc_body", "psi", "beta", "gamma", "eta_stroke", "alpha_l", "phi_l",
          "theta_l", "alpha_r", "phi_r", "theta_r", "rot_l_x", "rot_l_y", "rot_l_z", "rot_r_x", "rot_r_y", "rot_r_z",
          "rot_dt_l_x", "rot_dt_l_y", "rot_dt_l_z", "rot_dt_r_x", "rot_dt_r_y", "rot_dt_r_z"};
}

std::vector<double> InsectTerm::kinematics_row(double t) const {
  const auto& p = insect_.parameters();
  Insect at_t = insect_;  // a prescribed body is where its motion puts it at t
  if (prescribed_) at_t.set_pose(p.motion->pose(t));
  const InsectState s = at_t.state(t);
  const Vec3& c = at_t.pose().centre;
  // Tethered: the parameter file's angles as given; free: those of the body's quaternion;
  // prescribed: the motion's at t.
  const rigidbody::YawPitchRoll a = body_        ? rigidbody::yaw_pitch_roll(rigidbody::attitude(body_->state()))
                                    : prescribed_ ? p.motion->pose(t).attitude
                                                  : p.attitude;
  std::vector<double> row{t, c[0], c[1], c[2], a.roll, a.pitch, a.yaw, p.eta};
  for (int w = 0; w < 2; ++w) row.insert(row.end(), {s.angles[w].alpha, s.angles[w].phi, s.angles[w].theta});
  for (int w = 0; w < 2; ++w) row.insert(row.end(), {s.omega_wing[w][0], s.omega_wing[w][1], s.omega_wing[w][2]});
  for (int w = 0; w < 2; ++w) {
    const Vec3 a = acceleration(w == 0 ? Side::left : Side::right, t, s.body);
    row.insert(row.end(), {a[0], a[1], a[2]});
  }
  return row;
}

}  // namespace wingbeat::insect
