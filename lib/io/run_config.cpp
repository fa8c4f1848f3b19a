#include "io/run_config.hpp"

#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "io/kinematics_file.hpp"
#include "solver/initial_conditions.hpp"

namespace wingbeat::io {

time::DtRule RunConfig::dt_rule() const {
  auto rule = dt_fixed > 0.0 ? time::DtRule::fixed(dt_fixed) : time::DtRule::cfl(cfl, dt_max);
  rule.end_at(tmax);
  if (intelligent_dt) {
    rule.land_on(saving.tsave, saving.tsave_first);
    rule.land_on(saving.tintegral);
  }
  return rule;
}

namespace {

/// FLUSI's free-flight keys (MODEL.md §5.4, §5.6), read unchanged: mass, gravity along +z,
/// J_body_yawpitchroll in the order yaw, pitch, roll, DoF, startup_conditioner, x0, v0 and
/// yawpitchroll_0 (the initial attitude). Empty when the body is tethered.
std::optional<insect::FreeFlightParameters> free_flight(const Parameters& p, const grid::Box& box,
                                                        const insect::InsectParameters& ip) {
  if (p.text("Insects", "BodyMotion") != "free_flight") return std::nullopt;
  insect::FreeFlightParameters f;
  f.body.mass = p.real("Insects", "mass");
  f.body.gravity = p.real("Insects", "gravity");
  const auto j = p.vector3("Insects", "J_body_yawpitchroll");
  for (double v : j)
    if (!(v > 0.0))
      throw InputError(p.where("Insects", "J_body_yawpitchroll") + "each moment of inertia must be > 0 (yaw pitch roll)");
  f.body.inertia = {j[2], j[1], j[0]};  // (J_roll, J_pitch, J_yaw) = (Jx, Jy, Jz) of the body frame
  try {
    f.body.dof = rigidbody::DofMask::parse(p.text("Insects", "DoF"));
  } catch (const std::invalid_argument& e) {
    throw InputError(p.where("Insects", "DoF") + e.what());
  }
  f.body.startup_conditioner = p.boolean("Insects", "startup_conditioner");
  f.body.box = box.length;  // the centre wraps periodically into the box (FLUSI)
  const auto v0 = p.vector3("Insects", "v0");
  f.initial = rigidbody::initial_state(ip.centre, {v0[0], v0[1], v0[2]}, ip.attitude);
  f.fluid_loads = p.boolean("Insects", "fluid_loads");
  return f;
}

}  // namespace

RunConfig RunConfig::from(const Parameters& p) {
  RunConfig c;
  c.box.n = {static_cast<int>(p.integer("Resolution", "nx")), static_cast<int>(p.integer("Resolution", "ny")),
             static_cast<int>(p.integer("Resolution", "nz"))};
  if (c.box.n[0] % 2 != 0)
    throw InputError(p.where("Resolution", "nx") + "must be even (allowed: even integers >= 4)");
  c.box.length = {p.real("Geometry", "xl"), p.real("Geometry", "yl"), p.real("Geometry", "zl")};
  c.fluid.nu = p.real("ReynoldsNumber", "nu");
  c.fluid.dealias = p.boolean("Dealiasing", "iDealias");
  c.fluid.scheme = p.text("Time", "iTimeMethodFluid") == "AB2_ETD" ? solver::TimeScheme::etd
                                                                   : solver::TimeScheme::integrating_factor;
  c.tmax = p.real("Time", "Tmax");
  c.nt = p.integer("Time", "nt");
  c.cfl = p.real("Time", "CFL");
  c.dt_fixed = p.real("Time", "dt_fixed");
  c.dt_max = p.real("Time", "dt_max");
  c.intelligent_dt = p.boolean("Time", "intelligent_dt");
  c.inicond = p.text("InitialCondition", "inicond");
  const char* files[3] = {"file_ux", "file_uy", "file_uz"};
  for (int i = 0; i < 3; ++i) {
    c.infiles[i] = p.text("InitialCondition", files[i]);
    if (c.inicond == "infile" && (c.infiles[i].empty() || c.infiles[i] == "none"))
      throw InputError(p.where("InitialCondition", files[i]) +
                       "inicond=infile needs an HDF5 file here (allowed: a path)");
  }
  c.mean_flow = {p.real("MeanFlow", "ux"), p.real("MeanFlow", "uy"), p.real("MeanFlow", "uz")};

  auto& s = c.saving;
  s.tsave = p.real("Saving", "tsave");
  s.tsave_first = p.real("Saving", "tsave_first");
  s.tintegral = p.real("Saving", "tintegral");
  s.truntime_hours = p.real("Saving", "truntime");
  s.wtimemax_hours = p.real("Saving", "wtimemax");
  s.naming_by_time = p.text("Saving", "naming") == "time";
  s.precision = p.text("Saving", "field_precision") == "double" ? Precision::double_ : Precision::single;
  s.backups = p.boolean("Saving", "iDoBackup");
  s.velocity = p.boolean("Saving", "iSaveVelocity");
  s.vorticity = p.boolean("Saving", "iSaveVorticity");
  s.vorticity_magnitude = p.boolean("Saving", "iSaveMagVorticity");
  s.xmf = p.boolean("Saving", "iSaveXMF");
  s.it_log = p.integer("Saving", "it_log");
  s.it_checkpoint = p.integer("Saving", "it_checkpoint");
  s.it_flush = p.integer("Saving", "it_flush");
  s.pressure = p.boolean("Saving", "iSavePress");
  s.mask = p.boolean("Saving", "iSaveMask");
  s.solid_velocity = p.boolean("Saving", "iSaveSolidVelocity");
  s.itdrag = p.integer("Saving", "itdrag");

  auto& ph = c.physics;
  ph.penalization = p.boolean("Penalization", "iPenalization");
  ph.mask = p.text("Penalization", "iMask");
  ph.c_eta = p.real("Penalization", "eps");
  ph.cfl_eta = p.real("Time", "CFL_eta");
  ph.smoothing_dx = p.real("Penalization", "smoothing");
  ph.forces = p.boolean("Penalization", "compute_forces");
  ph.unsteady_corrections = p.boolean("Penalization", "unst_corrections");
  ph.channel = p.text("Penalization", "iChannel");
  ph.thick_wall = p.real("Penalization", "thick_wall");
  ph.pos_wall = p.real("Penalization", "pos_wall");
  ph.centre = {p.real("Geometry", "x0"), p.real("Geometry", "y0"), p.real("Geometry", "z0")};
  ph.size = p.real("Geometry", "Size");
  ph.mean_flow_modes = {p.text("MeanFlow", "iMeanFlow_x"), p.text("MeanFlow", "iMeanFlow_y"),
                        p.text("MeanFlow", "iMeanFlow_z")};
  ph.m_fluid = p.real("MeanFlow", "m_fluid");
  ph.sponge = p.boolean("Sponge", "iVorticitySponge");
  ph.sponge_type = p.text("Sponge", "iSpongeType");
  ph.c_sponge = p.real("Sponge", "eps_sponge");
  ph.sponge_thickness = static_cast<int>(p.integer("Sponge", "sponge_thickness"));
  ph.laminar_inlet = p.boolean("TurbulentInlet", "laminar_inlet");
  ph.inlet_thickness = static_cast<int>(p.integer("TurbulentInlet", "inlet_thickness"));
  if (ph.mask == "Insect") {
    ph.insect = true;
    if (!p.boolean("Penalization", "iMoving"))
      throw InputError(p.where("Penalization", "iMoving") + "iMask=Insect moves its wings: needs iMoving=1");
    auto& ip = ph.insect_parameters;
    const double deg = std::numbers::pi / 180.0;
    if (p.given("Insects", "x0")) {
      const auto x0 = p.vector3("Insects", "x0");
      ip.centre = {x0[0], x0[1], x0[2]};
    } else {
      ip.centre = {0.5 * c.box.length[0], 0.5 * c.box.length[1], 0.5 * c.box.length[2]};
    }
    const auto ypr = p.vector3("Insects", "yawpitchroll_0");
    ip.attitude = {ypr[0] * deg, ypr[1] * deg, ypr[2] * deg};
    ip.eta = p.real("Insects", "eta0") * deg;
    const auto pl = p.vector3("Insects", "x_pivot_l"), pr = p.vector3("Insects", "x_pivot_r");
    ip.pivot_left = {pl[0], pl[1], pl[2]}, ip.pivot_right = {pr[0], pr[1], pr[2]};
    const std::string details = p.text("Insects", "HasDetails");
    ip.details = details == "all" ? insect::BodyDetails::all
               : details == "legs" ? insect::BodyDetails::legs
               : details == "antennae_proboscis" ? insect::BodyDetails::antennae_proboscis
                                                 : insect::BodyDetails::none;
    const std::string body_type = p.text("Insects", "BodyType");
    ip.shape = body_type == "coin" ? insect::BodyShape::coin
             : body_type == "nobody" ? insect::BodyShape::none
                                     : insect::BodyShape::bumblebee;
    ip.left_wing = p.boolean("Insects", "LeftWing");
    ip.right_wing = p.boolean("Insects", "RightWing");
    ip.periodic = p.boolean("Penalization", "periodic");
    const Length thickness = p.length("Insects", "WingThickness");
    ph.wing_thickness_value = thickness.value, ph.wing_thickness_in_dx = thickness.in_dx;
    ph.body_redraw = p.text("Insects", "body_redraw") == "flusi" ? insect::BodyRedraw::flusi : insect::BodyRedraw::keep;
    ph.wing_inertia = {p.real("Insects", "Jxx"), p.real("Insects", "Jyy"), p.real("Insects", "Jzz"), p.real("Insects", "Jxy")};
    // FLUSI reads the kinematics relative to the working folder; so do we, then beside the parameter file.
    auto kinematics = [&](const std::string& key) {
      const std::string motion = p.text("Insects", key);
      std::string file;
      if (motion == "none") return insect::FourierKinematics{};  // FLUSI: the wing at rest, all angles 0
      if (motion.rfind("from_file::", 0) == 0) file = motion.substr(11);
      else if (motion == "from_file") file = p.text("Insects", "infile");
      else throw InputError(p.where("Insects", key) + "not supported yet by Wingbeat (allowed: from_file::FILE, from_file, none)");
      if (file.empty()) throw InputError(p.where("Insects", "infile") + "FlappingMotion=from_file needs a kinematics file");
      namespace fs = std::filesystem;
      if (!fs::exists(file)) {
        const fs::path beside = fs::path(p.file()).parent_path() / file;
        if (!fs::exists(beside))
          throw InputError(p.where("Insects", key) + "kinematics file '" + file +
                           "' not found (looked in the working folder and beside the parameter file)");
        file = beside.string();
      }
      try {
        return read_kinematics_file(file);
      } catch (const InputError& e) {
        throw InputError(p.where("Insects", key) + e.what());
      }
    };
    // A wing that is not drawn needs no kinematics (FLUSI's coin names a file it never reads).
    if (ip.left_wing) ip.left = kinematics("FlappingMotion_left");
    if (ip.right_wing) ip.right = kinematics("FlappingMotion_right");
    ph.free_flight = free_flight(p, c.box, ip);
    ph.frequency_hz = p.real("Insects", "frequency_hz");
  }
  const bool coupled = p.text("Time", "iTimeMethodFluid") == "AB2_rigid_solid";
  if (coupled != ph.free_flight.has_value())
    throw InputError(coupled ? p.where("Time", "iTimeMethodFluid") +
                                   "AB2_rigid_solid couples the fluid to a free-flying insect: needs iMask=Insect and "
                                   "[Insects] BodyMotion=free_flight (allowed here: AB2, AB2_ETD)"
                             : p.where("Insects", "BodyMotion") +
                                   "free_flight needs [Time] iTimeMethodFluid=AB2_rigid_solid (FLUSI's coupled stepper)");
  const bool solids = ph.mask != "none" || ph.channel != "no" || ph.laminar_inlet;
  if (solids && !ph.penalization)
    throw InputError(p.where("Penalization", "iPenalization") +
                     "iMask, iChannel or laminar_inlet need iPenalization=1 (allowed: 1 with a solid)");
  for (int i = 0; i < 3; ++i)
    if (ph.mean_flow_modes[i] == "dynamic" && !ph.penalization)
      throw InputError(p.where("MeanFlow", std::string("iMeanFlow_") + "xyz"[i]) +
                       "dynamic mean flow reacts to the penalization force: needs iPenalization=1");
  if (ph.sponge && ph.sponge_thickness > c.box.n[0])
    throw InputError(p.where("Sponge", "sponge_thickness") + "thicker than nx = " + std::to_string(c.box.n[0]));
  if (ph.laminar_inlet && ph.inlet_thickness > c.box.n[0])
    throw InputError(p.where("TurbulentInlet", "inlet_thickness") + "thicker than nx = " + std::to_string(c.box.n[0]));
  if (s.solid_velocity && !ph.penalization)
    throw InputError(p.where("Saving", "iSaveSolidVelocity") + "there is no solid without iPenalization=1");

  c.planner = fft::parse_planner(p.text("FFT", "planner"));
  c.wisdom_file = p.text("FFT", "wisdom_file");
  return c;
}

grid::Grid make_grid(const RunConfig& c, const Parameters& p, MPI_Comm comm) {
  try {
    return grid::Grid(c.box, comm);
  } catch (const std::invalid_argument& e) {
    throw InputError(p.file() + ": [Resolution] nx ny nz = " + std::to_string(c.box.n[0]) + " " +
                     std::to_string(c.box.n[1]) + " " + std::to_string(c.box.n[2]) + ": " + e.what());
  }
}

void check_initial_condition(const RunConfig& c, const Parameters& p, const grid::Grid& g) {
  if (c.inicond != "infile") return;
  const char* keys[3] = {"file_ux", "file_uy", "file_uz"};
  for (int i = 0; i < 3; ++i) {
    try {
      check_field_file(g, c.infiles[i], "");
    } catch (const InputError& e) {
      throw InputError(p.where("InitialCondition", keys[i]) + e.what());
    }
  }
}

void initial_velocity(const RunConfig& c, const grid::Grid& g, fft::VectorField& u) {
  for (auto& f : u) f.fill_zero();
  if (c.inicond == "quiescent") return;
  if (c.inicond == "MeanFlow") {
    for (int i = 0; i < 3; ++i)
      for (std::size_t p = 0; p < 2 * u[i].capacity(); ++p) u[i].real()[p] = c.mean_flow[i];
    return;
  }
  if (c.inicond == "taylor_green_2d") return solver::taylor_green_2d(g, c.fluid.nu, 0.0, u);
  if (c.inicond == "taylor_green_3d") return solver::taylor_green_3d(g, u);
  if (c.inicond == "infile") {
    for (int i = 0; i < 3; ++i) read_field(g, c.infiles[i], "", u[i]);
    return;
  }
  throw std::logic_error("initial condition '" + c.inicond + "' passed the schema but has no code");
}

}  // namespace wingbeat::io
