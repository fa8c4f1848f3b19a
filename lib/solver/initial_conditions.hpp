#pragma once
/// \file initial_conditions.hpp
/// Analytic velocity fields on the grid (physical space), used as initial conditions and as
/// exact solutions in verification (REFERENCES.md §A1).

#include <array>

#include "fft/field.hpp"
#include "fft/transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::solver {

/// 2-D Taylor–Green in the y–z plane (FLUSI taylor_green_2d), exact NS solution:
/// u = 0, v = sin y cos z F, w = −cos y sin z F, F = exp(−2ν t) on a 2π box (|k|² = 2).
/// Uses 2π y/yl, 2π z/zl so any box lengths work; decay is exp(−ν |k|² t).
void taylor_green_2d(const grid::Grid& g, double nu, double t, fft::VectorField& u);

/// 3-D Taylor–Green (HiOCFD C3.5): u = sin x cos y cos z, v = −cos x sin y cos z, w = 0.
void taylor_green_3d(const grid::Grid& g, fft::VectorField& u);

/// FLUSI's vortex ring (inicond=VortexRing, init_fields_fsi.f90, after Jause-Labert et al. 2012):
/// the azimuthal vorticity ω_θ = Γ/(π a²) exp(−((x − x0)² + (r − R)²)/a²) about the axis along x
/// through the centre, r = √((y − y0)² + (z − z0)²), core a = 0.82 R; the velocity is its Biot–
/// Savart inverse û = i k × ω̂/|k|², with no mean flow. Fills u in physical space.
struct VortexRing {
  double radius = 0.0;                 ///< R ([Geometry] Size)
  double circulation = 0.0;            ///< Γ ([InitialCondition] omega1)
  std::array<double, 3> centre{};      ///< [Geometry] x0 y0 z0
  double core() const { return 0.82 * radius; }
};
void vortex_ring(const grid::Grid& g, const fft::Transform& fft, const VortexRing& ring, fft::VectorField& u);

/// Max over the box of |a − b| / max|b| (component-wise maxima over
/// the three components of physical vector fields).
double max_relative_difference(const grid::Grid& g, const fft::VectorField& a,
                               const fft::VectorField& b);

}  // namespace wingbeat::solver
