#pragma once
/// \file registry.hpp
/// The one list of the insect parts Wingbeat draws, per kind, under FLUSI's names: the parameter
/// schema takes its allowed values from here (io/schema.cpp) and the reader its factories
/// (io/insect_config.cpp), so what is parsed and what is drawn cannot disagree. The layers are
/// static archives, which drop self-registering objects: a new part is one line here.

#include <string>
#include <vector>

#include "insect/bumblebee.hpp"
#include "insect/kinematics.hpp"
#include "insect/kinematics_loader.hpp"
#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// What a shape's factory may read from its insect's section (each entry lists its keys).
struct ShapeOptions {
  BodyDetails details = BodyDetails::all;      ///< HasDetails
  double b_top = 0.0, b_bot = 0.0, L_span = 0.0;  ///< TwoEllipses
};

struct BodyShapeEntry {
  std::string name;               ///< FLUSI's BodyType
  std::vector<std::string> keys;  ///< the section's keys the shape reads
  BodyShapePtr (*make)(const ShapeOptions&);
  std::string doc;
};
struct WingShapeEntry {
  std::string name;  ///< FLUSI's WingShape
  std::vector<std::string> keys;
  WingShapePtr (*make)(const ShapeOptions&);
  std::string doc;
};
/// FlappingMotion_left/right: `name`, or `name::FILE` where the entry reads a file.
struct WingMotionEntry {
  std::string name;
  bool reads_file;  ///< name::FILE (or the key infile with the plain name)
  WingMotionPtr (*make)(const FourierKinematics& from_file);
  std::string doc;
  /// Set where the file is FLUSI's time series of the angles (kinematics_loader), not a Fourier
  /// file: the motion is made from its table and `make` is not used.
  WingMotionPtr (*make_from_table)(const AngleTable& table) = nullptr;
};
struct BodyMotionEntry {
  std::string name;  ///< FLUSI's BodyMotion
  std::vector<std::string> keys;
  BodyMotionPtr (*make)(const BodyStart&);
  std::string doc;
};

const std::vector<BodyShapeEntry>& body_shapes();
const std::vector<WingShapeEntry>& wing_shapes();
const std::vector<WingMotionEntry>& wing_motions();
const std::vector<BodyMotionEntry>& body_motions();

/// The entry of a name, or null.
const BodyShapeEntry* find_body_shape(const std::string& name);
const WingShapeEntry* find_wing_shape(const std::string& name);
const WingMotionEntry* find_wing_motion(const std::string& name);
const BodyMotionEntry* find_body_motion(const std::string& name);

/// The names of one kind, in the list's order (the schema's allowed values).
template <class Entry>
std::vector<std::string> names_of(const std::vector<Entry>& list) {
  std::vector<std::string> out;
  for (const Entry& e : list) out.push_back(e.name);
  return out;
}

}  // namespace wingbeat::insect
