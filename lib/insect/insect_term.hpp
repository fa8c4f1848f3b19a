#pragma once
/// \file insect_term.hpp
/// A tethered insect as a right-hand-side term: before each right-hand side at time t it
/// redraws its mask region — the body once, cached, then the wings at t over it — tells the
/// penalization to take the wings' moments about their hinges, and afterwards gives each wing
/// its aerodynamic power −(M + M_unst)·ω_rel (global frame) and its inertial power
/// ω·(J α + ω × J ω) (wing frame; MODEL.md §4).

#include <string>
#include <vector>

#include "insect/insect.hpp"
#include "penalization/penalty_term.hpp"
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

class InsectTerm : public solver::Term {
 public:
  InsectTerm(const Insect& insect, penal::MaskRegion& region, penal::Penalization& penalization,
             WingInertia inertia, BodyRedraw redraw = BodyRedraw::keep);
  std::string name() const override;
  void before_rhs(double t) override;
  void add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double t) override;

  /// FLUSI's kinematics.t columns and one row at time t.
  static std::vector<std::string> kinematics_columns();
  std::vector<double> kinematics_row(double t) const;
  const Insect& insect() const { return insect_; }

 private:
  const Insect& insect_;
  penal::MaskRegion& region_;
  penal::Penalization& penalization_;
  WingInertia inertia_;
  BodyRedraw redraw_;
  std::vector<double> body_chi_;
  std::vector<int> body_colour_;
  double drawn_at_ = -1e300;
};

}  // namespace wingbeat::insect
