#pragma once
/// \file insect_term.hpp
/// An insect as a right-hand-side term: before each right-hand side at time t it redraws its
/// mask region, tells the penalization to take the wings' moments about their hinges, and
/// afterwards gives each wing its aerodynamic power −(M + M_unst)·ω_rel (global frame) and its
/// inertial power ω·(J α + ω × J ω) (wing frame; MODEL.md §4).
///
/// Tethered, the body is drawn once, cached, and the wings at t over it. In free flight
/// (FLUSI's AB2_rigid_solid, MODEL.md §5.5) the body is a rigid body of 13 ODEs: the right-hand
/// side at t_n draws body and wings at STATE(t_n), its region following the centre; after the
/// fluid's step the body advances with the same variable-step AB2 (Euler first) from the
/// loads F + F_unst and M + M_unst about its centre at t_n, plus gravity. Its STATE and AB2
/// history go into the checkpoint (layers/free_flight).

#include <optional>
#include <string>
#include <vector>

#include "insect/insect.hpp"
#include "penalization/penalty_term.hpp"
#include "rigidbody/rigid_body.hpp"
#include "solver/term.hpp"

namespace wingbeat::insect {

/// Wing inertia tensor in the wing frame: [[Jxx, Jxy, 0], [Jxy, Jyy, 0], [0, 0, Jzz]].
struct WingInertia {
  double xx = 0, yy = 0, zz = 0, xy = 0;
};

/// How the tethered body is kept between wing redraws.
enum class BodyRedraw {
  keep,   ///< drawn once, restored before every wing redraw (Wingbeat)
  flusi,  ///< FLUSI's: wing points are erased before each redraw, so body points a wing once
          ///< covered are lost (delete_old_mask); only to reproduce FLUSI's references
};

/// A free-flying body (FLUSI's BodyMotion=free_flight): the rigid body and its initial state.
struct FreeFlightParameters {
  rigidbody::RigidBodyParameters body;
  rigidbody::State initial{};
  /// false: the fluid's force and moment are not applied (gravity alone; the free-fall check).
  bool fluid_loads = true;
};

class InsectTerm : public solver::Term {
 public:
  /// spacing: the grid's (dx, dy, dz), to place a free insect's region about its centre.
  InsectTerm(Insect& insect, penal::MaskRegion& region, penal::Penalization& penalization, WingInertia inertia,
             BodyRedraw redraw = BodyRedraw::keep, std::optional<FreeFlightParameters> free = std::nullopt,
             std::array<double, 3> spacing = {1, 1, 1});
  std::string name() const override;
  void before_rhs(double t) override;
  void add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double t) override;
  /// Free flight: advances the body from t_n to t (the step's end) with the loads at t_n.
  void after_step(fft::VectorField& uhat, double t) override;
  /// "free_flight" for a single (or the first) insect, "free_flight_insectK" for insect K >= 2.
  std::string state_name() const override;
  std::vector<double> save_state() const override;
  void restore_state(const std::vector<double>& values) override;

  /// FLUSI's kinematics.t columns and one row at time t.
  static std::vector<std::string> kinematics_columns();
  std::vector<double> kinematics_row(double t) const;
  const Insect& insect() const { return insect_; }
  /// 1 for the first insect ([Insects]), K for [InsectsK]: from its block of colours.
  int number() const { return (insect_.body_colour() - 1) / penal::kColoursPerInsect + 1; }
  /// This insect's loads at the last right-hand side: its colours summed, moments about its centre.
  penal::PartLoads loads() const;
  /// The rigid body of a free flight (null when tethered).
  const rigidbody::RigidBody* body() const { return body_ ? &*body_ : nullptr; }
  /// Free flight, rows at the body's current time: FLUSI's insect_state.t (time, STATE(1:20);
  /// 14..20, FLUSI's wing-FSI model, are 0) and Wingbeat's body.t: yaw, pitch, roll in degrees,
  /// the body-frame angular velocity Ω_b (roll, pitch, yaw axes) and |Ω_b| in °/s at
  /// `frequency` Hz, |u_b| in R f and, with a mean flow u_inf > 0, |u_b|/u_inf.
  static std::vector<std::string> insect_state_columns();
  std::vector<double> insect_state_row() const;
  static std::vector<std::string> body_columns(bool with_u_inf);
  std::vector<double> body_row(double u_inf, double frequency) const;

 private:
  void draw_free(double t);  // pose from STATE, region moved to the centre, body and wings drawn
  // The wing's angular acceleration at t (FLUSI's, the body's motion included).
  Vec3 acceleration(Side side, double t, const Mat3& body) const;

  Insect& insect_;
  penal::MaskRegion& region_;
  penal::Penalization& penalization_;
  WingInertia inertia_;
  BodyRedraw redraw_;
  std::optional<rigidbody::RigidBody> body_;
  bool fluid_loads_ = true;
  bool prescribed_ = false;  // a prescribed moving body (BodyMotion=yawpitchroll)
  std::array<double, 3> spacing_;
  /// A point of the tethered body's mask, kept to be written back before the wings each step.
  struct BodyPoint {
    std::size_t k;  // the region's local point
    double chi;
    int colour;
  };
  // Only the points the body reaches (χ > 0, or a colour): the rest of the region is cleared
  // (a full copy of the region cost 12 B per point of the insect's box).
  std::vector<BodyPoint> body_points_;
  double drawn_at_ = -1e300;
};

}  // namespace wingbeat::insect
