#pragma once
/// \file differential.hpp
/// Spectral differential operators on Fourier coefficients (pure functions of grid and input).
/// Derivatives multiply by i k with the Nyquist wavenumber set to zero (see grid::Grid::k).

#include "fft/field.hpp"
#include "grid/grid.hpp"

namespace wingbeat::ops {

using fft::Field;
using fft::VectorField;

/// ω̂ = i k × û. out must not alias u.
void curl(const grid::Grid& g, const VectorField& u, VectorField& out);
/// Component c (0, 1, 2 = x, y, z) of i k × û alone (one output field instead of three).
void curl_component(const grid::Grid& g, const VectorField& u, int c, Field& out);
/// d̂ = i k · û.
void divergence(const grid::Grid& g, const VectorField& u, Field& out);
/// One partial derivative ∂f/∂x_axis: ĝ = i k_axis f̂ (axis 0, 1, 2 = x, y, z).
void derivative(const grid::Grid& g, const Field& f, int axis, Field& out);
/// ĝ = i k f̂.
void gradient(const grid::Grid& g, const Field& f, VectorField& out);
/// Leray projection onto divergence-free fields, in place: û −= k (k·û)/|k|² (k ≠ 0).
void project_divergence_free(const grid::Grid& g, VectorField& u);
/// Solves ∇² g = f: ĝ = −f̂/|k|², with ĝ(0) = 0. In place.
void inverse_laplacian(const grid::Grid& g, Field& f);

}  // namespace wingbeat::ops
