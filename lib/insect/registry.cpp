#include "insect/registry.hpp"

#include "insect/body_motion.hpp"
#include "insect/body_shapes.hpp"
#include "insect/drosophila.hpp"
#include "insect/drosophila_hovering_fry.hpp"
#include "insect/flapper_dickinson.hpp"
#include "insect/jerry.hpp"
#include "insect/two_ellipses.hpp"

namespace wingbeat::insect {

const std::vector<BodyShapeEntry>& body_shapes() {
  static const std::vector<BodyShapeEntry> list = {
      {"bumblebee", {"HasDetails"}, [](const ShapeOptions& o) { return make_bumblebee_body(o.details); },
       "BB1 (Dudley & Ellington 1990): trunk, head, and with HasDetails legs, antennae, proboscis"},
      {"drosophila_maeda", {}, [](const ShapeOptions&) { return make_drosophila_maeda_body(); },
       "the fruit fly after Maeda's mesh: trunk and head (FLUSI draws no details for it; HasDetails is read and unused)"},
      {"coin", {"WingThickness"}, [](const ShapeOptions&) { return make_coin_body(); },
       "FLUSI's flat disc: diameter 1, thickness WingThickness, axis z_b"},
      {"nobody", {}, [](const ShapeOptions&) { return make_no_body(); }, "no body: wings only"},
      {"jerry", {}, [](const ShapeOptions&) { return make_jerry_body(); },
       "FLUSI's model insect: ellipsoid (length 1, radius 0.1), head and two eyes; fixes the hinges (0.05, +-0.2165, 0)"},
  };
  return list;
}

const std::vector<WingShapeEntry>& wing_shapes() {
  static const std::vector<WingShapeEntry> list = {
      {"bumblebee", {}, [](const ShapeOptions&) { return make_bumblebee_wing(); }, "Fourier outline, 25 harmonics"},
      {"drosophila", {}, [](const ShapeOptions&) { return make_drosophila_wing(); },
       "fruit fly, Fourier outline (Jan Gruber's), 40 harmonics"},
      {"drosophila_maeda", {}, [](const ShapeOptions&) { return make_drosophila_maeda_wing(); },
       "fruit fly, Fourier outline (Maeda & Liu), 25 harmonics"},
      {"TwoEllipses", {"b_top", "b_bot", "L_span"},
       [](const ShapeOptions& o) { return make_two_ellipses_wing(o.b_top, o.b_bot, o.L_span); },
       "two half ellipses: span L_span, chord b_top ahead of the span axis and b_bot behind"},
  };
  return list;
}

const std::vector<WingMotionEntry>& wing_motions() {
  static const std::vector<WingMotionEntry> list = {
      {"from_file", true, [](const FourierKinematics& k) { return fourier_motion(k); },
       "Fourier coefficients from a kinematics file (type=fourier): from_file::FILE, or from_file with infile"},
      {"kinematics_loader", true, nullptr, "angles and rates as a time series (data_kin.dat), Hermite-interpolated, not periodic", kinematics_loader_motion},
      {"none", false, [](const FourierKinematics&) { return wing_at_rest(); },
       "at rest: phi = theta = 0, alpha = 45 deg (FLUSI's default)"},
      {"flapper_dickinson", false, [](const FourierKinematics&) { return make_flapper_dickinson(); },
       "Dickinson, Lehmann & Sane (1999)'s robotic wing: closed-form phi, alpha (advanced rotation), theta = 0"},
      {"Drosophila_hovering_fry", false, [](const FourierKinematics&) { return make_drosophila_hovering_fry(); },
       "hovering fruit fly after Fry et al. (2005): 10-harmonic Fourier series of phi, alpha, theta"},
  };
  return list;
}

const std::vector<BodyMotionEntry>& body_motions() {
  static const std::vector<BodyMotionEntry> list = {
      {"tethered", {"x0", "yawpitchroll_0"}, make_tethered, "at rest at x0, attitude yawpitchroll_0"},
      {"yawpitchroll", {"x0", "v0"}, make_yawpitchroll,
       "yaw, pitch and roll each 30 deg sin(2 pi t) (yawpitchroll_0 unused, as FLUSI), centre x0 + v0 t"},
      {"free_flight", {"x0", "v0", "yawpitchroll_0", "mass", "gravity", "J_body_yawpitchroll", "DoF"}, make_free_flight,
       "free in 6 DoF under the fluid's loads and gravity (needs iTimeMethodFluid=AB2_rigid_solid)"},
  };
  return list;
}

namespace {
template <class Entry>
const Entry* find_in(const std::vector<Entry>& list, const std::string& name) {
  for (const Entry& e : list)
    if (e.name == name) return &e;
  return nullptr;
}
}  // namespace

const BodyShapeEntry* find_body_shape(const std::string& n) { return find_in(body_shapes(), n); }
const WingShapeEntry* find_wing_shape(const std::string& n) { return find_in(wing_shapes(), n); }
const WingMotionEntry* find_wing_motion(const std::string& n) { return find_in(wing_motions(), n); }
const BodyMotionEntry* find_body_motion(const std::string& n) { return find_in(body_motions(), n); }

}  // namespace wingbeat::insect
