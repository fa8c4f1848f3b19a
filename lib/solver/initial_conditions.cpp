#include "solver/initial_conditions.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "operators/differential.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::solver {

namespace {

struct Coordinates {
  double kx, ky, kz;  // 2π / L per direction
  int z0;
};

Coordinates coordinates(const grid::Grid& g) {
  const double tau = 2.0 * std::numbers::pi;
  return {tau / g.length(grid::X), tau / g.length(grid::Y), tau / g.length(grid::Z), g.z_begin()};
}

}  // namespace

void taylor_green_2d(const grid::Grid& g, double nu, double t, fft::VectorField& u) {
  const auto c = coordinates(g);
  const double decay = std::exp(-nu * (c.ky * c.ky + c.kz * c.kz) * t);
  const double dy = g.spacing(grid::Y), dz = g.spacing(grid::Z);
  for (auto& f : u) f.fill_zero();
  ops::for_each_point(g, [&](std::size_t p, int, int y, int z) {
    const double Y = c.ky * y * dy, Z = c.kz * (c.z0 + z) * dz;
    u[1].real()[p] = std::sin(Y) * std::cos(Z) * decay;
    u[2].real()[p] = -std::cos(Y) * std::sin(Z) * decay;
  });
}

void taylor_green_3d(const grid::Grid& g, fft::VectorField& u) {
  const auto c = coordinates(g);
  const double dx = g.spacing(grid::X), dy = g.spacing(grid::Y), dz = g.spacing(grid::Z);
  for (auto& f : u) f.fill_zero();
  ops::for_each_point(g, [&](std::size_t p, int x, int y, int z) {
    const double X = c.kx * x * dx, Y = c.ky * y * dy, Z = c.kz * (c.z0 + z) * dz;
    u[0].real()[p] = std::sin(X) * std::cos(Y) * std::cos(Z);
    u[1].real()[p] = -std::cos(X) * std::sin(Y) * std::cos(Z);
  });
}

void vortex_ring(const grid::Grid& g, const fft::Transform& fft, const VortexRing& ring, fft::VectorField& u) {
  const double a = ring.core(), peak = ring.circulation / (std::numbers::pi * a * a);
  const double dx = g.spacing(grid::X), dy = g.spacing(grid::Y), dz = g.spacing(grid::Z);
  const auto& c = ring.centre;
  const int z0 = g.z_begin();
  fft::VectorField omega = fft::make_vector_field(g);
  ops::for_each_point(g, [&](std::size_t p, int x, int y, int z) {
    const double X = x * dx - c[0], Y = y * dy - c[1], Z = (z0 + z) * dz - c[2];
    const double r = std::sqrt(Y * Y + Z * Z);
    if (!(r > 1e-12)) return;  // on the axis the azimuthal direction is undefined (FLUSI: 0)
    const double w = peak * std::exp(-(X * X + (r - ring.radius) * (r - ring.radius)) / (a * a));
    omega[1].real()[p] = -w * Z / r;
    omega[2].real()[p] = w * Y / r;
  });
  fft.forward(omega);
  // û = i k × ω̂/|k|² = −i k × (∇⁻² ω)^: the curl of minus the inverse Laplacian; mean mode 0.
  for (auto& f : omega) ops::inverse_laplacian(g, f);
  ops::curl(g, omega, u);
  for (auto& f : u) {
    fft::Complex* v = f.spectral();
    for (std::size_t q = 0; q < f.capacity(); ++q) v[q] = -v[q];
  }
  fft.backward(u);
}

double max_relative_difference(const grid::Grid& g, const fft::VectorField& a,
                               const fft::VectorField& b) {
  double m[2] = {0.0, 0.0};  // max |a−b|², max |b|²
  for (int c = 0; c < 3; ++c) {
    const double *pa = a[c].real(), *pb = b[c].real();
    m[0] = std::max(m[0], ops::reduce_points<ops::Reduce::max>(
                              g, [&](std::size_t p) { return std::abs(pa[p] - pb[p]); }));
    m[1] = std::max(m[1], ops::reduce_points<ops::Reduce::max>(
                              g, [&](std::size_t p) { return std::abs(pb[p]); }));
  }
  MPI_Allreduce(MPI_IN_PLACE, m, 2, MPI_DOUBLE, MPI_MAX, g.comm());
  return m[1] > 0.0 ? m[0] / m[1] : m[0];
}

}  // namespace wingbeat::solver
