#pragma once
/// \file insect.hpp
/// One insect: body attitude and position, the two wings' hinges and kinematics, and the
/// drawing of its mask, colours (FLUSI's 1 body, 2 left wing, 3 right wing, shifted by five per
/// earlier insect) and solid velocity into a mask region, following FLUSI's Draw_Insect
/// (MODEL.md §0.4, §3.2): body first, then right and left wing, a wing point taking over where
/// its χ is not smaller (FLUSI's `mask <= mask_wing`). The pose says where the body is and how
/// it moves (tethered: at rest).

#include <array>

#include "insect/bumblebee.hpp"
#include "insect/kinematics.hpp"
#include "insect/shapes.hpp"
#include "penalization/mask_store.hpp"

namespace wingbeat::insect {

struct InsectParameters {
  Vec3 centre{0, 0, 0};                  ///< body centre x_c (global)
  rigidbody::YawPitchRoll attitude;      ///< radians
  double eta = 0.0;                      ///< stroke-plane angle, radians
  Vec3 pivot_left{0, 0, 0}, pivot_right{0, 0, 0};  ///< hinges in the body frame
  double wing_thickness = 0.0;           ///< absolute (FLUSI default 4 dx)
  double smooth = 0.0;                   ///< smooth-step half-width h (FLUSI: max spacing)
  BodyShapePtr body = make_bumblebee_body(BodyDetails::all);  ///< FLUSI's BodyType (registry.hpp)
  WingShapePtr wing = make_bumblebee_wing();                   ///< FLUSI's WingShape, both wings
  /// FLUSI's BodyMotion; null: tethered at centre, attitude. A moving one sets the pose at each
  /// right-hand side (InsectTerm); a free one is the InsectTerm's rigid body.
  BodyMotionPtr motion;
  bool left_wing = true, right_wing = true;
  bool periodic = false;                 ///< periodize x − x_c into [−L/2, L/2)
  int first_colour = 1;                  ///< the body's colour; left wing +1, right wing +2
  WingMotionPtr left = wing_at_rest(), right = wing_at_rest();
};

/// Frames and angular velocities of the insect at one time.
struct InsectState {
  Mat3 body;                             ///< global -> body
  std::array<Mat3, 2> wing;              ///< body -> wing, [0] left, [1] right
  std::array<Vec3, 2> omega_wing;        ///< wing angular velocity in the wing frame
  std::array<WingAngles, 2> angles;
};

class Insect {
 public:
  /// Starts at the parameters' tethered pose (centre, attitude, at rest).
  Insect(const InsectParameters& p, std::array<double, 3> box);

  void set_pose(const BodyPose& pose) { pose_ = pose; }
  const BodyPose& pose() const { return pose_; }
  /// The wing hinges in global coordinates, at the current pose.
  Vec3 hinge(Side side) const;
  InsectState state(double t) const;
  /// Clears the region, then draws body and wings at time t.
  void draw(penal::MaskRegion& region, double t) const;
  /// The two halves of draw(): the body (max rule), and the wings over what is there (a wing
  /// point takes over where its χ is not smaller).
  void draw_body(penal::MaskRegion& region) const;
  void draw_wings(penal::MaskRegion& region, double t) const;
  /// FLUSI's tethered redraw (delete_old_mask): the body is drawn once, and each later call
  /// erases the wing-coloured points — body points a wing covered before are lost with them —
  /// and draws the wings again. Kept to reproduce FLUSI's references; draw() is the exact mask.
  void redraw_like_flusi(penal::MaskRegion& region, double t, bool first) const;
  const InsectParameters& parameters() const { return p_; }
  int body_colour() const { return p_.first_colour; }
  int wing_colour(Side side) const { return p_.first_colour + (side == Side::left ? 1 : 2); }
  /// FLUSI's pre-test margin: 3.5 h.
  double safety() const { return 3.5 * p_.smooth; }
  DrawScale scale() const { return {p_.smooth, safety(), p_.wing_thickness}; }
  /// Radius about the centre of a ball holding everything the insect draws (body, wings at
  /// any angle, smoothing margins): the size of its mask region.
  double reach() const;
  /// The same for the body alone (0 without one): its drawing is restricted to that box.
  double body_reach() const;
  /// The grid-index box of that ball about the current centre: {start, extent} per axis.
  std::array<std::array<int, 3>, 2> index_box(const std::array<double, 3>& spacing) const;
  /// The ball itself, relative to index_box (the same wherever the centre is): the region
  /// keeps only its points, about half of the box's.
  penal::RegionBall region_ball(const std::array<double, 3>& spacing) const;

 private:
  Vec3 relative(double x, double y, double z) const;  // x − x_c, periodized if asked

  InsectParameters p_;
  std::array<double, 3> box_;
  BodyPose pose_;
};

}  // namespace wingbeat::insect
