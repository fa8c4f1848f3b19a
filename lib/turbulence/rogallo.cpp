#include "turbulence/rogallo.hpp"

#include <cmath>
#include <numbers>

#include "operators/diagnostics.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::turbulence {

namespace {

/// splitmix64: a well-mixed 64-bit hash, the RNG of one mode.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Uniform in [0, 1) from (seed, mode, draw).
double uniform(std::uint64_t seed, int mx, int my, int mz, int draw) {
  std::uint64_t h = mix(seed);
  for (long v : {static_cast<long>(mx), static_cast<long>(my), static_cast<long>(mz), static_cast<long>(draw)})
    h = mix(h ^ static_cast<std::uint64_t>(v + (1L << 32)));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace

void rogallo_field(const grid::Grid& g, const fft::Transform& fft, const RogalloParameters& p, fft::VectorField& u) {
  using C = fft::Complex;
  const double two_pi = 2.0 * std::numbers::pi;
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.n(grid::Z), nk = g.nkx();
  const double dkx = two_pi / g.length(grid::X), dky = two_pi / g.length(grid::Y), dkz = two_pi / g.length(grid::Z);
  for (auto& f : u) f.fill_zero();
  ops::for_each_row(g, [&](const ops::SpectralRow& r) {
    if (2 * std::abs(r.my) == ny || 2 * std::abs(r.mz) == nz) return;  // Nyquist: zero
    for (int i = 0; i < nk; ++i) {
      if (2 * i == nx) continue;
      // In the kx = 0 plane, (0, my, mz) and (0, −my, −mz) are one conjugate pair: draw for the
      // one with (my, mz) > (0, 0) lexicographically, mirror the angles for the other.
      const bool mirrored = i == 0 && (r.my < 0 || (r.my == 0 && r.mz < 0));
      const int sy = mirrored ? -r.my : r.my, sz = mirrored ? -r.mz : r.mz;
      const double kx = i * dkx, ky = r.my * dky, kz = r.mz * dkz;
      const double kabs = std::nearbyint(std::sqrt(kx * kx + ky * ky + kz * kz)), kh = std::hypot(kx, ky);
      if (kabs * kh == 0.0) continue;
      double theta1 = two_pi * uniform(p.seed, i, sy, sz, 0), theta2 = two_pi * uniform(p.seed, i, sy, sz, 1);
      const double phi = two_pi * uniform(p.seed, i, sy, sz, 2);
      if (mirrored) theta1 = std::numbers::pi - theta1, theta2 = -theta2;  // α → −conj(α), β → conj(β)
      const double ek = 100.0 * std::pow(kabs, 4) / std::pow(p.kp, 5) * std::exp(-2.0 * (kabs / p.kp) * (kabs / p.kp));
      const double amp = 2.0 * std::sqrt(ek / (4.0 * std::numbers::pi * kabs * kabs));
      const C alpha = amp * std::polar(1.0, theta1) * std::cos(phi), beta = amp * std::polar(1.0, theta2) * std::sin(phi);
      const std::size_t j = r.offset + i;
      u[0].spectral()[j] = (alpha * kabs * ky + beta * kx * kz) / (kabs * kh);
      u[1].spectral()[j] = (-alpha * kabs * kx + beta * kz * ky) / (kabs * kh);
      u[2].spectral()[j] = -beta * kh * kh / (kabs * kh);
    }
  });
  const double e = ops::kinetic_energy(g, u);
  const double s = e > 0.0 ? std::sqrt(p.energy / e) : 0.0;
  for (auto& f : u)
    for (std::size_t j = 0; j < g.spectral_size(); ++j) f.spectral()[j] *= s;
  fft.backward(u);
}

}  // namespace wingbeat::turbulence
