#include "physics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "inflow/inlet_term.hpp"
#include "solver/fault_injection.hpp"
#include "penalization/mean_flow.hpp"
#include "penalization/shapes.hpp"
#include "sponge/vorticity_sponge.hpp"
#include "turbulence/forcing.hpp"

namespace wingbeat::app {

namespace {

/// An insect's parameters once the grid is known: the wing thickness and FLUSI's smoothing.
insect::InsectParameters on_grid(const io::InsectConfig& ic, const grid::Grid& g) {
  insect::InsectParameters ip = ic.parameters;
  ip.wing_thickness = ic.wing_thickness_in_dx ? ic.wing_thickness_value * g.spacing(grid::Y) : ic.wing_thickness_value;
  ip.smooth = std::max({g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)});  // FLUSI: 1.0 max(dx)
  return ip;
}

std::array<double, 3> box_of(const grid::Grid& g) { return {g.length(grid::X), g.length(grid::Y), g.length(grid::Z)}; }
std::array<double, 3> spacing_of(const grid::Grid& g) { return {g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)}; }

}  // namespace

Physics add_physics(const io::RunConfig& c, const grid::Grid& g, const fft::Transform& fft,
                    solver::NavierStokes& ns) {
  const auto& p = c.physics;
  Physics physics;
  if (p.penalization) {
    physics.mask = std::make_unique<penal::MaskStore>(g);
    const double h = p.smoothing_dx * std::max({g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)});
    if (p.mask == "sphere") penal::add_sphere(*physics.mask, p.centre, p.size, h);
    if (p.mask == "cylinder") {
      // FLUSI smooths its cylinder over 1.5 max(dy, dz): the spacings across its axis.
      const double across = p.smoothing_dx * std::max(g.spacing(grid::Y), g.spacing(grid::Z));
      penal::add_cylinder(*physics.mask, p.centre[1], p.centre[2], p.size, across);
    }
    if (p.channel != "no")
      penal::add_flusi_channel_wall(*physics.mask, p.channel == "xz" ? grid::Y : grid::Z, p.pos_wall, p.thick_wall);
    if (p.laminar_inlet) penal::add_inlet_layer(*physics.mask, p.inlet_thickness, c.mean_flow);
    if (p.inlet.turbulent) {
      inflow::FrozenField field = io::load_frozen_field(p.inlet, g);
      double umax = field.local_max_magnitude();
      MPI_Allreduce(MPI_IN_PLACE, &umax, 1, MPI_DOUBLE, MPI_MAX, g.comm());
      if (g.rank() == 0) std::printf("turbulent inlet: max |u'| = %.6g after rescale = %g\n", umax, p.inlet.rescale);
      penal::MaskRegion& layer = penal::add_inlet_layer(*physics.mask, p.inlet_thickness, c.mean_flow);
      ns.add_term(std::make_unique<inflow::TurbulentInlet>(g, layer, std::move(field), c.mean_flow, 0.0));
    }
    const int insects = static_cast<int>(p.insects.size());
    auto term = std::make_unique<penal::Penalization>(*physics.mask, p.c_eta, p.cfl_eta, p.centre,
                                                      p.unsteady_corrections, penal::colour_count(insects));
    penal::Penalization& penalization = *term;
    physics.penalization = term.get();
    ns.add_term(std::move(term));
    for (int k = 0; k < insects; ++k) {
      const io::InsectConfig& ic = p.insects[static_cast<std::size_t>(k)];
      auto& insect = *physics.insects.emplace_back(std::make_unique<insect::Insect>(on_grid(ic, g), box_of(g)));
      const auto index_box = insect.index_box(spacing_of(g));
      const std::string name = insects == 1 ? "insect" : "insect" + std::to_string(k + 1);
      // Its region may overlap the inlet's, a wall's or another insect's: FLUSI's max rule decides
      // at the points they share (MaskStore).
      const penal::RegionBall ball = insect.region_ball(spacing_of(g));
      penal::MaskRegion& region = physics.mask->add_region(name, index_box[0], index_box[1], &ball);
      auto it = std::make_unique<insect::InsectTerm>(insect, region, penalization, ic.wing_inertia, ic.body_redraw,
                                                     ic.free_flight, spacing_of(g));
      physics.insect_terms.push_back(it.get());
      ns.add_term(std::move(it));
    }
  }
  std::array<penal::MeanFlowMode, 3> modes{};
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    modes[i] = penal::parse_mean_flow_mode(p.mean_flow_modes[i]);
    any = any || modes[i] != penal::MeanFlowMode::free;
  }
  if (any) ns.add_term(std::make_unique<penal::MeanFlow>(g, modes, c.mean_flow, p.m_fluid, physics.penalization));
  if (c.turbulence.forcing) ns.add_term(std::make_unique<turbulence::HitForcing>(g, *c.turbulence.forcing));
  // After every term that draws the mask: the sponge's before_rhs finds the solid's points in
  // its layer in the mask they drew for this right-hand side (FLUSI's mask < 1e-12 test).
  if (p.sponge)
    ns.add_term(std::make_unique<sponge::VorticitySponge>(g, fft, physics.mask.get(),
                                                          sponge::parse_sponge_type(p.sponge_type),
                                                          p.sponge_thickness, p.c_sponge));
  // The scalars read u and the mask of each right-hand side (drawn by the terms' before_rhs,
  // which all run before any add_physical) and never act on the fluid.
  if (c.scalars) {
    auto scalars = std::make_unique<scalar::PassiveScalars>(g, *c.scalars, physics.mask.get());
    physics.scalars = scalars.get();
    ns.add_term(std::move(scalars));
  }
  // Test hook (tests/app/stop_test.sh): WINGBEAT_TEST_NAN_AT_STEP=STEP[:RANK], RANK default the last.
  if (const char* v = std::getenv("WINGBEAT_TEST_NAN_AT_STEP")) {
    const std::string spec = v;
    const auto colon = spec.find(':');
    const long step = std::atol(spec.substr(0, colon).c_str());
    const int rank = colon == std::string::npos ? g.ranks() - 1 : std::atoi(spec.substr(colon + 1).c_str());
    ns.add_term(std::make_unique<solver::NanInjection>(g, step, rank));
  }
  return physics;
}

}  // namespace wingbeat::app
