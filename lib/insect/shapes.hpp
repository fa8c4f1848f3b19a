#pragma once
/// \file shapes.hpp
/// The four kinds of part an insect is made of, each an interface with one small type per FLUSI
/// name behind it (FLUSI's BodyType, WingShape, FlappingMotion_*, BodyMotion): a body shape, a
/// wing shape, a wing motion and a body motion. The insect that draws itself knows only these
/// interfaces; which names exist is said once, in registry.hpp.

#include <memory>
#include <optional>
#include <string>

#include "rigidbody/rotation.hpp"

namespace wingbeat::insect {

using rigidbody::Mat3;
using rigidbody::Vec3;

/// The drawing's scales, known once the grid is: h the smooth-step half-width (FLUSI: max
/// spacing), safety the pre-tests' margin (FLUSI: 3.5 h), the wing thickness (absolute; FLUSI's
/// coin takes it as its thickness too).
struct DrawScale {
  double h = 0.0;
  double safety = 0.0;
  double wing_thickness = 0.0;
};

/// The wing hinges in the body frame.
struct Hinges {
  Vec3 left, right;
};

/// A body shape: χ at a point of the body frame, and the radius about the body centre within
/// which χ can be > 0 (before the smoothing margins; 0: no body is drawn).
class BodyShape {
 public:
  virtual ~BodyShape() = default;
  virtual std::string name() const = 0;
  virtual double chi(const Vec3& x_body, const DrawScale& s) const = 0;
  virtual double extent(const DrawScale& s) const = 0;
  /// Hinges the shape imposes whatever x_pivot_l/r say (FLUSI's jerry), or none.
  virtual std::optional<Hinges> fixed_hinges() const { return std::nullopt; }
};

/// The box of a wing's outline in its wing plane (x chordwise, y spanwise), about the hinge.
struct WingBox {
  double x_min, x_max, y_min, y_max;
};

/// A wing shape: χ at a point of the wing frame (outline in the plane times FLUSI's thickness
/// step), the outline's box, and its span: the largest distance of an outline point from the
/// hinge. χ is 0 wherever the point lies more than h outside the box or h + thickness/2 off the
/// plane; the insect skips those points without asking.
class WingShape {
 public:
  virtual ~WingShape() = default;
  virtual std::string name() const = 0;
  virtual double chi(const Vec3& x_wing, const DrawScale& s) const = 0;
  virtual WingBox box() const = 0;
  virtual double span() const = 0;
};

/// Angles of one wing, radians, and their rates (rad per period).
struct WingAngles {
  double phi = 0, alpha = 0, theta = 0;     ///< stroke (positional), feathering, deviation
  double dphi = 0, dalpha = 0, dtheta = 0;
};

/// A wing motion: the three angles and their rates at time t.
class WingMotion {
 public:
  virtual ~WingMotion() = default;
  virtual std::string name() const = 0;
  virtual WingAngles at(double t) const = 0;
};

/// Where the body is and how it moves (its centre x_c is also the moments' centre).
struct BodyPose {
  Vec3 centre{0, 0, 0};
  Mat3 body = Mat3::Identity();  ///< global -> body
  Vec3 velocity{0, 0, 0};        ///< of the centre, global frame
  Vec3 omega{0, 0, 0};           ///< body angular velocity, body frame
  bool moving = false;           ///< false: u_s = 0 on the body (tethered)
  rigidbody::YawPitchRoll attitude;  ///< the prescribed angles (kinematics.t; not kept in free flight)
};

/// The body's initial (or tethered) place: FLUSI's x0, v0, yawpitchroll_0.
struct BodyStart {
  Vec3 centre{0, 0, 0};
  Vec3 velocity{0, 0, 0};
  rigidbody::YawPitchRoll attitude;
};

/// A body motion: the pose at time t (prescribed), or a free rigid body (its pose comes from
/// the 13 ODEs the insect term steps; pose() is then the start).
class BodyMotion {
 public:
  virtual ~BodyMotion() = default;
  virtual std::string name() const = 0;
  virtual BodyPose pose(double t) const = 0;
  /// false: the pose never changes (the body is drawn once).
  virtual bool moves() const = 0;
  virtual bool free() const { return false; }
};

using BodyShapePtr = std::shared_ptr<const BodyShape>;
using WingShapePtr = std::shared_ptr<const WingShape>;
using WingMotionPtr = std::shared_ptr<const WingMotion>;
using BodyMotionPtr = std::shared_ptr<const BodyMotion>;

}  // namespace wingbeat::insect
