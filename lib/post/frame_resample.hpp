#pragma once
/// \file frame_resample.hpp
/// A field seen from a moving frame: samples a periodic field of the box at the points of a
/// box carried by the frame (the insect's body frame, for flow pictures that follow a free-flying
/// insect). Trilinear interpolation between the grid points (second order: the error is at most
/// (h²/8) max|∂²f| per axis); periodic, so the frame's box may cross the boundaries.
/// Distributed: every rank keeps its own input planes (plus one from its neighbour) and the
/// output is assembled one output slab at a time, so no rank ever holds a whole field.

#include "fft/field.hpp"
#include "grid/grid.hpp"
#include "rigidbody/rotation.hpp"

namespace wingbeat::post {

/// A frame: its origin (global coordinates) and the rotation global → frame, x_f = M (x_g − c).
struct Frame {
  rigidbody::Vec3 origin{0, 0, 0};
  rigidbody::Mat3 to_frame = rigidbody::Mat3::Identity();
};

/// out (physical, on `target`) = f at x_g = c + Mᵀ x_f for the points x_f of target's box, whose
/// centre is the frame's origin: x_f = (i dx − Lx/2, j dy − Ly/2, k dz − Lz/2). Collective over
/// the communicator both grids share (the same one).
void resample_to_frame(const grid::Grid& g, const fft::Field& f, const Frame& frame, const grid::Grid& target,
                       fft::Field& out);

}  // namespace wingbeat::post
