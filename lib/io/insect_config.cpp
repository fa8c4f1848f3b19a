#include "io/insect_config.hpp"

#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "insect/registry.hpp"
#include "io/kinematics_file.hpp"

namespace wingbeat::io {

namespace {

/// FLUSI's free-flight keys (MODEL.md §5.4, §5.6), read unchanged: mass, gravity along +z,
/// J_body_yawpitchroll in the order yaw, pitch, roll, DoF, startup_conditioner, x0, v0 and
/// yawpitchroll_0 (the initial attitude). Empty when the body is tethered.
std::optional<insect::FreeFlightParameters> free_flight(const Parameters& p, const std::string& sec,
                                                        const grid::Box& box, const insect::InsectParameters& ip) {
  if (p.text(sec, "BodyMotion") != "free_flight") return std::nullopt;
  insect::FreeFlightParameters f;
  f.body.mass = p.real(sec, "mass");
  f.body.gravity = p.real(sec, "gravity");
  const auto j = p.vector3(sec, "J_body_yawpitchroll");
  for (double v : j)
    if (!(v > 0.0))
      throw InputError(p.where(sec, "J_body_yawpitchroll") + "each moment of inertia must be > 0 (yaw pitch roll)");
  f.body.inertia = {j[2], j[1], j[0]};  // (J_roll, J_pitch, J_yaw) = (Jx, Jy, Jz) of the body frame
  try {
    f.body.dof = rigidbody::DofMask::parse(p.text(sec, "DoF"));
  } catch (const std::invalid_argument& e) {
    throw InputError(p.where(sec, "DoF") + e.what());
  }
  f.body.startup_conditioner = p.boolean(sec, "startup_conditioner");
  f.body.box = box.length;  // the centre wraps periodically into the box (FLUSI)
  const auto v0 = p.vector3(sec, "v0");
  f.initial = rigidbody::initial_state(ip.centre, {v0[0], v0[1], v0[2]}, ip.attitude);
  f.fluid_loads = p.boolean(sec, "fluid_loads");
  return f;
}

/// The motion of one wing: FlappingMotion_left/right = one of insect::wing_motions(), a file's
/// as name::FILE (from_file::FILE, kinematics_loader::FILE) or with the key infile (the plain
/// name). FLUSI reads the file relative to the working folder; so do we, then beside the
/// parameter file.
insect::WingMotionPtr wing_motion(const Parameters& p, const std::string& sec, const std::string& key) {
  const std::string motion = p.text(sec, key);
  const std::size_t colons = motion.find("::");
  const std::string name = motion.substr(0, colons);
  const insect::WingMotionEntry* entry = insect::find_wing_motion(name);
  if (entry == nullptr || (!entry->reads_file && colons != std::string::npos)) {
    std::string allowed;
    for (const auto& e : insect::wing_motions()) allowed += (allowed.empty() ? "" : ", ") + e.name + (e.reads_file ? "::FILE, " + e.name : "");
    throw InputError(p.where(sec, key) + "'" + motion + "' is not supported yet by Wingbeat (allowed: " + allowed + ")");
  }
  if (!entry->reads_file) return entry->make({});
  std::string file = colons != std::string::npos ? motion.substr(colons + 2)
                     : p.given(sec, "infile")     ? p.text(sec, "infile")
                                                  : std::string();
  if (file.empty()) throw InputError(p.where(sec, "infile") + "FlappingMotion=" + name + " needs a kinematics file");
  namespace fs = std::filesystem;
  if (!fs::exists(file)) {
    const fs::path beside = fs::path(p.file()).parent_path() / file;
    if (!fs::exists(beside))
      throw InputError(p.where(sec, key) + "kinematics file '" + file +
                       "' not found (looked in the working folder and beside the parameter file)");
    file = beside.string();
  }
  try {
    if (entry->make_from_table == nullptr) return entry->make(read_kinematics_file(file));
    const insect::AngleTable table = read_kinematics_loader_file(file);
    // FLUSI stops on a time past the table's end; refuse that run before it starts.
    const double tmax = p.real("Time", "Tmax");
    if (!(tmax < table.t.back()))
      throw InputError(file + ": the table ends at t = " + std::to_string(table.t.back()) +
                       " (t / t_period), [Time] Tmax = " + std::to_string(tmax) + " must be less (it is not periodic)");
    return entry->make_from_table(table);
  } catch (const InputError& e) {
    throw InputError(p.where(sec, key) + e.what());
  }
}

/// A registry entry by the value of section/key, or an InputError naming the allowed values.
template <class Entry>
const Entry& registered(const Parameters& p, const std::string& sec, const std::string& key,
                        const std::vector<Entry>& list) {
  const std::string name = p.text(sec, key);
  for (const Entry& e : list)
    if (e.name == name) return e;
  std::string allowed;
  for (const Entry& e : list) allowed += (allowed.empty() ? "" : ", ") + e.name;
  throw InputError(p.where(sec, key) + "'" + name + "' is not supported yet by Wingbeat (allowed: " + allowed + ")");
}

/// A body that fixes the hinges (FLUSI's jerry) overwrites x_pivot_l/r when FLUSI first draws
/// it, after its first wings were placed at the file's hinges: a file that gives other hinges
/// would run with two, so it is refused; one that gives the same (or none) runs.
void use_fixed_hinges(const Parameters& p, const std::string& sec, const insect::Hinges& h, insect::InsectParameters& ip) {
  for (const auto& [key, hinge] : {std::pair{"x_pivot_l", h.left}, std::pair{"x_pivot_r", h.right}}) {
    if (!p.in_file(sec, key)) continue;
    const auto v = p.vector3(sec, key);
    if (v[0] != hinge[0] || v[1] != hinge[1] || v[2] != hinge[2]) {
      char fixed[96];
      std::snprintf(fixed, sizeof fixed, "%.10g %.10g %.10g", hinge[0], hinge[1], hinge[2]);
      throw InputError(p.where(sec, key) + "BodyType=" + ip.body->name() + " fixes this hinge at (" + fixed +
                       "); FLUSI would place the first step's wings at the file's hinge and every later one at the "
                       "body's: give those values or leave the key out");
    }
  }
  ip.pivot_left = h.left, ip.pivot_right = h.right;
}

}  // namespace

InsectConfig read_insect(const Parameters& p, int k, const grid::Box& box) {
  InsectConfig ic;
  const std::string sec = Parameters::insect_section(k);
  ic.section = sec;
  auto& ip = ic.parameters;
  ip.first_colour = penal::body_colour(k);
  const double deg = std::numbers::pi / 180.0;
  if (p.given(sec, "x0")) {
    const auto x0 = p.vector3(sec, "x0");
    ip.centre = {x0[0], x0[1], x0[2]};
  } else {
    ip.centre = {0.5 * box.length[0], 0.5 * box.length[1], 0.5 * box.length[2]};
  }
  const auto ypr = p.vector3(sec, "yawpitchroll_0");
  ip.attitude = {ypr[0] * deg, ypr[1] * deg, ypr[2] * deg};
  ip.eta = p.real(sec, "eta0") * deg;
  const auto pl = p.vector3(sec, "x_pivot_l"), pr = p.vector3(sec, "x_pivot_r");
  ip.pivot_left = {pl[0], pl[1], pl[2]}, ip.pivot_right = {pr[0], pr[1], pr[2]};
  const std::string details = p.text(sec, "HasDetails");
  insect::ShapeOptions shape;
  shape.details = details == "all" ? insect::BodyDetails::all
                : details == "legs" ? insect::BodyDetails::legs
                : details == "antennae_proboscis" ? insect::BodyDetails::antennae_proboscis
                                                  : insect::BodyDetails::none;
  ip.body = registered(p, sec, "BodyType", insect::body_shapes()).make(shape);
  if (const auto hinges = ip.body->fixed_hinges()) use_fixed_hinges(p, sec, *hinges, ip);
  ip.left_wing = p.boolean(sec, "LeftWing");
  ip.right_wing = p.boolean(sec, "RightWing");
  // The wing outline matters only where a wing is drawn (FLUSI's coin names one it never draws).
  if (ip.left_wing || ip.right_wing) {
    const insect::WingShapeEntry& wing = registered(p, sec, "WingShape", insect::wing_shapes());
    shape.b_top = p.real(sec, "b_top"), shape.b_bot = p.real(sec, "b_bot"), shape.L_span = p.real(sec, "L_span");
    try {
      ip.wing = wing.make(shape);
    } catch (const std::invalid_argument& e) {
      throw InputError(p.where(sec, "WingShape") + e.what());
    }
  }
  ip.periodic = p.boolean("Penalization", "periodic");
  const Length thickness = p.length(sec, "WingThickness");
  ic.wing_thickness_value = thickness.value, ic.wing_thickness_in_dx = thickness.in_dx;
  ic.body_redraw = p.text(sec, "body_redraw") == "flusi" ? insect::BodyRedraw::flusi : insect::BodyRedraw::keep;
  ic.wing_inertia = {p.real(sec, "Jxx"), p.real(sec, "Jyy"), p.real(sec, "Jzz"), p.real(sec, "Jxy")};
  // A wing that is not drawn needs no kinematics (FLUSI's coin names a file it never reads).
  // FLUSI evaluates both wings' motions whether or not it draws them (kinematics.t holds them).
  ip.left = wing_motion(p, sec, "FlappingMotion_left");
  ip.right = wing_motion(p, sec, "FlappingMotion_right");
  const auto v0 = p.vector3(sec, "v0");
  const insect::BodyStart start{ip.centre, {v0[0], v0[1], v0[2]}, ip.attitude};
  ip.motion = registered(p, sec, "BodyMotion", insect::body_motions()).make(start);
  ic.free_flight = free_flight(p, sec, box, ip);
  ic.frequency_hz = p.real(sec, "frequency_hz");
  return ic;
}

}  // namespace wingbeat::io
