#include "operators/diagnostics.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "operators/differential.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::ops {

namespace {

double global_sum(double local, MPI_Comm comm) {
  MPI_Allreduce(MPI_IN_PLACE, &local, 1, MPI_DOUBLE, MPI_SUM, comm);
  return local;
}

double global_max(double local, MPI_Comm comm) {
  MPI_Allreduce(MPI_IN_PLACE, &local, 1, MPI_DOUBLE, MPI_MAX, comm);
  return local;
}

/// Local Σ over the full spectrum of w(|k|²) |f̂|², from the local half spectrum.
template <class ModeWeight>
double weighted_power(const grid::Grid& g, const fft::Field& f, ModeWeight&& w) {
  const int nk = g.nkx(), nx = g.n(grid::X);
  const auto& kx2 = g.k2(2);
  const fft::Complex* s = f.spectral();
  return sum_over_rows(g, [&](const SpectralRow& r) {
    double row = 0.0;
    for (int i = 0; i < nk; ++i)
      row += half_spectrum_weight(i, nx) * w(kx2[i] + r.ky2 + r.kz2) * std::norm(s[r.offset + i]);
    return row;
  });
}

}  // namespace

std::array<double, 3> kinetic_energy_components(const grid::Grid& g, const fft::VectorField& uhat) {
  std::array<double, 3> e{};
  for (int c = 0; c < 3; ++c)
    e[c] = 0.5 * global_sum(weighted_power(g, uhat[c], [](double) { return 1.0; }), g.comm());
  return e;
}

double kinetic_energy(const grid::Grid& g, const fft::VectorField& uhat) {
  const auto e = kinetic_energy_components(g, uhat);
  return e[0] + e[1] + e[2];
}

std::array<double, 3> dissipation_components(const grid::Grid& g, const fft::VectorField& uhat, double nu) {
  std::array<double, 3> d{};
  for (int c = 0; c < 3; ++c)  // 2ν Σ |k|² ½|û_c|²
    d[c] = nu * global_sum(weighted_power(g, uhat[c], [](double kk) { return kk; }), g.comm());
  return d;
}

double dissipation(const grid::Grid& g, const fft::VectorField& uhat, double nu) {
  const auto d = dissipation_components(g, uhat, nu);
  return d[0] + d[1] + d[2];
}

namespace {

/// ⟨ω_c²⟩ per component with ω̂ = i k × û, in one pass over the spectrum (Parseval).
std::array<double, 3> mean_square_vorticity(const grid::Grid& g, const fft::VectorField& uhat) {
  const auto& kx = g.k(2);
  const int nk = g.nkx(), nx = g.n(grid::X);
  const fft::Complex *ux = uhat[0].spectral(), *uy = uhat[1].spectral(), *uz = uhat[2].spectral();
  double w0 = 0.0, w1 = 0.0, w2 = 0.0;
  const int n0 = g.s0_count(), n1 = g.s1_count();
#pragma omp parallel for collapse(2) reduction(+ : w0, w1, w2) schedule(static)
  for (int a = 0; a < n0; ++a)
    for (int b = 0; b < n1; ++b) {
      const SpectralRow r = spectral_row(g, a, b);
      for (int i = 0; i < nk; ++i) {
        const std::size_t j = r.offset + i;
        const double weight = half_spectrum_weight(i, nx);
        w0 += weight * std::norm(r.ky * uz[j] - r.kz * uy[j]);
        w1 += weight * std::norm(r.kz * ux[j] - kx[i] * uz[j]);
        w2 += weight * std::norm(kx[i] * uy[j] - r.ky * ux[j]);
      }
    }
  std::array<double, 3> w{w0, w1, w2};
  MPI_Allreduce(MPI_IN_PLACE, w.data(), 3, MPI_DOUBLE, MPI_SUM, g.comm());
  return w;
}

}  // namespace

std::array<double, 3> vorticity_dissipation_components(const grid::Grid& g, const fft::VectorField& uhat,
                                                       double nu) {
  auto w = mean_square_vorticity(g, uhat);
  for (double& x : w) x *= nu;
  return w;
}

std::array<double, 3> mean_velocity(const grid::Grid& g, const fft::VectorField& uhat) {
  std::array<double, 3> m{};
  if (g.s0_begin() == 0 && g.s0_count() > 0)
    for (int c = 0; c < 3; ++c) m[c] = uhat[c].spectral()[0].real();
  MPI_Allreduce(MPI_IN_PLACE, m.data(), 3, MPI_DOUBLE, MPI_SUM, g.comm());
  return m;
}

double enstrophy(const grid::Grid& g, const fft::VectorField& uhat) {
  const auto w = mean_square_vorticity(g, uhat);
  return 0.5 * (w[0] + w[1] + w[2]);
}

double max_magnitude(const grid::Grid& g, const fft::VectorField& u) {
  const double *x = u[0].real(), *y = u[1].real(), *z = u[2].real();
  const double m2 = reduce_points<Reduce::max>(
      g, [&](std::size_t p) { return x[p] * x[p] + y[p] * y[p] + z[p] * z[p]; });
  return std::sqrt(global_max(m2, g.comm()));
}

double max_divergence(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat,
                      fft::Field& work, bool inside_box) {
  divergence(g, uhat, work);
  if (inside_box) {
    t.backward_truncated(work);
  } else {
    t.backward(work);
  }
  const double* d = work.real();
  return global_max(reduce_points<Reduce::max>(g, [&](std::size_t p) { return std::abs(d[p]); }),
                    g.comm());
}

double physical_half_mean_square(const grid::Grid& g, const fft::Field& f) {
  const double* d = f.real();
  const double s = reduce_points<Reduce::sum>(g, [&](std::size_t p) { return d[p] * d[p]; });
  return 0.5 * global_sum(s, g.comm()) / static_cast<double>(g.points());
}

std::vector<double> energy_spectrum(const grid::Grid& g, const fft::VectorField& uhat) {
  const double dk = 2.0 * std::numbers::pi /
                    std::max({g.length(grid::X), g.length(grid::Y), g.length(grid::Z)});
  double kmax2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double k = 2.0 * std::numbers::pi / g.length(grid::Axis(a)) * (g.n(grid::Axis(a)) / 2);
    kmax2 += k * k;
  }
  const auto shells = static_cast<std::size_t>(std::lround(std::sqrt(kmax2) / dk)) + 1;
  std::vector<double> e(shells, 0.0);
  const int nk = g.nkx(), nx = g.n(grid::X);
  const auto& kx2 = g.k2(2);
  // Serial over rows: a shared histogram would need per-thread copies, and this runs rarely.
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b) {
      const SpectralRow r = spectral_row(g, a, b);
      for (int i = 0; i < nk; ++i) {
        const auto shell = static_cast<std::size_t>(std::lround(std::sqrt(kx2[i] + r.ky2 + r.kz2) / dk));
        double p = 0.0;
        for (int c = 0; c < 3; ++c) p += std::norm(uhat[c].spectral()[r.offset + i]);
        e[shell] += 0.5 * half_spectrum_weight(i, nx) * p;
      }
    }
  MPI_Allreduce(MPI_IN_PLACE, e.data(), static_cast<int>(e.size()), MPI_DOUBLE, MPI_SUM, g.comm());
  return e;
}

}  // namespace wingbeat::ops
