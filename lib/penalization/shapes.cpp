#include "penalization/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "penalization/smooth_step.hpp"

namespace wingbeat::penal {

namespace {

/// Index range [start, start + extent) along axis a covering [lo, hi] plus one cell.
void index_range(const grid::Grid& g, grid::Axis a, double lo, double hi, int& start, int& extent) {
  const double d = g.spacing(a);
  start = static_cast<int>(std::floor(lo / d)) - 1;
  extent = static_cast<int>(std::ceil(hi / d)) + 2 - start;
}

}  // namespace

void add_sphere(MaskStore& store, std::array<double, 3> c, double diameter, double h) {
  const grid::Grid& g = store.grid();
  const double R = 0.5 * diameter, reach = R + h;
  std::array<int, 3> start{}, extent{};
  for (int a = 0; a < 3; ++a) index_range(g, grid::Axis(a), c[a] - reach, c[a] + reach, start[a], extent[a]);
  const std::array<double, 3> L{g.length(grid::X), g.length(grid::Y), g.length(grid::Z)};
  store.add_region("sphere", start, extent).draw([=](double x, double y, double z) {
    const double dx = periodic_offset(x, c[0], L[0]), dy = periodic_offset(y, c[1], L[1]),
                 dz = periodic_offset(z, c[2], L[2]);
    return SolidPoint{smooth_step(std::sqrt(dx * dx + dy * dy + dz * dz), R, h), {0, 0, 0}, 1};
  });
}

void add_cylinder(MaskStore& store, double cy, double cz, double diameter, double h) {
  // FLUSI's iMask=cylinder (draw_cylinder_x): the axis along x, so that it serves 2-D runs too.
  const grid::Grid& g = store.grid();
  const double R = 0.5 * diameter, reach = R + h;
  std::array<int, 3> start{0, 0, 0}, extent{g.n(grid::X), 0, 0};
  index_range(g, grid::Y, cy - reach, cy + reach, start[1], extent[1]);
  index_range(g, grid::Z, cz - reach, cz + reach, start[2], extent[2]);
  const double Ly = g.length(grid::Y), Lz = g.length(grid::Z);
  store.add_region("cylinder", start, extent).draw([=](double, double y, double z) {
    const double dy = periodic_offset(y, cy, Ly), dz = periodic_offset(z, cz, Lz);
    return SolidPoint{smooth_step(std::sqrt(dy * dy + dz * dz), R, h), {0, 0, 0}, 1};
  });
}

void add_channel_wall(MaskStore& store, grid::Axis axis, double position, double thickness, double h) {
  const grid::Grid& g = store.grid();
  std::array<int, 3> start{0, 0, 0}, extent{g.n(grid::X), g.n(grid::Y), g.n(grid::Z)};
  const double half = 0.5 * thickness, L = g.length(axis);
  index_range(g, axis, position - half - h, position + half + h, start[axis], extent[axis]);
  store.add_region(std::string("channel wall ") + "xyz"[axis], start, extent, nullptr, DrawOrder::wall).draw([=](double, double y, double z) {
    const double s = axis == grid::Y ? y : z;
    return SolidPoint{smooth_step(std::abs(periodic_offset(s, position, L)), half, h), {0, 0, 0}, 0};
  });
}

void add_flusi_channel_wall(MaskStore& store, grid::Axis axis, double pos_wall, double thick_wall) {
  const grid::Grid& g = store.grid();
  std::array<int, 3> start{0, 0, 0}, extent{g.n(grid::X), g.n(grid::Y), g.n(grid::Z)};
  // The indices FLUSI's test (s = index·d within [pos_wall − thick_wall, pos_wall]) accepts.
  const double d = g.spacing(axis);
  const int first = std::max(0, static_cast<int>(std::ceil((pos_wall - thick_wall) / d - 1e-9)));
  const int last = std::min(g.n(axis) - 1, static_cast<int>(std::floor(pos_wall / d + 1e-9)));
  start[axis] = first, extent[axis] = std::max(0, last - first + 1);
  store.add_region(std::string("channel wall ") + "xyz"[axis], start, extent, nullptr, DrawOrder::wall)
      .draw([=](double, double y, double z) {
        const double s = axis == grid::Y ? y : z;
        return SolidPoint{s >= pos_wall - thick_wall && s <= pos_wall ? 1.0 : 0.0, {0, 0, 0}, 0};
      });
}

MaskRegion& add_inlet_layer(MaskStore& store, int columns, std::array<double, 3> target) {
  const grid::Grid& g = store.grid();
  MaskRegion& r = store.add_region("inlet", {0, 0, 0}, {columns, g.n(grid::Y), g.n(grid::Z)}, nullptr, DrawOrder::inlet);
  r.draw([=](double, double, double) { return SolidPoint{1.0, target, 0}; });
  return r;
}

}  // namespace wingbeat::penal
