#include "io/schema.hpp"

#include <cmath>
#include <sstream>

#include "insect/registry.hpp"
#include "solver/fluid_scheme.hpp"

namespace wingbeat::io {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

KeySpec base(std::string s, std::string k, Kind kind, std::string def, std::string doc) {
  KeySpec spec;
  spec.section = std::move(s), spec.key = std::move(k), spec.kind = kind;
  spec.default_value = std::move(def), spec.doc = std::move(doc);
  return spec;
}

/// A spec with its unit, and optionally an open lower bound.
KeySpec with_unit(KeySpec spec, std::string unit, double open_min = -inf) {
  spec.unit = std::move(unit);
  if (open_min > -inf) spec.min = open_min, spec.min_open = true;
  return spec;
}

KeySpec integer(std::string s, std::string k, std::string def, double lo, double hi, std::string doc,
                bool required = false) {
  KeySpec spec = base(std::move(s), std::move(k), Kind::integer, std::move(def), std::move(doc));
  spec.min = lo, spec.max = hi, spec.required = required;
  return spec;
}

KeySpec real(std::string s, std::string k, std::string def, std::string unit, double lo, bool open,
             double hi, std::string doc, bool required = false) {
  KeySpec spec = base(std::move(s), std::move(k), Kind::real, std::move(def), std::move(doc));
  spec.unit = std::move(unit), spec.min = lo, spec.min_open = open, spec.max = hi;
  spec.required = required;
  return spec;
}

KeySpec boolean(std::string s, std::string k, std::string def, std::string doc) {
  return base(std::move(s), std::move(k), Kind::boolean, std::move(def), std::move(doc));
}

/// "name (doc); name (doc); ..." of a registry list.
template <class Entry>
std::string insect_docs(const std::vector<Entry>& list) {
  std::string out;
  for (const Entry& e : list) out += (out.empty() ? "" : "; ") + e.name + " (" + e.doc + ")";
  return out;
}

KeySpec choice(std::string s, std::string k, std::string def, std::vector<std::string> choices,
               std::string doc, std::vector<std::string> not_yet_values = {}) {
  KeySpec spec = base(std::move(s), std::move(k), Kind::choice, std::move(def), std::move(doc));
  spec.choices = std::move(choices), spec.not_yet_values = std::move(not_yet_values);
  return spec;
}

KeySpec text(std::string s, std::string k, std::string def, std::string doc) {
  return base(std::move(s), std::move(k), Kind::text, std::move(def), std::move(doc));
}

/// A FLUSI key Wingbeat does not support yet; `inactive` lists the values that request nothing.
KeySpec not_yet(std::string s, std::string k, std::vector<std::string> inactive, std::string doc) {
  KeySpec spec = base(std::move(s), std::move(k), Kind::text, "", std::move(doc));
  spec.supported = false, spec.inactive = std::move(inactive);
  return spec;
}

/// The fluid's registered schemes (solver::fluid_schemes(), the one list), then FLUSI's coupled
/// AB2 for free flight.
std::vector<std::string> time_scheme_names() {
  std::vector<std::string> names;
  for (const auto& e : solver::fluid_schemes()) names.push_back(e.key);
  names.push_back("AB2_rigid_solid");
  return names;
}

std::string time_scheme_doc() {
  std::string doc;
  for (const auto& e : solver::fluid_schemes()) doc += e.key + ": " + e.summary + "; ";
  return doc + "AB2_rigid_solid: AB2 coupled to free-flying insects (FLUSI; needs BodyMotion=free_flight in [Insects] or an [InsectsK])";
}

std::vector<KeySpec> build() {
  const std::string two_pi = "6.283185307179586";
  std::vector<KeySpec> t = {
      integer("Resolution", "nx", "", 4, 1 << 16, "grid points in x (even)", true),
      integer("Resolution", "ny", "", 4, 1 << 16, "grid points in y", true),
      integer("Resolution", "nz", "", 4, 1 << 16, "grid points in z", true),
      real("Geometry", "xl", two_pi, "R", 0, true, inf, "box length in x"),
      real("Geometry", "yl", two_pi, "R", 0, true, inf, "box length in y"),
      real("Geometry", "zl", two_pi, "R", 0, true, inf, "box length in z"),
      real("Time", "Tmax", "", "1/f", 0, false, inf, "final time", true),
      integer("Time", "nt", "0", 0, 2e9, "maximum number of steps (0: no limit)"),
      choice("Time", "iTimeMethodFluid", "AB2", time_scheme_names(), time_scheme_doc(),
             {"FSI_AB2_iteration", "FSI_AB2_staggered", "FSI_AB2_semiimplicit"}),
      real("Time", "CFL", "0.1", "", 0, true, 1, "CFL number of the dt rule"),
      real("Time", "dt_fixed", "0", "1/f", 0, false, inf, "fixed time step (0: use the CFL rule)"),
      real("Time", "dt_max", "0", "1/f", 0, false, inf, "upper bound on dt (0: none)"),
      boolean("Time", "intelligent_dt", "no", "shorten dt to land exactly on multiples of tsave and tintegral (FLUSI)"),
      real("Time", "CFL_eta", "0.99", "", 0, true, 1, "dt <= CFL_eta * C_eta (penalization)"),
      real("ReynoldsNumber", "nu", "1e-2", "R^2 f", 0, false, inf, "kinematic viscosity"),
      choice("InitialCondition", "inicond", "quiescent",
             {"quiescent", "MeanFlow", "taylor_green_2d", "taylor_green_3d", "infile", "turbulence_rogallo", "VortexRing",
              "backup", "backup::*"},
             "initial velocity (MeanFlow: uniform [MeanFlow] ux uy uz; infile: file_ux/uy/uz; turbulence_rogallo: random HIT field of energy omega1, docs/turbulence.md; "
             "VortexRing: FLUSI's ring of radius [Geometry] Size about the x axis through x0 y0 z0, circulation omega1; "
             "backup::FILE: continue from the checkpoint FILE, backup: from the newer of runtime_backup0.h5 and runtime_backup1.h5, as wingbeat run --restart FILE|auto)",
             {"turbulence", "random-given-spectrum"}),
      real("InitialCondition", "omega1", "0", "R^2 f^2", 0, false, inf, "turbulence_rogallo: mean kinetic energy <u.u>/2 of the field; VortexRing: the ring's circulation, in R^2 f (FLUSI)"),
      integer("InitialCondition", "seed", "1", 0, 2e9, "turbulence_rogallo: random seed; the same seed gives the same field at any rank count (Wingbeat)"),
      text("InitialCondition", "file_ux", "none", "HDF5 file of ux (inicond=infile)"),
      text("InitialCondition", "file_uy", "none", "HDF5 file of uy (inicond=infile)"),
      text("InitialCondition", "file_uz", "none", "HDF5 file of uz (inicond=infile)"),
      boolean("Dealiasing", "iDealias", "1", "2/3 ellipsoidal dealiasing"),
      choice("Forcing", "forcing_type", "none", {"none", "kaneda", "machiels"},
             "HIT forcing N += c u for wavenumbers k in [kf - 0.5, kf + kf_upper]: kaneda holds the energy (c from the current dissipation), machiels injects eps_forcing (FLUSI)"),
      real("Forcing", "kf", "0", "1/R", 0, false, inf, "forced wavenumber (physical; FLUSI's default 0)"),
      real("Forcing", "kf_upper", "1.5", "1/R", 0, false, inf, "upper edge of the forced band above kf: FLUSI's code 1.5, the paper's text 2.5 (Wingbeat)"),
      real("Forcing", "eps_forcing", "0", "R^2 f^3", 0, false, inf, "machiels: injected power = mean dissipation rate"),
      real("MeanFlow", "ux", "1", "R f", -inf, false, inf, "mean velocity x (inicond=MeanFlow, a fixed mean flow, the inlet; FLUSI's default 1)"),
      real("MeanFlow", "uy", "1", "R f", -inf, false, inf, "mean velocity y (inicond=MeanFlow, a fixed mean flow, the inlet; FLUSI's default 1)"),
      real("MeanFlow", "uz", "1", "R f", -inf, false, inf, "mean velocity z (inicond=MeanFlow, a fixed mean flow, the inlet; FLUSI's default 1)"),
      real("Saving", "tsave", "1", "1/f", 0, true, inf, "interval between field snapshots"),
      real("Saving", "tsave_first", "0", "1/f", 0, false, inf, "no snapshots before this time"),
      real("Saving", "tintegral", "0.01", "1/f", 0, true, inf, "interval between .t rows"),
      real("Saving", "truntime", "1", "h", 0, false, inf, "wall hours between checkpoints (0: off)"),
      real("Saving", "wtimemax", "100", "h", 0, true, inf, "wall hours, then checkpoint and stop"),
      choice("Saving", "naming", "time", {"time", "timestep"}, "field file number: nint(1000 t) or step"),
      choice("Saving", "field_precision", "single", {"single", "double"}, "precision of saved fields"),
      boolean("Saving", "iDoBackup", "1", "write checkpoints"),
      boolean("Saving", "iSaveVelocity", "0", "save ux uy uz"),
      boolean("Saving", "iSaveVorticity", "0", "save vorx vory vorz"),
      boolean("Saving", "iSaveMagVorticity", "0", "save vorabs = |vorticity|"),
      boolean("Saving", "iSaveXMF", "1", "write .xmf files for ParaView"),
      integer("Saving", "it_log", "10", 1, 2e9, "progress line every N steps (Wingbeat)"),
      integer("Saving", "it_checkpoint", "0", 0, 2e9, "checkpoint every N steps, 0: off (Wingbeat)"),
      integer("Saving", "it_flush", "50", 1, 2e9, "flush .t files every N steps (Wingbeat)"),
      choice("FFT", "planner", "measure", {"estimate", "measure", "patient"}, "FFTW planner rigour (Wingbeat)"),
      text("FFT", "wisdom_file", "auto", "FFTW wisdom file, read and atomically rewritten (measure/patient planners); auto: one per grid and layout under $WINGBEAT_WISDOM_DIR or ~/.cache/wingbeat; empty: none (Wingbeat)"),
      boolean("FFT", "prune", "1", "skip the lines the 2/3 rule makes zero in the step's transforms; 0 gives bit-identical results more slowly (Wingbeat)"),
      boolean("Penalization", "iPenalization", "0", "volume penalization of solids"),
      choice("Penalization", "iMask", "none", {"none", "sphere", "cylinder", "Insect"},
             "obstacle: sphere (diameter Size at x0 y0 z0), cylinder (axis z through x0 y0), or the insects of [Insects] (and [Insects2], [Insects3], ...: docs/several_insects.md)",
             {"Flapper", "moving_cylinder", "turek_wan", "noncircular_cylinder", "Flexibility",
              "couette", "romain_open_cavity", "from_file"}),
      real("Penalization", "eps", "1e-2", "1/f", 0, true, inf, "C_eta: penalization time scale"),
      boolean("Penalization", "compute_forces", "1", "write forces.t and forces_partN.t"),
      boolean("Penalization", "unst_corrections", "0", "unsteady corrections d/dt of the solid's momentum"),
      choice("Penalization", "iChannel", "no", {"no", "xz", "xy"},
             "one wall slab: xz = normal to y, xy = normal to z (centre pos_wall, thickness thick_wall)",
             {"xy_sliding", "xz_sliding", "turek"}),
      real("Penalization", "thick_wall", "0.2", "R", 0, true, inf, "channel wall thickness"),
      real("Penalization", "pos_wall", "0.3", "R", -inf, false, inf, "channel wall centre (y or z)"),
      real("Penalization", "smoothing", "1.5", "dx", 0, false, 100, "smooth-step half-width of simple shapes, in dx (0: sharp; Wingbeat)"),
      real("Geometry", "x0", "0", "R", -inf, false, inf, "obstacle centre x (sphere, cylinder)"),
      real("Geometry", "y0", "0", "R", -inf, false, inf, "obstacle centre y"),
      real("Geometry", "z0", "0", "R", -inf, false, inf, "obstacle centre z"),
      real("Geometry", "Size", "1", "R", 0, true, inf, "obstacle diameter"),
      choice("MeanFlow", "iMeanFlow_x", "free", {"free", "fixed", "dynamic"}, "mean flow in x: free, fixed to ux, or dynamic (fluid mass m_fluid)",
             {"accelerate_to_unity", "sinusoidal"}),
      choice("MeanFlow", "iMeanFlow_y", "free", {"free", "fixed", "dynamic"}, "mean flow in y", {"accelerate_to_unity", "sinusoidal"}),
      choice("MeanFlow", "iMeanFlow_z", "free", {"free", "fixed", "dynamic"}, "mean flow in z", {"accelerate_to_unity", "sinusoidal"}),
      real("MeanFlow", "m_fluid", "1", "rho R^3", 0, true, inf, "fluid mass of the dynamic mean flow"),
      text("MeanFlow", "iMeanFlow", "unused",
           "FLUSI's older switch: 1 fixes the mean flow in x, y and z (iMeanFlow_x, _y, _z = fixed, over what they say, as FLUSI does); any other value changes nothing"),
      boolean("Sponge", "iVorticitySponge", "no", "vorticity sponge"),
      choice("Sponge", "iSpongeType", "", {"xmin_xmax", "outlet_x", "cavity"},
             "sponge layers: both x ends, the outlet only, or all six faces (cavity: no wall, that is iCavity) (given with the sponge on: FLUSI's default top_cover is not supported yet)",
             {"top_cover", "xmin_xmax_ymin_ymax", "xmin_xmax_zmin_zmax"}),
      real("Sponge", "eps_sponge", "", "1/f", 0, true, inf, "C_sp: sponge time scale (given with the sponge on: FLUSI's default 0 divides by zero)"),
      integer("Sponge", "sponge_thickness", "", 1, 1 << 16, "sponge thickness in grid points (given with the sponge on: FLUSI's default 0 draws no sponge)"),
      boolean("TurbulentInlet", "laminar_inlet", "no", "penalize the first inlet_thickness columns to [MeanFlow] ux uy uz (Wingbeat)"),
      integer("TurbulentInlet", "inlet_thickness", "48", 1, 1 << 16, "inlet layer thickness in grid points"),
      boolean("TurbulentInlet", "use_turbulent_inlet", "no",
              "penalize the first inlet_thickness columns to u_inf + u', a frozen field carried by the mean flow (FLUSI; docs/turbulence.md)"),
      real("TurbulentInlet", "rescale", "1", "", 0, false, inf, "factor on the frozen field u' (FLUSI)"),
      text("TurbulentInlet", "file_ux", "ux_turb.h5", "HDF5 file of the frozen field's ux (FLUSI's fixed name; Wingbeat)"),
      text("TurbulentInlet", "file_uy", "uy_turb.h5", "HDF5 file of uy (Wingbeat)"),
      text("TurbulentInlet", "file_uz", "uz_turb.h5", "HDF5 file of uz (Wingbeat)"),
      boolean("Saving", "iSavePress", "0", "save p (one extra right-hand side per snapshot)"),
      boolean("Saving", "iSaveMask", "0", "save mask"),
      boolean("Saving", "iSaveSolidVelocity", "0", "save usx usy usz"),
      integer("Saving", "itdrag", "99999", 1, 2e9, "rows of the .t files (forces, energy, ...) also every N steps, besides every tintegral"),
      boolean("Saving", "iSaveTurbulence", "no", "turbulence.t every tintegral and spectrum_NNNNNN.t at each snapshot (on by itself with forcing; Wingbeat)"),
      boolean("Penalization", "iMoving", "0", "moving solids (1 for the insect)"),
      boolean("Penalization", "periodic", "no", "periodize the insect's coordinates (it may cross the box's faces)"),
      choice("Insects", "BodyType", "bumblebee", insect::names_of(insect::body_shapes()),
             "body shape: " + insect_docs(insect::body_shapes()),
             {"drosophila", "drosophila_slim", "ellipsoid", "jerry", "sphere", "particle", "platicle", "suzuki",
              "hawkmoth", "superSTL", "mosquito_iams", "pyramid", "cone", "birch_seed", "suzuki_thin_rod",
              "paratuposa_simple"}),
      choice("Insects", "HasDetails", "all", {"all", "legs", "antennae_proboscis", "no"}, "legs, antennae and proboscis"),
      choice("Insects", "WingShape", "bumblebee", insect::names_of(insect::wing_shapes()),
             "wing outline, both wings: " + insect_docs(insect::wing_shapes()),
             {"rectangular", "drosophila_mutated", "drosophila_sandberg", "drosophila_sun", "flapper_sane", "b_ignitus",
              "suzuki", "mosquito_iams", "pointcloud", "pieris-brassicae1", "from_file::*"}),
      real("Insects", "b_top", "0", "R", -inf, false, inf, "WingShape=TwoEllipses: chord of the leading half ellipse (FLUSI)"),
      real("Insects", "b_bot", "0", "R", -inf, false, inf, "WingShape=TwoEllipses: chord of the trailing half ellipse (FLUSI)"),
      real("Insects", "L_span", "0", "R", -inf, false, inf, "WingShape=TwoEllipses: span (FLUSI)"),
      boolean("Insects", "LeftWing", "yes", "draw the left wing"),
      boolean("Insects", "RightWing", "yes", "draw the right wing"),
      with_unit(base("Insects", "WingThickness", Kind::length, "4*dx", "wing thickness (FLUSI: N*dx means N times dy)"), "R", 0.0),
      with_unit(base("Insects", "x_pivot_l", Kind::vector3, "0.3 0.23 0.23", "left wing hinge, body frame"), "R"),
      with_unit(base("Insects", "x_pivot_r", Kind::vector3, "0.3 -0.23 0.23", "right wing hinge, body frame"), "R"),
      choice("Insects", "BodyMotion", "tethered", insect::names_of(insect::body_motions()),
             "body motion: " + insect_docs(insect::body_motions()),
             {"takeoff", "wheeling", "flapper", "hovering", "pitching", "command-line", "buffeting", "casting", "roll",
              "roll_param", "pitch", "pitch_param", "yaw", "from_file::*"}),
      choice("Insects", "body_redraw", "keep", {"keep", "flusi"},
             "Wingbeat: keep the tethered body whole (keep), or lose body points a wing once covered as FLUSI does (flusi; for comparisons with FLUSI only)"),
      with_unit(base("Insects", "x0", Kind::vector3, "", "body centre (default: the box centre)"), "R"),
      with_unit(base("Insects", "yawpitchroll_0", Kind::vector3, "0 0 0", "body yaw, pitch, roll (free flight: initial)"), "deg"),
      with_unit(base("Insects", "v0", Kind::vector3, "0 0 0", "free flight: initial velocity of the body centre"), "R f"),
      real("Insects", "mass", "1", "rho R^3", 0, true, inf, "free flight: body mass (FLUSI stores it nondimensional; docs/free_flight.md converts the bee's)"),
      real("Insects", "gravity", "0", "R f^2", -inf, false, inf, "free flight: acceleration along +z (FLUSI's sign: negative falls)"),
      with_unit(base("Insects", "J_body_yawpitchroll", Kind::vector3, "1 1 1", "free flight: principal body inertia, in the order yaw, pitch, roll (FLUSI), each > 0"), "rho R^5"),
      text("Insects", "DoF", "111111", "free flight: 6 characters 0/1 for x, y, z, yaw, pitch, roll (0 holds that degree of freedom)"),
      boolean("Insects", "startup_conditioner", "no", "free flight: ramp the loads in from t = 0.1 over 0.5 (FLUSI)"),
      real("Insects", "frequency_hz", "152", "Hz", 0, true, inf, "free flight: the physical wing-beat frequency f for the deg/s columns of body.t (Wingbeat; the paper's bumblebee: 152)"),
      boolean("Insects", "fluid_loads", "yes", "free flight: apply the fluid's force and moment (no: gravity alone, for checks; Wingbeat)"),
      real("Insects", "eta0", "0", "deg", -inf, false, inf, "stroke-plane angle"),
      text("Insects", "FlappingMotion_left", "none", "from_file::FILE.ini, from_file (uses infile), or none (FLUSI's default: at rest, alpha = 45 deg)"),
      text("Insects", "FlappingMotion_right", "none", "from_file::FILE.ini, from_file (uses infile), or none (FLUSI's default: at rest, alpha = 45 deg)"),
      text("Insects", "infile", "", "kinematics file for FlappingMotion=from_file"),
      real("Insects", "Jxx", "0", "rho R^5", -inf, false, inf, "wing inertia tensor (inertial power)"),
      real("Insects", "Jyy", "0", "rho R^5", -inf, false, inf, "wing inertia tensor"),
      real("Insects", "Jzz", "0", "rho R^5", -inf, false, inf, "wing inertia tensor"),
      real("Insects", "Jxy", "0", "rho R^5", -inf, false, inf, "wing inertia tensor"),
      // FLUSI keys not supported yet: reported at start-up; values that request physics are refused.
      not_yet("InitialCondition", "nu_smoothing", {"*"}, "parameter of inicond=turbulence"),
      not_yet("MeanFlow", "iMeanFlowStartupConditioner", {"*"}, "soft start of the mean flow"),
      not_yet("MeanFlow", "tau_meanflow", {"*"}, "soft start duration"),
      not_yet("MeanFlow", "T_release_meanflow", {"*"}, "soft start release time"),
      not_yet("Penalization", "iCavity", {"no", "0"}, "cavity walls around the box"),
      not_yet("Penalization", "cavity_size", {"*"}, "cavity wall thickness"),
      not_yet("Penalization", "us_fixed", {"*"}, "solid velocity of a mask from file"),
      not_yet("Geometry", "alpha", {"*"}, "generic obstacle angle"),
      not_yet("Insects", "*", {"*"}, "other insect keys (free flight, other bodies and wings, FSI)"),
      not_yet("TurbulentInlet", "*", {"*"}, "other turbulent inlet parameters"),
      not_yet("Forcing", "*", {"*"}, "other HIT forcing parameters"),
      not_yet("Saving", "save_only_one_period", {"no", "0"}, "keep only one period of snapshots"),
      not_yet("Saving", "striding", {"1"}, "save every n-th point"),
      not_yet("Saving", "tsave_period", {"*"}, "period of save_only_one_period"),
      not_yet("Saving", "itbeam", {"*"}, "beam output every N steps (flexible wings)"),
      not_yet("PassiveScalar", "use_passive_scalar", {"0"}, "passive scalars ([Scalar1], ...)"),
      not_yet("PassiveScalar", "n_scalars", {"*"}, "number of passive scalars"),
      not_yet("PassiveScalar", "stop_on_fail", {"*"}, "stop when a scalar becomes non-finite"),
      not_yet("Averaging", "*", {"*"}, "time averaging"),
      not_yet("SaveSlices", "*", {"*"}, "slice output"),
  };
  for (auto& spec : t) {
    if (spec.section == "Sponge" && spec.key != "iVorticitySponge") spec.active_when = "Sponge/iVorticitySponge";
    if ((spec.section == "Penalization" && spec.key != "iPenalization") || spec.section == "Insects")
      spec.active_when = "Penalization/iPenalization";
    // The wing outline matters only where a wing is drawn (FLUSI's coin names a wing shape it never draws).
    if (spec.section == "Insects" && spec.key == "WingShape") spec.active_when = "Insects/LeftWing|Insects/RightWing";
  }
  return t;
}

}  // namespace

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> table = build();
  return table;
}

const KeySpec* find_spec(const std::string& section, const std::string& key) {
  const KeySpec* wildcard = nullptr;
  for (const auto& s : schema()) {
    if (s.section != section) continue;
    if (s.key == key) return &s;
    if (s.key == "*") wildcard = &s;
  }
  return wildcard;
}

std::string kind_name(Kind k) {
  switch (k) {
    case Kind::integer: return "integer";
    case Kind::real: return "real";
    case Kind::boolean: return "boolean";
    case Kind::choice: return "choice";
    case Kind::text: return "text";
    case Kind::vector3: return "vector of 3 reals";
    case Kind::length: return "length (real or N*dx)";
  }
  return "?";
}

std::string allowed_text(const KeySpec& s) {
  std::ostringstream o;
  o.precision(10);
  switch (s.kind) {
    case Kind::boolean: return "yes/no/1/0";
    case Kind::choice: {
      for (std::size_t i = 0; i < s.choices.size(); ++i) o << (i ? ", " : "") << s.choices[i];
      return o.str();
    }
    case Kind::integer:
    case Kind::real:
    case Kind::vector3:
    case Kind::length: {
      const bool lo = std::isfinite(s.min), hi = std::isfinite(s.max);
      if (lo && hi) o << (s.min_open ? "(" : "[") << s.min << ", " << s.max << "]";
      else if (lo) o << (s.min_open ? "> " : ">= ") << s.min;
      else if (hi) o << "<= " << s.max;
      else o << "any " << kind_name(s.kind);
      if (s.kind == Kind::integer) o << " (integer)";
      return o.str();
    }
    case Kind::text: return s.supported ? "text" : "not supported yet";
  }
  return "";
}

std::string schema_markdown() {
  std::ostringstream o;
  o << "| section | key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : schema()) {
    if (!s.supported) continue;
    o << "| " << s.section << " | `" << s.key << "` | " << kind_name(s.kind) << " | "
      << (s.required ? "(required)" : s.default_value.empty() ? "(empty)" : "`" + s.default_value + "`")
      << " | " << s.unit << " | " << allowed_text(s) << " | " << s.doc << " |\n";
  }
  o << "\nFLUSI keys read but not supported yet (listed at start-up; a value that would switch the\n"
       "feature on is refused with exit code 2):\n\n| section | key | accepted values | what |\n|---|---|---|---|\n";
  for (const auto& s : schema()) {
    if (s.supported) continue;
    std::string values;
    for (std::size_t i = 0; i < s.inactive.size(); ++i) values += (i ? ", " : "") + s.inactive[i];
    o << "| " << s.section << " | `" << s.key << "` | " << (values == "*" ? "any" : values) << " | "
      << s.doc << " |\n";
  }
  return o.str();
}

}  // namespace wingbeat::io
