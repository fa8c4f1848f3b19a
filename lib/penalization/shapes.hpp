#pragma once
/// \file shapes.hpp
/// Simple solids drawn into a MaskStore with the cosine smooth step, each in its own region:
/// sphere, cylinder (axis x, as FLUSI's), planar channel walls, and the inlet layer.

#include <array>

#include "penalization/mask_store.hpp"

namespace wingbeat::penal {

/// A sphere of diameter d at centre c (periodic), smoothing half-width h, colour 1, at rest.
void add_sphere(MaskStore& store, std::array<double, 3> centre, double diameter, double h);

/// A cylinder of diameter d with its axis along x through (y, z) = (cy, cz), colour 1, at rest
/// (FLUSI's iMask=cylinder, draw_cylinder_x).
void add_cylinder(MaskStore& store, double cy, double cz, double diameter, double h);

/// One wall slab normal to `axis` (Y or Z): centred at `position`, `thickness` thick, colour 0,
/// at rest. In the periodic box it closes a channel of width L − thickness.
void add_channel_wall(MaskStore& store, grid::Axis axis, double position, double thickness, double h);

/// FLUSI's iChannel=xz or xy (add_channel.f90): χ = 1 where pos_wall − thick_wall ≤ s ≤ pos_wall
/// along `axis` (Y or Z), sharp, not wrapped around the box, colour 0, at rest.
void add_flusi_channel_wall(MaskStore& store, grid::Axis axis, double pos_wall, double thick_wall);

/// The inlet layer: grid columns x index 0 .. columns−1, χ = 1, colour 0, u_s = target (the
/// laminar inlet; the turbulent one, inflow::TurbulentInlet, redraws the region every step).
MaskRegion& add_inlet_layer(MaskStore& store, int columns, std::array<double, 3> target);

}  // namespace wingbeat::penal
