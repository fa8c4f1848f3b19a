#include "physics.hpp"

#include <algorithm>
#include <cmath>

#include "penalization/mean_flow.hpp"
#include "penalization/shapes.hpp"
#include "sponge/vorticity_sponge.hpp"

namespace wingbeat::app {

Physics add_physics(const io::RunConfig& c, const grid::Grid& g, const fft::Transform& fft,
                    solver::NavierStokes& ns) {
  const auto& p = c.physics;
  Physics physics;
  if (p.penalization) {
    physics.mask = std::make_unique<penal::MaskStore>(g);
    const double h = p.smoothing_dx * std::max({g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)});
    if (p.mask == "sphere") penal::add_sphere(*physics.mask, p.centre, p.size, h);
    if (p.mask == "cylinder") penal::add_cylinder(*physics.mask, p.centre[0], p.centre[1], p.size, h);
    if (p.channel != "no")
      penal::add_channel_wall(*physics.mask, p.channel == "xz" ? grid::Y : grid::Z, p.pos_wall, p.thick_wall, h);
    if (p.laminar_inlet) penal::add_inlet_layer(*physics.mask, p.inlet_thickness, c.mean_flow);
    auto term = std::make_unique<penal::Penalization>(*physics.mask, p.c_eta, p.cfl_eta, p.centre,
                                                      p.unsteady_corrections);
    penal::Penalization& penalization = *term;
    physics.penalization = term.get();
    ns.add_term(std::move(term));
    if (p.insect) {
      insect::InsectParameters ip = p.insect_parameters;
      ip.wing_thickness = p.wing_thickness_in_dx ? p.wing_thickness_value * g.spacing(grid::Y) : p.wing_thickness_value;
      ip.smooth = std::max({g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)});  // FLUSI: 1.0 max(dx)
      physics.insect = std::make_unique<insect::Insect>(ip, std::array<double, 3>{g.length(grid::X), g.length(grid::Y), g.length(grid::Z)});
      const std::array<double, 3> spacing{g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)};
      const auto box = physics.insect->index_box(spacing);
      auto& region = physics.mask->add_region("insect", box[0], box[1]);
      auto it = std::make_unique<insect::InsectTerm>(*physics.insect, region, penalization, p.wing_inertia,
                                                     p.body_redraw, p.free_flight, spacing);
      physics.insect_term = it.get();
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
  if (p.sponge)
    ns.add_term(std::make_unique<sponge::VorticitySponge>(g, fft, physics.mask.get(),
                                                          sponge::parse_sponge_type(p.sponge_type),
                                                          p.sponge_thickness, p.c_sponge));
  return physics;
}

}  // namespace wingbeat::app
