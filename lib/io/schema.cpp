#include "io/schema.hpp"

#include <cmath>
#include <sstream>

#include "insect/registry.hpp"
#include "scalar/passive_scalar.hpp"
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

/// A FLUSI key that changes nothing Wingbeat does; `why` says so (docs/flusi.md).
KeySpec ignored(std::string s, std::string k, std::string why) {
  KeySpec spec = not_yet(std::move(s), std::move(k), {"*"}, std::move(why));
  spec.ignored = true;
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
      integer("Time", "nt", "9999999", 0, 2e9, "maximum number of steps (0: no limit; FLUSI's default 9999999)"),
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
             "initial velocity (MeanFlow: uniform [MeanFlow] ux uy uz; infile: file_ux/uy/uz; turbulence_rogallo: random HIT field of energy omega1, docs/guide/hit_precursor.md; "
             "VortexRing: FLUSI's ring of radius [Geometry] Size about the x axis through x0 y0 z0, circulation omega1; "
             "backup::FILE: continue from the checkpoint FILE, backup: from the newer of runtime_backup0.h5 and runtime_backup1.h5, as wingbeat run --restart FILE|auto)",
             {"turbulence", "random-given-spectrum", "turbulence-meanflow", "couette", "infile_inlet", "infile_perturbed",
              "half_HIT", "2VortexRings", "vortex", "three-vortices", "pressure-blob"}),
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
      real("Saving", "wtimemax", "8760", "h", 0, true, inf, "wall hours, then checkpoint and stop (FLUSI's default: a year)"),
      choice("Saving", "naming", "time", {"time", "timestep"}, "field file number: nint(1000 t) or step"),
      choice("Saving", "field_precision", "single", {"single", "double"}, "precision of saved fields"),
      boolean("Saving", "iDoBackup", "1", "write checkpoints"),
      boolean("Saving", "iSaveVelocity", "0", "save ux uy uz"),
      boolean("Saving", "iSaveVorticity", "0", "save vorx vory vorz"),
      boolean("Saving", "iSaveMagVorticity", "0", "save vorabs = |vorticity|"),
      boolean("Saving", "iSaveXMF", "1", "write .xmf files for ParaView"),
      integer("Saving", "striding", "1", 1, 1 << 16,
              "save every n-th point of each direction, from index 0 (FLUSI): ceil(N/n) points, nxyz = N/n rounded down"),
      integer("Saving", "it_log", "10", 1, 2e9, "progress line every N steps (Wingbeat)"),
      integer("Saving", "it_checkpoint", "0", 0, 2e9, "checkpoint every N steps, 0: off (Wingbeat)"),
      integer("Saving", "it_flush", "50", 1, 2e9, "flush .t files every N steps (Wingbeat)"),
      choice("FFT", "planner", "measure", {"estimate", "measure", "patient"}, "FFTW planner rigour (Wingbeat)"),
      text("FFT", "wisdom_file", "auto", "FFTW wisdom file, read and atomically rewritten (measure/patient planners); auto: one per grid and layout under $WINGBEAT_WISDOM_DIR or ~/.cache/wingbeat; empty: none (Wingbeat)"),
      boolean("FFT", "prune", "1", "skip the lines the 2/3 rule makes zero in the step's transforms; 0 gives bit-identical results more slowly (Wingbeat)"),
      boolean("Penalization", "iPenalization", "0", "volume penalization of solids"),
      choice("Penalization", "iMask", "none", {"none", "sphere", "cylinder", "cylinder_x", "Insect"},
             "obstacle: sphere (diameter Size at x0 y0 z0), cylinder or cylinder_x (FLUSI's names of one shape: axis x through y0 z0), or the insects of [Insects] (and [Insects2], [Insects3], ...: docs/guide/several_insects.md)",
             {"Flapper", "moving_cylinder", "turek_wan", "noncircular_cylinder", "Flexibility",
              "couette", "romain_open_cavity", "from_file", "from_file::*", "Flexible_wing", "plate",
              "moving_cylinder_x", "cylinder_asym_z", "oscillating_cylinder_2D", "rotating_cylinder", "active_grid",
              "fractal_tree", "floor_yz", "floor_zy", "flooryz", "floorzy"}),
      real("Penalization", "eps", "1e-2", "1/f", 0, true, inf, "C_eta: penalization time scale"),
      boolean("Penalization", "compute_forces", "1", "write forces.t and forces_partN.t"),
      boolean("Penalization", "unst_corrections", "0", "unsteady corrections d/dt of the solid's momentum"),
      choice("Penalization", "iChannel", "no", {"no", "xz", "xy"},
             "one wall slab, as FLUSI's: xz = normal to y, xy = normal to z, solid (sharp) from pos_wall - thick_wall to pos_wall",
             {"xy_sliding", "xz_sliding", "turek", "inlet_x", "cylinder"}),
      real("Penalization", "thick_wall", "0.2", "R", 0, true, inf, "channel wall thickness"),
      real("Penalization", "pos_wall", "0.3", "R", -inf, false, inf, "the channel wall's upper edge (y or z), as FLUSI"),
      real("Penalization", "smoothing", "1.5", "dx", 0, false, 100, "smooth-step half-width of simple shapes, in dx (0: sharp; Wingbeat)"),
      real("Geometry", "x0", "", "R", -inf, false, inf, "obstacle centre x (sphere, cylinder, VortexRing; default: xl/2, as FLUSI)"),
      real("Geometry", "y0", "", "R", -inf, false, inf, "obstacle centre y (default: yl/2)"),
      real("Geometry", "z0", "", "R", -inf, false, inf, "obstacle centre z (default: zl/2)"),
      real("Geometry", "Size", "", "R", 0, true, inf, "obstacle diameter; VortexRing: the ring's radius (required with either: FLUSI's default 0 draws nothing)"),
      choice("MeanFlow", "iMeanFlow_x", "free", {"free", "fixed", "dynamic"}, "mean flow in x: free, fixed to ux, or dynamic (fluid mass m_fluid)",
             {"accelerate_to_unity", "sinusoidal"}),
      choice("MeanFlow", "iMeanFlow_y", "free", {"free", "fixed", "dynamic"}, "mean flow in y", {"accelerate_to_unity", "sinusoidal"}),
      choice("MeanFlow", "iMeanFlow_z", "free", {"free", "fixed", "dynamic"}, "mean flow in z", {"accelerate_to_unity", "sinusoidal"}),
      real("MeanFlow", "m_fluid", "999e9", "rho R^3", 0, true, inf, "fluid mass of the dynamic mean flow (FLUSI's default 999e9 barely moves it)"),
      text("MeanFlow", "iMeanFlow", "unused",
           "FLUSI's older switch: 1 fixes the mean flow in x, y and z (iMeanFlow_x, _y, _z = fixed, over what they say, as FLUSI does); any other value changes nothing"),
      boolean("Sponge", "iVorticitySponge", "no", "vorticity sponge"),
      choice("Sponge", "iSpongeType", "", {"xmin_xmax", "outlet_x", "cavity"},
             "sponge layers: both x ends, the outlet only, or all six faces (cavity: no wall, that is iCavity) (given with the sponge on: FLUSI's default top_cover is not supported yet)",
             {"top_cover", "xmin_xmax_ymin_ymax", "xmin_xmax_zmin_zmax", "cavity_open_z", "2D_frame", "moving_insect",
              "moving_insect_vertical"}),
      real("Sponge", "eps_sponge", "", "1/f", 0, true, inf, "C_sp: sponge time scale (given with the sponge on: FLUSI's default 0 divides by zero)"),
      integer("Sponge", "sponge_thickness", "", 1, 1 << 16, "sponge thickness in grid points (given with the sponge on: FLUSI's default 0 draws no sponge)"),
      boolean("TurbulentInlet", "laminar_inlet", "no", "penalize the first inlet_thickness columns to [MeanFlow] ux uy uz (Wingbeat)"),
      integer("TurbulentInlet", "inlet_thickness", "48", 1, 1 << 16, "inlet layer thickness in grid points"),
      boolean("TurbulentInlet", "use_turbulent_inlet", "no",
              "penalize the first inlet_thickness columns to u_inf + u', a frozen field carried by the mean flow (FLUSI; docs/guide/turbulent_bee.md)"),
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
             {"drosophila", "drosophila_slim", "ellipsoid", "sphere", "particle", "platicle", "suzuki",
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
      real("Insects", "mass", "1", "rho R^3", 0, true, inf, "free flight: body mass (FLUSI stores it nondimensional; docs/guide/free_flight.md converts the bee's)"),
      real("Insects", "gravity", "0", "R f^2", -inf, false, inf, "free flight: acceleration along +z (FLUSI's sign: negative falls)"),
      with_unit(base("Insects", "J_body_yawpitchroll", Kind::vector3, "1 1 1", "free flight: principal body inertia, in the order yaw, pitch, roll (FLUSI), each > 0"), "rho R^5"),
      text("Insects", "DoF", "111111", "free flight: 6 characters 0/1 for x, y, z, yaw, pitch, roll (0 holds that degree of freedom)"),
      boolean("Insects", "startup_conditioner", "no", "free flight: ramp the loads in from t = 0.1 over 0.5 (FLUSI)"),
      real("Insects", "frequency_hz", "152", "Hz", 0, true, inf, "free flight: the physical wing-beat frequency f for the deg/s columns of body.t (Wingbeat; the paper's bumblebee: 152)"),
      boolean("Insects", "fluid_loads", "yes", "free flight: apply the fluid's force and moment (no: gravity alone, for checks; Wingbeat)"),
      real("Insects", "eta0", "0", "deg", -inf, false, inf, "stroke-plane angle"),
      text("Insects", "FlappingMotion_left", "none", "left wing's motion: " + insect_docs(insect::wing_motions())),
      text("Insects", "FlappingMotion_right", "none", "right wing's motion: " + insect_docs(insect::wing_motions())),
      text("Insects", "infile", "", "kinematics file for FlappingMotion=from_file or kinematics_loader"),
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
      not_yet("Saving", "save_only_one_period", {"no", "0"}, "keep only one period of snapshots"),
      not_yet("Saving", "tsave_period", {"*"}, "period of save_only_one_period"),
      not_yet("Saving", "itbeam", {"*"}, "beam output every N steps (flexible wings)"),
      // FLUSI's passive scalars (docs/flusi.md): [PassiveScalar], then one section per scalar.
      boolean("PassiveScalar", "use_passive_scalar", "0",
              "FLUSI's passive scalars, n_scalars concentrations carried and diffused by the fluid, penalized in the solids (needs iTimeMethodFluid=AB2 or AB2_rigid_solid, as FLUSI)"),
      integer("PassiveScalar", "n_scalars", "0", 0, 9, "how many scalars, each with its section [Scalar1] .. [Scalar9] (1 .. 9 with use_passive_scalar=1)"),
      choice("PassiveScalar", "stop_on_fail", "no", {"yes", "no"},
             "a scalar above 1e4 (or not finite): yes ends the run, no computes the scalars no further and the run goes on (FLUSI)"),
      choice("PassiveScalar", "diffusivity_gradient", "exact", {"exact", "flusi"},
             "grad D in div(D grad phi), D = kappa (1 - chi) + eps chi: exact, (eps - kappa) grad chi, or flusi, FLUSI's kappa (1 - d chi) + eps d chi per direction, which adds an advection by -kappa (1, 1, 1) (for comparisons with FLUSI only; Wingbeat)"),
      real("Scalar1", "kappa", "0.1", "R^2 f", 0, false, inf, "diffusivity in the fluid (the keys of [Scalar1] are those of [Scalar2] .. [Scalar9], each with these defaults)"),
      real("Scalar1", "eps", "", "R^2 f", 0, false, inf, "diffusivity in the solids (default: [Penalization] eps, as FLUSI)"),
      choice("Scalar1", "inicond", "right_left_discontinuous", scalar::inicond_names(),
             "initial scalar: right_left_discontinuous 1 where y > yl/2; right_left_smooth a cosine step in |y - yl/2| at yl/4 over 8 dy; right_left_smooth2 in |z - zl/2| at zl/4 over 4 dz (these three times 1 - chi); cosine cos(pi x') + cos(4 pi x'), x' = x - xl/2; Kadoch2012; empty 0 (FLUSI)"),
      choice("Scalar1", "sourceterm", "none", {"none", "empty", "no", "without", "upstream_random", "gauss_blob"},
             "source: gauss_blob -exp(-|x - x0|^2 / w) (phi - 1) / C_eta where the exponential exceeds 1e-4; upstream_random adds nothing (FLUSI's case is empty); the others none"),
      text("Scalar1", "sourceterm_x0", "0 0 0 0", "gauss_blob: centre x0 y0 z0 and width w (4 numbers)"),
  };
  // Every other key FLUSI's parameter reading knows (params.f90, insect_init, init_wing at FLUSI
  // b0a0bbce; tests/data/flusi_keys.txt): refused where its value would switch on what Wingbeat
  // lacks, accepted where it is a parameter of such a feature, ignored where it changes nothing.
  const std::vector<std::string> off = {"no", "0", "false"};  // FLUSI: only "yes" switches on
  const std::vector<KeySpec> flusi_rest = {
      // Dead in FLUSI, or read only by its MHD solver (the `mhd` program; `flusi` never uses them).
      ignored("Geometry", "r1", "radius of the MHD solver's Taylor-Couette masks (FLUSI's fluid couette fixes its own)"),
      ignored("Geometry", "r2", "radius of the MHD solver's masks"),
      ignored("Geometry", "r3", "radius of the MHD solver's masks and initial conditions"),
      ignored("Time", "tstart", "FLUSI overwrites it with the initial time (0, or the checkpoint's)"),
      ignored("Time", "M_krylov_max", "read by FLUSI, never used (its Krylov stepper is not a scheme it runs)"),
      ignored("Time", "krylov_err_threshold", "read by FLUSI, never used"),
      ignored("InitialCondition", "file_bx", "magnetic field file of the MHD solver"),
      ignored("InitialCondition", "file_by", "magnetic field file of the MHD solver"),
      ignored("InitialCondition", "file_bz", "magnetic field file of the MHD solver"),
      ignored("Penalization", "pseudoeps", "the MHD solver's pseudo-penalization"),
      ignored("Penalization", "pseudodt", "the MHD solver's pseudo-penalization"),
      ignored("Penalization", "pseuderrmin", "the MHD solver's pseudo-penalization"),
      ignored("Penalization", "pseuderrmax", "the MHD solver's pseudo-penalization"),
      ignored("Saving", "iSaveMagneticField", "output of the MHD solver"),
      ignored("Saving", "iSaveCurrent", "output of the MHD solver"),
      ignored("MHD", "eta", "magnetic diffusivity of the MHD solver"),
      ignored("MHDGeometry", "b0", "the MHD solver's field"),
      ignored("MHDGeometry", "bc", "the MHD solver's field"),
      ignored("MHDGeometry", "ay", "the MHD solver's geometry"),
      // An output convention Wingbeat has its own way for.
      ignored("Saving", "backup_type", "FLUSI's checkpoint layout; Wingbeat writes its own (runtime_backup0.h5, 1.h5) whatever this says"),
      // Parameters of features refused elsewhere: any value requests nothing.
      not_yet("InitialCondition", "file_p", {"*"}, "pressure file of the artificial-compressibility solver"),
      not_yet("InitialCondition", "inicond_spectrum_file", {"*"}, "spectrum of inicond=random-given-spectrum"),
      not_yet("MeanFlow", "umean_freq", {"*"}, "frequency of iMeanFlow_*=sinusoidal"),
      // FLUSI's artificial-compressibility method (equation=artificial-compressibility).
      not_yet("FSI-equation", "equation", {"navier-stokes"}, "FLUSI's artificial-compressibility method (equation=artificial-compressibility)"),
      not_yet("artificial-compressibility", "c_0", {"*"}, "speed of sound of the artificial-compressibility method"),
      not_yet("artificial-compressibility", "gamma_p", {"*"}, "pressure damping of the artificial-compressibility method"),
      not_yet("artificial-compressibility", "acm_sponge", {"*"}, "sponge of the artificial-compressibility method"),
      not_yet("artificial-compressibility", "acm_inipressure", {"*"}, "initial pressure of the artificial-compressibility method"),
      // Output Wingbeat does not write: asking for it is refused, rather than silently not writing it.
      not_yet("Saving", "iSaveSpectrae", off, "FLUSI's spectra in the integral output (Wingbeat: [Saving] iSaveTurbulence)"),
      not_yet("Averaging", "time_avg", off, "time-averaged fields"),
      not_yet("Averaging", "vel_avg", {"*"}, "time averaging of the velocity"),
      not_yet("Averaging", "ekin_avg", {"*"}, "time averaging of the kinetic energy"),
      not_yet("Averaging", "enstrophy_avg", {"*"}, "time averaging of the enstrophy"),
      not_yet("Averaging", "save_one_only", {"*"}, "one averaged file, overwritten"),
      not_yet("Averaging", "tstart_avg", {"*"}, "start time of the averaging"),
      not_yet("SaveSlices", "use_slicing", {"no", "0", "false", "xxx"}, "slice output (FLUSI's xxx: use save_slices)"),
      not_yet("SaveSlices", "save_slices", off, "slice output (FLUSI's older name of use_slicing)"),
      not_yet("SaveSlices", "slice1", {"*"}, "x index of slice 1"),
      not_yet("SaveSlices", "slice2", {"*"}, "x index of slice 2"),
      not_yet("SaveSlices", "slice3", {"*"}, "x index of slice 3"),
      not_yet("SaveSlices", "slice4", {"*"}, "x index of slice 4"),
      not_yet("SaveSlices", "itslice", {"*"}, "slices every N steps"),
      not_yet("SaveSlices", "ncache_slices", {"*"}, "slices cached before writing"),
      not_yet("SaveSlices", "tslice", {"*"}, "interval between slices"),
      not_yet("SaveSlices", "tslice_first", {"*"}, "no slices before this time"),
      // FLUSI's beam solid model (use_solid_model=yes; FLUSI reads the rest only then).
      not_yet("SolidModel", "use_solid_model", off, "FLUSI's beam solid model"),
      not_yet("SolidModel", "ns", {"*"}, "beam points"),
      not_yet("SolidModel", "interp", {"*"}, "beam pressure interpolation"),
      not_yet("SolidModel", "mue", {"*"}, "beam density ratio"),
      not_yet("SolidModel", "eta", {"*"}, "beam stiffness"),
      not_yet("SolidModel", "f", {"*"}, "beam forcing frequency"),
      not_yet("SolidModel", "angle", {"*"}, "initial beam angle"),
      not_yet("SolidModel", "gravity", {"*"}, "gravity on the beam"),
      not_yet("SolidModel", "t_beam", {"*"}, "beam thickness"),
      not_yet("SolidModel", "sigma", {"*"}, "beam damping"),
      not_yet("SolidModel", "T_release", {"*"}, "beam release time"),
      not_yet("SolidModel", "tau", {"*"}, "beam release ramp"),
      not_yet("SolidModel", "N_smooth", {"*"}, "beam mask smoothing"),
      not_yet("SolidModel", "L_span", {"*"}, "plate span"),
      not_yet("SolidModel", "has_cylinder", {"*"}, "cylinder at the beam's leading edge"),
      not_yet("SolidModel", "R_cylinder", {"*"}, "that cylinder's radius"),
      not_yet("SolidModel", "TimeMethodSolid", {"*"}, "beam time scheme"),
      not_yet("SolidModel", "imposed_motion_leadingedge", {"*"}, "leading-edge motion of the beam"),
      not_yet("SolidModel", "infinite", {"*"}, "infinite-span plate"),
      not_yet("SolidModel", "plate_shape", {"*"}, "plate outline"),
      not_yet("SolidModel", "debug_pressure", {"*"}, "beam pressure debug output"),
      // FLUSI's flexible wings (use_flexible_wing_model=yes; the per-wing keys only with iMask=Flexible_wing).
      not_yet("Flexible_wing", "use_flexible_wing_model", off, "FLUSI's flexible (mass-spring) wings"),
      not_yet("Flexible_wing", "wing_interp", {"*"}, "pressure interpolation onto the flexible wing"),
      not_yet("Flexible_wing", "activate_press_force", {"*"}, "fluid pressure on the flexible wing"),
      not_yet("Flexible_wing", "activate_noninertial_force", {"*"}, "fictitious forces of the flexible wing's frame"),
      not_yet("Flexible_wing", "load_mass_from_file", {"*"}, "flexible wing masses from a file"),
  };
  for (const char* key : {"x0", "y0", "z0", "t_wing", "wing_smoothing", "EIy", "EIz", "EIy_with_BC", "EIz_with_BC",
                          "ke_veins", "ke_veins_with_BC", "ke_membranes", "density_veins", "density_veins_with_BC",
                          "density_membranes", "damping", "Wing_angle_x", "Wing_angle_y", "Wing_angle_z", "Motion",
                          "Gravity", "TimeMethodFlexibleSolid", "T_release", "tau", "ControlPoint"})
    t.push_back(not_yet("Flexible_wing", key, {"*"}, "flexible wing parameter (iMask=Flexible_wing)"));
  t.insert(t.end(), flusi_rest.begin(), flusi_rest.end());
  // [Insects] keys of FLUSI's that are neither a body, wing or motion choice nor a wing file's:
  // the second wing pair, wing FSI, and the geometry of bodies and wings Wingbeat refuses.
  const std::vector<KeySpec> flusi_insects = {
      not_yet("Insects", "LeftWing2", off, "FLUSI's second pair of wings"),
      not_yet("Insects", "RightWing2", off, "FLUSI's second pair of wings"),
      not_yet("Insects", "WingShape2", {"*"}, "outline of the second pair (read by FLUSI only with it)"),
      not_yet("Insects", "FlappingMotion_left2", {"*"}, "motion of the second left wing"),
      not_yet("Insects", "FlappingMotion_right2", {"*"}, "motion of the second right wing"),
      not_yet("Insects", "infile2", {"*"}, "kinematics file of the second pair"),
      not_yet("Insects", "x_pivot_l2", {"*"}, "hinge of the second left wing"),
      not_yet("Insects", "x_pivot_r2", {"*"}, "hinge of the second right wing"),
      not_yet("Insects", "wing_fsi", off, "FLUSI's wing FSI (wings turned by the fluid's loads)"),
      not_yet("Insects", "init_alpha_phi_theta", {"*"}, "initial wing angles of wing FSI"),
      not_yet("Insects", "pointcloudfile", {"*"}, "wing point cloud of WingShape=pointcloud"),
      not_yet("Insects", "b_body", {"*"},
              "body half-width of FLUSI's other bodies; FLUSI's default hinges (0, +-b_body, 0) are not Wingbeat's: give x_pivot_l, x_pivot_r"),
      not_yet("Insects", "L_body", {"*"}, "body length of FLUSI's other bodies"),
      not_yet("Insects", "R_head", {"*"}, "head radius of FLUSI's other bodies"),
      not_yet("Insects", "R_eye", {"*"}, "eye radius of FLUSI's other bodies"),
      not_yet("Insects", "x_head", {"*"}, "head position of FLUSI's other bodies"),
      not_yet("Insects", "x_eye_r", {"*"}, "right eye of FLUSI's other bodies"),
      not_yet("Insects", "x_eye_l", {"*"}, "left eye of FLUSI's other bodies"),
      ignored("Insects", "smoothing_thickness", "read by FLUSI, without effect there (its mask smoothing is fixed)"),
  };
  t.insert(t.end(), flusi_insects.begin(), flusi_insects.end());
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
    if (s.supported || s.ignored) continue;
    std::string values;
    for (std::size_t i = 0; i < s.inactive.size(); ++i) values += (i ? ", " : "") + s.inactive[i];
    o << "| " << s.section << " | `" << s.key << "` | " << (values == "*" ? "any" : values) << " | "
      << s.doc << " |\n";
  }
  o << "\nFLUSI keys read and ignored, because they change nothing in Wingbeat (any value; listed at\n"
       "start-up):\n\n| section | key | why |\n|---|---|---|\n";
  for (const auto& s : schema())
    if (s.ignored) o << "| " << s.section << " | `" << s.key << "` | " << s.doc << " |\n";
  return o.str();
}

}  // namespace wingbeat::io
