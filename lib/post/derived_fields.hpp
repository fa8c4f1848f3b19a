#pragma once
/// \file derived_fields.hpp
/// Fields derived from a saved velocity for pictures and analysis (`wingbeat post`): vorticity,
/// the Q-criterion and the divergence, with the run's spectral derivatives (i k, the Nyquist
/// modes zero), so that the vorticity of a saved velocity is the vorticity the run saves.
/// Memory: besides the input û, at most two scratch fields and the output, so that fields of
/// the paper's size (1152 × 768 × 768) need six field copies, not the gradient's nine.
/// All functions are collective where they reduce; the fields are the rank's slabs.

#include "fft/field.hpp"
#include "fft/transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::post {

/// ω = ∇ × u in physical space, from û.
void vorticity(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, fft::VectorField& omega);

/// |v| at every point of a physical vector field.
void magnitude(const grid::Grid& g, const fft::VectorField& v, fft::Field& out);

/// The Q-criterion Q = ½(‖Ω‖² − ‖S‖²) = −½ ∂_i u_j ∂_j u_i (Hunt, Wray & Moin 1988; Ω and S
/// the antisymmetric and symmetric parts of ∇u) in physical space, from û. Q > 0 where
/// rotation dominates strain: vortex cores. a and b are scratch fields.
void q_criterion(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, fft::Field& q,
                 fft::Field& a, fft::Field& b);

/// ∇ · u in physical space, from û.
void divergence(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, fft::Field& out);

/// One field's statistics over the box (collective): mean, standard deviation (of the points,
/// 1/N), minimum, maximum. An isosurface at k σ (as the paper's |ω| pictures) uses std.
struct FieldStatistics {
  double mean = 0, std = 0, min = 0, max = 0;
};
FieldStatistics statistics(const grid::Grid& g, const fft::Field& f);

/// out = a − b, pointwise (physical fields on one grid).
void difference(const grid::Grid& g, const fft::Field& a, const fft::Field& b, fft::Field& out);

/// out += f / count (a running mean of `count` fields; out starts at zero).
void accumulate_mean(const grid::Grid& g, const fft::Field& f, int count, fft::Field& out);

}  // namespace wingbeat::post
