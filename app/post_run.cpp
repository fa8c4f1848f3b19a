// The post commands that rebuild a run: `pressure` (the run's right-hand side at a saved state)
// and `to-body-frame` (a field seen from an insect's body frame at its time). The run's
// parameter file rebuilds the solver and its terms as `wingbeat run` does; the state comes from
// field files (their time) or a checkpoint (every term's state). Wiring only: the numerics are
// the solver's and lib/post's.
#include "post_run.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "command_line.hpp"
#include "commands.hpp"
#include "fft/transform.hpp"
#include "io/checkpoint.hpp"
#include "io/field_file.hpp"
#include "io/ini_file.hpp"
#include "io/parameters.hpp"
#include "io/run_config.hpp"
#include "operators/dealias.hpp"
#include "physics.hpp"
#include "post/frame_resample.hpp"
#include "post_files.hpp"
#include "solver/navier_stokes.hpp"

namespace wingbeat::app {

namespace {

/// The solver and its terms as `wingbeat run` builds them from a parameter file.
struct RebuiltRun {
  io::Parameters p;
  io::RunConfig c;
  grid::Grid g;
  fft::Transform fft;
  solver::NavierStokes ns;
  Physics physics;
  explicit RebuiltRun(const std::string& params)
      : p(io::Parameters::load(params, false)), c(io::RunConfig::from(p)), g(io::make_grid(c, p, MPI_COMM_WORLD)),
        fft(g, c.planner, c.wisdom_file, ops::dealias_box(g, c.fluid.dealias), c.prune), ns(g, fft, c.fluid), physics(add_physics(c, g, fft, ns)) {}

  /// The state of a checkpoint: û, the clock and every term's own state.
  void restore(const std::string& checkpoint) {
    const io::CheckpointContent content = io::read_checkpoint(checkpoint, ns);
    try {
      ns.restore_term_states(content.layers);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(checkpoint + ": " + e.what());
    }
  }
  /// A term whose state is more than the time (a free body's position, the inlet's clock) would
  /// be drawn at its initial state, wrong without a word: without a checkpoint, refused.
  void require_time_only_terms(const std::string& params, const std::string& alternative) const {
    if (c.physics.free_flight() || c.physics.inlet.turbulent)
      throw io::InputError(params + ": " + (c.physics.free_flight() ? "a free-flying insect" : "the turbulent inlet") +
                           " has a state the field files do not hold; give --checkpoint FILE" + alternative);
  }
};

}  // namespace

int post_pressure(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  const bool from_checkpoint = o.has("--checkpoint");
  if (o.positional.size() != (from_checkpoint ? 1u : 2u))
    throw std::invalid_argument("needs PARAMS.ini and either UX.h5 or --checkpoint FILE");
  RebuiltRun run(o.positional[0]);
  const std::string source = from_checkpoint ? o.values.at("--checkpoint").front() : o.positional[1];
  if (from_checkpoint) {
    run.restore(source);
  } else {
    run.require_time_only_terms(o.positional[0], " (or save p in the run: [Saving] iSavePress=1)");
    const io::FieldShape shape = io::field_shape(source, "", MPI_COMM_WORLD);
    auto u = fft::make_vector_field(run.g);
    for (int k = 0; k < 3; ++k) io::read_field(run.g, component_file(source, k), "", u[k]);  // another grid: InputError
    run.ns.set_velocity(std::move(u), shape.time);
  }
  const double t = run.ns.time();
  const std::string path = o.text("--out", io::field_file_name("p", std::lround(1000.0 * t)));
  refuse_to_replace({path}, o);  // the run's own p_NNNNNN.h5 (iSavePress) among them
  fft::Field out(run.g);
  run.ns.pressure(out);
  io::FieldAttributes a;
  a.time = t;
  a.viscosity = run.c.fluid.nu;
  a.epsi = run.physics.penalization ? run.physics.penalization->c_eta() : 0.0;
  a.params = run.p.effective_ini();
  io::write_field(run.g, out, path, "p", a, io::Precision::double_);
  if (root()) std::printf("wrote %s: the pressure at t = %.6f from %s\n", path.c_str(), t, source.c_str());
  return 0;
}

int post_to_body_frame(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.size() != 2) throw std::invalid_argument("needs PARAMS.ini and FIELD.h5");
  const std::string &params = o.positional[0], &field = o.positional[1];
  RebuiltRun run(params);
  const io::FieldShape shape = io::field_shape(field, "", MPI_COMM_WORLD);
  const double t = shape.time;
  if (o.has("--checkpoint")) {
    const std::string checkpoint = o.values.at("--checkpoint").front();
    run.restore(checkpoint);
    if (std::abs(run.ns.time() - t) > 1e-9 * std::max(1.0, std::abs(t)))
      throw io::InputError(field + ": time " + std::to_string(t) + " is not the time of " + checkpoint + " (" +
                           std::to_string(run.ns.time()) + "): the body's pose would be another one");
  } else {
    run.require_time_only_terms(params, " written at the field's time");
  }
  const auto& insects = run.physics.insect_terms;
  const int k = static_cast<int>(o.real("--insect", 1));
  if (insects.empty()) throw io::InputError(params + ": the run has no insect (iMask=Insect) whose frame to use");
  if (k < 1 || k > static_cast<int>(insects.size()))
    throw io::InputError("--insect " + std::to_string(k) + ": allowed 1 to " + std::to_string(insects.size()));
  insects[k - 1]->before_rhs(t);  // the pose at the field's time (prescribed motion; a free body's restored state)
  const insect::BodyPose& pose = insects[k - 1]->insect().pose();
  const post::Frame frame{pose.centre, pose.body};

  const std::string out_path = o.text("--out", derived_file(field, shape.dataset + "_body"));
  refuse_to_replace({out_path}, o);
  const grid::Box from = box_of_file(shape, field);
  grid::Box to = from;
  for (int a = 0; a < 3; ++a) {
    if (o.has("--n")) to.n[a] = static_cast<int>(number("--n", o.values.at("--n")[a]));
    if (o.has("--L")) to.length[a] = number("--L", o.values.at("--L")[a]);
  }
  const grid::Grid g(from, MPI_COMM_WORLD), target(to, MPI_COMM_WORLD);
  fft::Field f(g), out(target);
  io::read_field(g, field, shape.dataset, f);
  post::resample_to_frame(g, f, frame, target, out);
  write_derived(target, out, out_path, shape.dataset, shape,
                "wingbeat post to-body-frame of " + field + " (insect " + std::to_string(k) +
                    "; x_b = M_body (x - x_c), box centred on x_c)");
  if (root())
    std::printf("insect %d at t = %.6f: centre (%.6g, %.6g, %.6g); the box %g x %g x %g about it, %d x %d x %d points\n", k,
                t, pose.centre[0], pose.centre[1], pose.centre[2], to.length[0], to.length[1], to.length[2], to.n[0], to.n[1],
                to.n[2]);
  return 0;
}

}  // namespace wingbeat::app
