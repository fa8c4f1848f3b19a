#include "io/run_config.hpp"

#include <stdexcept>

#include "io/insect_config.hpp"
#include "io/scalar_config.hpp"
#include "solver/fluid_scheme.hpp"
#include "solver/initial_conditions.hpp"

namespace wingbeat::io {

time::DtRule RunConfig::dt_rule() const {
  auto rule = dt_fixed > 0.0 ? time::DtRule::fixed(dt_fixed) : time::DtRule::cfl(cfl, dt_max);
  // As FLUSI: its AB2 ends exactly at Tmax, its RK2/RK4 only with intelligent_dt.
  if (solver::fluid_scheme(fluid.scheme).ends_at_tmax || intelligent_dt) rule.end_at(tmax);
  if (intelligent_dt) {
    rule.land_on(saving.tsave, saving.tsave_first);
    rule.land_on(saving.tintegral);
  }
  return rule;
}

bool PhysicsConfig::free_flight() const {
  for (const auto& insect : insects)
    if (insect.free_flight) return true;
  return false;
}

RunConfig RunConfig::from(const Parameters& p) {
  try {
    return from_checked(p);
  } catch (const InputError& e) {
    // A misspelt section or key is only a warning, but it is often why a key is missing here
    // ([Insect] for [Insects]: "FlappingMotion needs a kinematics file").
    if (p.warnings().empty()) throw;
    throw InputError(with_warnings(e.what(), p.warnings()));
  }
}

RunConfig RunConfig::from_checked(const Parameters& p) {
  RunConfig c;
  c.source = p.file();
  c.box.n = {static_cast<int>(p.integer("Resolution", "nx")), static_cast<int>(p.integer("Resolution", "ny")),
             static_cast<int>(p.integer("Resolution", "nz"))};
  if (c.box.n[0] % 2 != 0)
    throw InputError(p.where("Resolution", "nx") + "must be even (allowed: even integers >= 4)");
  c.box.length = {p.real("Geometry", "xl"), p.real("Geometry", "yl"), p.real("Geometry", "zl")};
  c.fluid.nu = p.real("ReynoldsNumber", "nu");
  c.fluid.dealias = p.boolean("Dealiasing", "iDealias");
  // AB2_rigid_solid is FLUSI's AB2 with the free bodies coupled (their own AB2, in their term).
  const std::string method = p.text("Time", "iTimeMethodFluid");
  c.fluid.scheme = method == "AB2_rigid_solid" ? "AB2" : method;
  c.tmax = p.real("Time", "Tmax");
  c.nt = p.integer("Time", "nt");
  c.cfl = p.real("Time", "CFL");
  c.dt_fixed = p.real("Time", "dt_fixed");
  c.dt_max = p.real("Time", "dt_max");
  c.intelligent_dt = p.boolean("Time", "intelligent_dt");
  c.inicond = p.text("InitialCondition", "inicond");
  // FLUSI's restart: inicond=backup::FILE, or bare backup for the newer of its two backups.
  if (c.inicond == "backup") c.backup = "auto";
  if (c.inicond.starts_with("backup::")) c.backup = c.inicond.substr(8);
  const char* files[3] = {"file_ux", "file_uy", "file_uz"};
  for (int i = 0; i < 3; ++i) {
    c.infiles[i] = p.text("InitialCondition", files[i]);
    if (c.inicond == "infile" && (c.infiles[i].empty() || c.infiles[i] == "none"))
      throw InputError(p.where("InitialCondition", files[i]) +
                       "inicond=infile needs an HDF5 file here (allowed: a path)");
  }
  c.mean_flow = {p.real("MeanFlow", "ux"), p.real("MeanFlow", "uy"), p.real("MeanFlow", "uz")};
  // [Geometry] x0, y0, z0: the obstacle's (and the ring's) centre; FLUSI's default is the box centre.
  std::array<double, 3> centre{};
  const char* centre_keys[3] = {"x0", "y0", "z0"};
  for (int i = 0; i < 3; ++i)
    centre[i] = p.given("Geometry", centre_keys[i]) ? p.real("Geometry", centre_keys[i]) : 0.5 * c.box.length[i];
  // [Geometry] Size: FLUSI's default 0 draws no sphere, cylinder or ring, so where one is drawn
  // the file names it.
  const std::string mask = p.text("Penalization", "iMask");
  const bool obstacle = p.boolean("Penalization", "iPenalization") && (mask == "sphere" || mask == "cylinder" || mask == "cylinder_x");
  if ((obstacle || c.inicond == "VortexRing") && !p.given("Geometry", "Size"))
    throw InputError(p.file() + ": [Geometry] Size is required with " + (obstacle ? "iMask=" + mask : std::string("inicond=VortexRing")) +
                     " (allowed: " + allowed_text(*find_spec("Geometry", "Size")) + "): FLUSI's default 0 draws nothing");
  const double size = p.given("Geometry", "Size") ? p.real("Geometry", "Size") : 0.0;
  if (c.inicond == "VortexRing") {
    c.vortex_ring.radius = size;
    c.vortex_ring.circulation = p.real("InitialCondition", "omega1");
    c.vortex_ring.centre = centre;
  }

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
  s.striding = static_cast<int>(p.integer("Saving", "striding"));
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
  if (ph.mask == "cylinder_x") ph.mask = "cylinder";  // FLUSI: one shape, two names (mask_fsi.f90)
  ph.c_eta = p.real("Penalization", "eps");
  ph.cfl_eta = p.real("Time", "CFL_eta");
  ph.smoothing_dx = p.real("Penalization", "smoothing");
  ph.forces = p.boolean("Penalization", "compute_forces");
  ph.unsteady_corrections = p.boolean("Penalization", "unst_corrections");
  ph.channel = p.text("Penalization", "iChannel");
  ph.thick_wall = p.real("Penalization", "thick_wall");
  ph.pos_wall = p.real("Penalization", "pos_wall");
  ph.centre = centre;
  ph.size = size;  // 0 where nothing uses it
  ph.mean_flow_modes = {p.text("MeanFlow", "iMeanFlow_x"), p.text("MeanFlow", "iMeanFlow_y"),
                        p.text("MeanFlow", "iMeanFlow_z")};
  // FLUSI's older files switch the mean flow with iMeanFlow=1 (params.f90: "for compatibility with
  // old files"), which overrides the three modes.
  if (p.text("MeanFlow", "iMeanFlow") == "1") ph.mean_flow_modes = {"fixed", "fixed", "fixed"};
  ph.m_fluid = p.real("MeanFlow", "m_fluid");
  ph.sponge = p.boolean("Sponge", "iVorticitySponge");
  if (ph.sponge) {
    // FLUSI's defaults give no sponge (top_cover, 0 points) or divide by zero (eps_sponge = 0):
    // with the sponge on, the file names all three.
    for (const char* key : {"iSpongeType", "sponge_thickness", "eps_sponge"})
      if (!p.given("Sponge", key))
        throw InputError(p.file() + ": [Sponge] " + key + " is required with iVorticitySponge=yes (" +
                         allowed_text(*find_spec("Sponge", key)) + "): FLUSI's default " +
                         (std::string(key) == "iSpongeType" ? "top_cover is not supported yet"
                                                             : "0 gives no sponge or divides by zero"));
    ph.sponge_type = p.text("Sponge", "iSpongeType");
    ph.c_sponge = p.real("Sponge", "eps_sponge");
    ph.sponge_thickness = static_cast<int>(p.integer("Sponge", "sponge_thickness"));
  }
  ph.laminar_inlet = p.boolean("TurbulentInlet", "laminar_inlet");
  ph.inlet_thickness = static_cast<int>(p.integer("TurbulentInlet", "inlet_thickness"));
  ph.inlet = read_inlet_config(p);
  if (ph.mask == "Insect") {
    ph.insect = true;
    if (!p.boolean("Penalization", "iMoving"))
      throw InputError(p.where("Penalization", "iMoving") + "iMask=Insect moves its wings: needs iMoving=1");
    for (int k = 0; k < p.insect_sections(); ++k) ph.insects.push_back(read_insect(p, k, c.box));
  } else if (p.insect_sections() > 1) {
    throw InputError(p.file() + ": [Insects2] .. describe further insects: needs [Penalization] iMask=Insect");
  }
  const bool coupled = p.text("Time", "iTimeMethodFluid") == "AB2_rigid_solid";
  if (coupled && !ph.free_flight())
    throw InputError(p.where("Time", "iTimeMethodFluid") +
                     "AB2_rigid_solid couples the fluid to a free-flying insect: needs iMask=Insect and "
                     "BodyMotion=free_flight in [Insects] or an [InsectsK] (allowed here: AB2, AB2_ETD, RK2, RK4)");
  for (const auto& insect : ph.insects)
    if (insect.free_flight && !coupled)
      throw InputError(p.where(insect.section, "BodyMotion") +
                       "free_flight needs [Time] iTimeMethodFluid=AB2_rigid_solid (FLUSI's coupled stepper)");
  const bool solids = ph.mask != "none" || ph.channel != "no" || ph.laminar_inlet || ph.inlet.turbulent;
  if (solids && !ph.penalization)
    throw InputError(p.where("Penalization", "iPenalization") +
                     "laminar_inlet or use_turbulent_inlet need iPenalization=1: the inlet is a penalized layer (allowed: 1)");
  if (ph.inlet.turbulent && ph.laminar_inlet)
    throw InputError(p.where("TurbulentInlet", "laminar_inlet") +
                     "the laminar inlet is the turbulent one without u': set one of laminar_inlet, use_turbulent_inlet");
  if (ph.inlet.turbulent && !p.boolean("Penalization", "iMoving"))
    throw InputError(p.where("Penalization", "iMoving") + "use_turbulent_inlet redraws its layer every step: needs iMoving=1 (FLUSI)");
  if (ph.inlet.turbulent && ph.mean_flow_modes[0] != "fixed")
    throw InputError(p.where("MeanFlow", "iMeanFlow_x") +
                     "use_turbulent_inlet carries its field at the mean flow ux: needs iMeanFlow_x=fixed (allowed: fixed)");
  for (int i = 0; i < 3; ++i)
    if (ph.mean_flow_modes[i] == "dynamic" && !ph.penalization)
      throw InputError(p.where("MeanFlow", std::string("iMeanFlow_") + "xyz"[i]) +
                       "dynamic mean flow reacts to the penalization force: needs iPenalization=1");
  if (ph.sponge && ph.sponge_thickness > c.box.n[0])
    throw InputError(p.where("Sponge", "sponge_thickness") + "thicker than nx = " + std::to_string(c.box.n[0]));
  if ((ph.laminar_inlet || ph.inlet.turbulent) && ph.inlet_thickness > c.box.n[0])
    throw InputError(p.where("TurbulentInlet", "inlet_thickness") + "thicker than nx = " + std::to_string(c.box.n[0]));
  if (s.solid_velocity && !ph.penalization)
    throw InputError(p.where("Saving", "iSaveSolidVelocity") + "there is no solid without iPenalization=1");

  auto& tu = c.turbulence;
  const std::string forcing = p.text("Forcing", "forcing_type");
  if (forcing != "none") {
    turbulence::ForcingParameters f;
    f.type = forcing == "machiels" ? turbulence::ForcingType::machiels : turbulence::ForcingType::kaneda;
    f.kf = p.real("Forcing", "kf");
    f.upper = p.real("Forcing", "kf_upper");
    f.eps = p.real("Forcing", "eps_forcing");
    f.nu = c.fluid.nu;
    if (!(f.kf > 0.0))
      throw InputError(p.where("Forcing", "kf") + "forcing_type=" + forcing + " needs the forced wavenumber kf > 0 (allowed: > 0)");
    if (f.type == turbulence::ForcingType::machiels && !(f.eps > 0.0))
      throw InputError(p.where("Forcing", "eps_forcing") + "forcing_type=machiels injects eps_forcing: needs eps_forcing > 0");
    if (f.type == turbulence::ForcingType::kaneda && !(c.fluid.nu > 0.0))
      throw InputError(p.where("ReynoldsNumber", "nu") + "forcing_type=kaneda balances the viscous dissipation: needs nu > 0");
    tu.forcing = f;
  }
  tu.statistics = tu.forcing.has_value() || p.boolean("Saving", "iSaveTurbulence");
  tu.rogallo.energy = p.real("InitialCondition", "omega1");
  tu.rogallo.seed = static_cast<std::uint64_t>(p.integer("InitialCondition", "seed"));
  if (c.inicond == "turbulence_rogallo" && !(tu.rogallo.energy > 0.0))
    throw InputError(p.where("InitialCondition", "omega1") + "inicond=turbulence_rogallo needs the field's energy omega1 > 0");

  c.scalars = read_scalar_config(p, ph.c_eta);

  c.planner = fft::parse_planner(p.text("FFT", "planner"));
  c.wisdom_file = p.text("FFT", "wisdom_file");
  c.prune = p.boolean("FFT", "prune");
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
  if (c.physics.inlet.turbulent) check_inlet_files(c.physics.inlet, g);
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

void initial_velocity(const RunConfig& c, const grid::Grid& g, const fft::Transform& fft, fft::VectorField& u) {
  if (c.inicond == "turbulence_rogallo") return turbulence::rogallo_field(g, fft, c.turbulence.rogallo, u);
  for (auto& f : u) f.fill_zero();
  if (c.inicond == "quiescent") return;
  if (c.inicond == "MeanFlow") {
    for (int i = 0; i < 3; ++i)
      for (std::size_t p = 0; p < 2 * u[i].capacity(); ++p) u[i].real()[p] = c.mean_flow[i];
    return;
  }
  if (c.inicond == "taylor_green_2d") return solver::taylor_green_2d(g, c.fluid.nu, 0.0, u);
  if (c.inicond == "taylor_green_3d") return solver::taylor_green_3d(g, u);
  if (c.inicond == "VortexRing") return solver::vortex_ring(g, fft, c.vortex_ring, u);
  if (c.inicond == "infile") {
    for (int i = 0; i < 3; ++i) read_field(g, c.infiles[i], "", u[i]);
    return;
  }
  throw std::logic_error("initial condition '" + c.inicond + "' passed the schema but has no code");
}

}  // namespace wingbeat::io
