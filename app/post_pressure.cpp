// `wingbeat post pressure`: the pressure of a saved state with the run's own right-hand side.
// The run's parameter file rebuilds the solver and its terms (mask, sponge, mean flow, ...) as
// `wingbeat run` does; the velocity comes from field files or a checkpoint; the solver computes
// p as it does for iSavePress. Wiring only: the numerics are the solver's.
#include "post_pressure.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "command_line.hpp"
#include "fft/transform.hpp"
#include "io/checkpoint.hpp"
#include "io/field_file.hpp"
#include "io/ini_file.hpp"
#include "io/parameters.hpp"
#include "io/run_config.hpp"
#include "physics.hpp"
#include "post_files.hpp"
#include "solver/navier_stokes.hpp"

namespace wingbeat::app {

namespace {

constexpr const char* kUsage =
    "usage: wingbeat post pressure PARAMS.ini UX.h5 [--out P.h5]\n"
    "       wingbeat post pressure PARAMS.ini --checkpoint CHECKPOINT.h5 [--out P.h5]\n"
    "  p = Pi - |u|^2/2 of the saved velocity (uy, uz beside the ux file) or of a checkpoint's state, with the\n"
    "  right-hand side of the run PARAMS.ini describes (its params_used.ini): solids drawn at the field's time.\n"
    "  From velocity files only where that time is all the terms need (no free flight, no turbulent inlet);\n"
    "  a checkpoint holds every term's state and serves any case. Default output p_NNNNNN.h5 (NNNNNN = 1000 t).\n";

int pressure(const std::vector<std::string>& args) {
  const Options o = parse(args, {{"--checkpoint", 1}, {"--out", 1}});
  const bool from_checkpoint = o.has("--checkpoint");
  if (o.positional.size() != (from_checkpoint ? 1u : 2u))
    throw std::invalid_argument("needs PARAMS.ini and either UX.h5 or --checkpoint FILE");
  const io::Parameters p = io::Parameters::load(o.positional[0], false);
  const io::RunConfig c = io::RunConfig::from(p);
  const grid::Grid g = io::make_grid(c, p, MPI_COMM_WORLD);
  const fft::Transform fft(g, c.planner, c.wisdom_file);
  solver::NavierStokes ns(g, fft, c.fluid);
  const Physics physics = add_physics(c, g, fft, ns);
  std::string source;
  if (from_checkpoint) {
    source = o.values.at("--checkpoint").front();
    const io::CheckpointContent content = io::read_checkpoint(source, ns);
    try {
      ns.restore_term_states(content.layers);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(source + ": " + e.what());
    }
  } else {
    source = o.positional[1];
    // A term whose state is more than the time (a free body's position, the inlet's clock) would be
    // drawn at its initial state: wrong without a word. A checkpoint has that state.
    if (c.physics.free_flight() || c.physics.inlet.turbulent)
      throw io::InputError(o.positional[0] + ": " + (c.physics.free_flight() ? "a free-flying insect" : "the turbulent inlet") +
                           " has a state the velocity files do not hold; give --checkpoint FILE (or save p in the run: "
                           "[Saving] iSavePress=1)");
    const io::FieldShape shape = io::field_shape(source, "", MPI_COMM_WORLD);
    auto u = fft::make_vector_field(g);
    for (int k = 0; k < 3; ++k) io::read_field(g, component_file(source, k), "", u[k]);  // another grid: InputError
    ns.set_velocity(std::move(u), shape.time);
  }
  fft::Field out(g);
  ns.pressure(out);
  const double t = ns.time();
  const std::string path = o.text("--out", io::field_file_name("p", std::lround(1000.0 * t)));
  io::FieldAttributes a;
  a.time = t;
  a.viscosity = c.fluid.nu;
  a.epsi = physics.penalization ? physics.penalization->c_eta() : 0.0;
  a.params = p.effective_ini();
  io::write_field(g, out, path, "p", a, io::Precision::double_);
  if (root()) std::printf("wrote %s: the pressure at t = %.6f from %s\n", path.c_str(), t, source.c_str());
  return 0;
}

}  // namespace

int post_pressure(const std::vector<std::string>& args) { return run_collective(args[0], kUsage, [&] { return pressure(args); }); }

}  // namespace wingbeat::app
