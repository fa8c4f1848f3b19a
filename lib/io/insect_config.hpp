#pragma once
/// \file insect_config.hpp
/// The insects of a run (iMask=Insect), typed: one per section, [Insects] (FLUSI's, unchanged)
/// then [Insects2], [Insects3], … (Wingbeat; keys they do not give are [Insects]', Parameters).
/// Insect k gets the colour block 5k + 1 .. 5k + 5 (penal::body_colour).

#include <optional>
#include <string>

#include "grid/grid.hpp"
#include "insect/insect.hpp"
#include "insect/insect_term.hpp"
#include "io/parameters.hpp"

namespace wingbeat::io {

/// One insect, from its section.
struct InsectConfig {
  std::string section;                         ///< where its keys came from, for messages
  insect::InsectParameters parameters;         ///< thickness in dx units until the grid is known
  insect::WingInertia wing_inertia;
  insect::BodyRedraw body_redraw = insect::BodyRedraw::keep;
  std::optional<insect::FreeFlightParameters> free_flight;  ///< BodyMotion=free_flight
  double frequency_hz = 152.0;  ///< physical f of body.t's deg/s
  double wing_thickness_value = 4.0;
  bool wing_thickness_in_dx = true;
};

/// Insect k (0-based) from its section Parameters::insect_section(k): pose, body, wings, their
/// kinematics files, free flight. Every failure an InputError naming the file, section and key.
InsectConfig read_insect(const Parameters& p, int k, const grid::Box& box);

}  // namespace wingbeat::io
