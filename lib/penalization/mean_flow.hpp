#pragma once
/// \file mean_flow.hpp
/// FLUSI's mean-flow modes per component (MODEL.md §6.7): `fixed` sets û(k=0) to the given
/// value after every step; `dynamic` makes the mean of N̂ −F/m_fluid, a fluid of mass m_fluid
/// reacting to the penalization force F on everything; `free` leaves the mean alone (then it
/// follows −F/V, the box's own fluid mass).

#include <array>
#include <string>

#include "penalization/penalty_term.hpp"
#include "solver/term.hpp"

namespace wingbeat::penal {

enum class MeanFlowMode { free, fixed, dynamic };
MeanFlowMode parse_mean_flow_mode(const std::string& s);  ///< "free"/"0", "fixed", "dynamic"

class MeanFlow : public solver::Term {
 public:
  /// penalization may be null when no component is dynamic.
  MeanFlow(const grid::Grid& g, std::array<MeanFlowMode, 3> modes, std::array<double, 3> value,
           double m_fluid, const Penalization* penalization);
  std::string name() const override;
  void add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double t) override;
  void after_step(fft::VectorField& uhat, double t) override;

 private:
  std::array<MeanFlowMode, 3> modes_;
  std::array<double, 3> value_;
  double m_fluid_;
  const Penalization* penalization_;
  bool owns_mean_mode_;
};

}  // namespace wingbeat::penal
