#pragma once
/// \file shapes.hpp
/// Simple solids drawn into a MaskStore with the cosine smooth step, each in its own region:
/// sphere, cylinder (axis z), planar channel walls, and the inlet layer.

#include <array>

#include "penalization/mask_store.hpp"

namespace wingbeat::penal {

/// A sphere of diameter d at centre c (periodic), smoothing half-width h, colour 1, at rest.
void add_sphere(MaskStore& store, std::array<double, 3> centre, double diameter, double h);

/// A cylinder of diameter d with its axis along z through (cx, cy), colour 1, at rest.
void add_cylinder(MaskStore& store, double cx, double cy, double diameter, double h);

/// One wall slab normal to `axis` (Y or Z): centred at `position`, `thickness` thick, colour 0,
/// at rest. In the periodic box it closes a channel of width L − thickness.
void add_channel_wall(MaskStore& store, grid::Axis axis, double position, double thickness, double h);

/// The inlet layer: grid columns x index 0 .. columns−1, χ = 1, colour 0, u_s = target (the
/// laminar inlet; the turbulent one, inflow::TurbulentInlet, redraws the region every step).
MaskRegion& add_inlet_layer(MaskStore& store, int columns, std::array<double, 3> target);

}  // namespace wingbeat::penal
