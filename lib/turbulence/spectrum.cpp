#include "turbulence/spectrum.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "operators/diagnostics.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::turbulence {

namespace {

double power(const fft::VectorField& uhat, std::size_t j) {
  return std::norm(uhat[0].spectral()[j]) + std::norm(uhat[1].spectral()[j]) + std::norm(uhat[2].spectral()[j]);
}

}  // namespace

double shell_width(const grid::Grid& g) {
  const double L = std::max({g.length(grid::X), g.length(grid::Y), g.length(grid::Z)});
  return 2.0 * std::numbers::pi / L;
}

std::vector<double> shell_spectrum(const grid::Grid& g, const fft::VectorField& uhat) {
  const double dk = shell_width(g);
  double kmax2 = 0.0;
  for (int d = 0; d < 3; ++d)
    for (double k2 : g.k2(d)) kmax2 = std::max(kmax2, k2);  // the same on every rank: whole axes
  int shells = static_cast<int>(std::lround(std::sqrt(3.0 * kmax2) / dk)) + 1;
  MPI_Allreduce(MPI_IN_PLACE, &shells, 1, MPI_INT, MPI_MAX, g.comm());
  std::vector<double> e(static_cast<std::size_t>(shells), 0.0);
  const int nk = g.nkx(), nx = g.n(grid::X);
  const auto& kx2 = g.k2(2);
  // Serial over rows: each mode adds into its shell (output time only, not every step).
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b) {
      const ops::SpectralRow r = ops::spectral_row(g, a, b);
      for (int i = 0; i < nk; ++i) {
        const auto s = static_cast<std::size_t>(std::lround(std::sqrt(kx2[i] + r.ky2 + r.kz2) / dk));
        e[s] += 0.5 * ops::half_spectrum_weight(i, nx) * power(uhat, r.offset + i);
      }
    }
  MPI_Allreduce(MPI_IN_PLACE, e.data(), shells, MPI_DOUBLE, MPI_SUM, g.comm());
  return e;
}

double band_energy(const grid::Grid& g, const fft::VectorField& uhat, double k_low, double k_high) {
  const double lo2 = k_low * k_low, hi2 = k_high * k_high;
  const int nk = g.nkx(), nx = g.n(grid::X);
  const auto& kx2 = g.k2(2);
  double e = ops::sum_over_rows(g, [&](const ops::SpectralRow& r) {  // once per right-hand side with forcing
    double row = 0.0;
    for (int i = 0; i < nk; ++i) {
      const double kk = kx2[i] + r.ky2 + r.kz2;
      if (kk >= lo2 && kk <= hi2 && kk > 0.0) row += 0.5 * ops::half_spectrum_weight(i, nx) * power(uhat, r.offset + i);
    }
    return row;
  });
  MPI_Allreduce(MPI_IN_PLACE, &e, 1, MPI_DOUBLE, MPI_SUM, g.comm());
  return e;
}

HitStatistics hit_statistics(const grid::Grid& g, const std::vector<double>& spectrum, double dissipation, double nu) {
  HitStatistics s;
  const double dk = shell_width(g);
  for (double e : spectrum) s.energy += e;
  s.dissipation = dissipation;
  s.u_rms = std::sqrt(2.0 * s.energy / 3.0);
  double sum = 0.0;
  for (std::size_t k = 1; k < spectrum.size(); ++k) sum += spectrum[k] / (static_cast<double>(k) * dk);
  const double u2 = s.u_rms * s.u_rms;
  s.integral = u2 > 0.0 ? std::numbers::pi / (2.0 * u2) * sum : 0.0;
  s.taylor = dissipation > 0.0 ? std::sqrt(15.0 * nu * u2 / dissipation) : 0.0;
  s.kolmogorov = dissipation > 0.0 ? std::pow(nu * nu * nu / dissipation, 0.25) : 0.0;
  s.turnover = s.u_rms > 0.0 ? s.integral / s.u_rms : 0.0;
  s.re_lambda = nu > 0.0 ? s.u_rms * s.taylor / nu : 0.0;
  double kmax = 1e300;
  for (int a = 0; a < 3; ++a)
    kmax = std::min(kmax, (2.0 / 3.0) * (g.n(grid::Axis(a)) / 2 - 1) * 2.0 * std::numbers::pi / g.length(grid::Axis(a)));
  s.kmax_eta = kmax * s.kolmogorov;
  return s;
}

HitStatistics hit_statistics(const grid::Grid& g, const fft::VectorField& uhat, double nu) {
  return hit_statistics(g, shell_spectrum(g, uhat), ops::dissipation(g, uhat, nu), nu);
}

HitStatistics rescaled_statistics(const grid::Grid& g, const fft::VectorField& uhat, double l, double S, double nu) {
  grid::Box box = g.box();
  for (double& L : box.length) L *= l;
  const grid::Grid scaled(box, g.comm(), g.order());  // the same modes, wavenumbers / l
  std::vector<double> e = shell_spectrum(scaled, uhat);
  for (double& x : e) x *= S * S;
  // ε = 2ν Σ|k|² ½|û|² with k / l and û × S: the field's own ε at ν, times (S/l)² ν_new/ν.
  const double eps = ops::dissipation(scaled, uhat, nu) * S * S;
  return hit_statistics(scaled, e, eps, nu);
}

HitStatistics mean_statistics(const std::vector<HitStatistics>& rows) {
  HitStatistics m;
  if (rows.empty()) return m;
  const double w = 1.0 / static_cast<double>(rows.size());
  for (const auto& r : rows) {
    m.energy += w * r.energy, m.dissipation += w * r.dissipation, m.u_rms += w * r.u_rms;
    m.integral += w * r.integral, m.taylor += w * r.taylor, m.kolmogorov += w * r.kolmogorov;
    m.turnover += w * r.turnover, m.re_lambda += w * r.re_lambda, m.kmax_eta += w * r.kmax_eta;
  }
  return m;
}

std::vector<std::string> statistics_columns() {
  return {"time", "E", "epsilon", "u_rms", "Lambda", "lambda", "eta", "T0", "Re_lambda", "kmax_eta"};
}

std::vector<double> statistics_row(double t, const HitStatistics& s) {
  return {t, s.energy, s.dissipation, s.u_rms, s.integral, s.taylor, s.kolmogorov, s.turnover, s.re_lambda, s.kmax_eta};
}

}  // namespace wingbeat::turbulence
