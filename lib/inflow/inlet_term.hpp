#pragma once
/// \file inlet_term.hpp
/// The turbulent inlet (MODEL.md §6.6, FLUSI's turbulent_inlet): the first grid columns are a
/// penalized layer (χ = 1, colour 0, the insect's C_η through the same penalization) whose
/// target is u∞ + u′(x − s(t)), the frozen field carried through it by the mean flow. s is the
/// inlet's clock, the distance the field has moved: s advances by U dt with every fluid step
/// (U the fixed mean flow's x component) and is kept in the checkpoint (layers/turbulent_inlet),
/// so a restart continues the same inflow. The laminar inlet is the special case u′ = 0, drawn
/// once (penal::add_inlet_layer).

#include <array>
#include <string>
#include <vector>

#include "inflow/frozen_field.hpp"
#include "penalization/mask_store.hpp"
#include "solver/term.hpp"

namespace wingbeat::inflow {

class TurbulentInlet : public solver::Term {
 public:
  /// region: the inlet's mask region (columns 0 .. n − 1, every y and z); mean_flow: u∞ added
  /// to u′ (all three components; FLUSI adds only the x one, its y and z means being 0).
  /// The field's ny and its local z planes must be the grid's (std::invalid_argument).
  TurbulentInlet(const grid::Grid& g, penal::MaskRegion& region, FrozenField field, std::array<double, 3> mean_flow,
                 double start_time);
  std::string name() const override;
  void before_rhs(double t) override;
  void after_step(fft::VectorField& uhat, double t) override;
  std::string state_name() const override { return "turbulent_inlet"; }
  std::vector<double> save_state() const override { return {shift_, time_}; }
  void restore_state(const std::vector<double>& values) override;

  /// The distance the field has moved at time t (s_n + U (t − t_n)).
  double shift(double t) const { return shift_ + mean_flow_[0] * (t - time_); }
  const FrozenField& field() const { return field_; }

 private:
  const grid::Grid& g_;
  penal::MaskRegion& region_;
  FrozenField field_;
  std::array<double, 3> mean_flow_;
  double shift_ = 0.0, time_ = 0.0;  // the clock: s at the last completed step's time
  std::vector<FrozenField::Columns> columns_;  // this right-hand side's weights per grid column
};

}  // namespace wingbeat::inflow
