#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fft/transform.hpp"
#include "operators/diagnostics.hpp"
#include "operators/spectral_loop.hpp"
#include "turbulence/forcing.hpp"
#include "turbulence/precursor_plan.hpp"
#include "turbulence/rogallo.hpp"
#include "turbulence/spectrum.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

// u = (0, A sin(m 2π x / L), 0): one Fourier mode, solenoidal, every statistic in closed form.
void single_mode(const grid::Grid& g, const fft::Transform& t, double a, int m, fft::VectorField& uhat) {
  for (auto& f : uhat) f.fill_zero();
  const double L = g.length(grid::X);
  test_fields::fill(g, uhat[1], [&](double x, double, double) { return a * std::sin(m * tau * x / L); });
  t.forward(uhat);
}

// Σ Re(û* · n̂) over the full spectrum: the power n feeds into ½⟨|u|²⟩.
double power_into(const grid::Grid& g, const fft::VectorField& uhat, const fft::VectorField& nhat) {
  const int nk = g.nkx(), nx = g.n(grid::X);
  double p = ops::sum_over_rows(g, [&](const ops::SpectralRow& r) {
    double row = 0.0;
    for (int i = 0; i < nk; ++i)
      for (int c = 0; c < 3; ++c)
        row += ops::half_spectrum_weight(i, nx) *
               std::real(std::conj(uhat[c].spectral()[r.offset + i]) * nhat[c].spectral()[r.offset + i]);
    return row;
  });
  MPI_Allreduce(MPI_IN_PLACE, &p, 1, MPI_DOUBLE, MPI_SUM, g.comm());
  return p;
}

}  // namespace

TEST(HitStatistics, OfOneFourierModeAreExact) {
  // A box of 4 (the tunnel's lateral size, dk = π/2), not FLUSI's 2π: the wavenumbers are physical.
  for (double L : {tau, 4.0}) {
    grid::Grid g({{32, 32, 32}, {L, L, L}}, MPI_COMM_WORLD);
    fft::Transform t(g);
    auto uhat = fft::make_vector_field(g);
    const double a = 0.7, nu = 1e-2;
    const int m = 3;
    single_mode(g, t, a, m, uhat);
    const double k = m * tau / L, E = a * a / 4, eps = 2 * nu * k * k * E, u2 = 2 * E / 3;
    const auto e = turbulence::shell_spectrum(g, uhat);
    ASSERT_GT(e.size(), 4u);
    EXPECT_NEAR(e[3], E, 1e-14);
    EXPECT_NEAR(e[2] + e[4], 0.0, 1e-14);
    EXPECT_NEAR(turbulence::band_energy(g, uhat, k - 0.1, k + 0.1), E, 1e-14);
    EXPECT_LT(turbulence::band_energy(g, uhat, k + 0.1, k + 5), 1e-28);  // the transform's round-off
    const auto s = turbulence::hit_statistics(g, uhat, nu);
    EXPECT_NEAR(s.energy, E, 1e-14);
    EXPECT_NEAR(s.dissipation, eps, 1e-14 * eps / nu);
    EXPECT_NEAR(s.u_rms, std::sqrt(u2), 1e-14);
    const double Lambda = std::numbers::pi / (2 * u2) * E / k;
    EXPECT_NEAR(s.integral, Lambda, 1e-13);
    EXPECT_NEAR(s.taylor, std::sqrt(15 * nu * u2 / eps), 1e-13);
    EXPECT_NEAR(s.kolmogorov, std::pow(nu * nu * nu / eps, 0.25), 1e-14);
    EXPECT_NEAR(s.turnover, Lambda / std::sqrt(u2), 1e-13);
    EXPECT_NEAR(s.re_lambda, std::sqrt(u2) * std::sqrt(15 * nu * u2 / eps) / nu, 1e-10);
    EXPECT_NEAR(s.kmax_eta, (2.0 / 3.0) * 15 * (tau / L) * std::pow(nu * nu * nu / eps, 0.25), 1e-13);
  }
}

TEST(Rogallo, IsSolenoidalHasItsEnergyAndDoesNotDependOnTheRanks) {
  const grid::Box box{{32, 32, 32}, {tau, tau, tau}};
  grid::Grid g(box, MPI_COMM_WORLD), alone(box, MPI_COMM_SELF);
  fft::Transform t(g), t_alone(alone);
  auto u = fft::make_vector_field(g), v = fft::make_vector_field(alone);
  turbulence::RogalloParameters p;
  p.seed = 42, p.energy = 0.5;
  turbulence::rogallo_field(g, t, p, u);
  turbulence::rogallo_field(alone, t_alone, p, v);
  // This rank's points of the distributed field against the same points of the whole field.
  double diff = 0.0, largest = 0.0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x)
        for (int c = 0; c < 3; ++c) {
          const double a = u[c].real()[g.physical_index(z, y, x)];
          const double b = v[c].real()[alone.physical_index(g.z_begin() + z, y, x)];
          diff = std::max(diff, std::abs(a - b)), largest = std::max(largest, std::abs(b));
        }
  EXPECT_GT(largest, 0.1);
  EXPECT_LT(diff, 1e-13 * largest);
  t.forward(u);
  EXPECT_NEAR(ops::kinetic_energy(g, u), 0.5, 1e-13);
  auto work = fft::Field(g);
  EXPECT_LT(ops::max_divergence(g, t, u, work), 1e-12);
  // The prescribed spectrum 100 k⁴/k_p⁵ exp(−2 (k/k_p)²) peaks at k = k_p = 2 (shell sums of
  // random phases scatter about it, but the peak shell holds).
  const auto e = turbulence::shell_spectrum(g, u);
  EXPECT_EQ(std::distance(e.begin(), std::max_element(e.begin(), e.end())), 2);
  EXPECT_LT(e[0], 1e-28);  // no mean flow (round-off of the transforms)
  p.seed = 43;  // another seed, another field of the same energy
  turbulence::rogallo_field(g, t, p, v = fft::make_vector_field(g));
  t.forward(v);
  EXPECT_NEAR(ops::kinetic_energy(g, v), 0.5, 1e-13);
  EXPECT_GT(std::abs(turbulence::shell_spectrum(g, v)[1] - e[1]), 1e-6);
}

TEST(HitForcing, FeedsInTheDissipationOrTheGivenPowerOnItsBandAlone) {
  grid::Grid g({{32, 32, 32}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  auto uhat = fft::make_vector_field(g);
  turbulence::RogalloParameters rp;
  rp.energy = 0.5;
  turbulence::rogallo_field(g, t, rp, uhat);
  t.forward(uhat);
  const double nu = 0.01, eps = ops::dissipation(g, uhat, nu);
  for (auto type : {turbulence::ForcingType::kaneda, turbulence::ForcingType::machiels}) {
    turbulence::ForcingParameters fp;
    fp.type = type, fp.kf = 2.0, fp.upper = 1.5, fp.eps = 0.3, fp.nu = nu;
    turbulence::HitForcing forcing(g, fp);
    auto nhat = fft::make_vector_field(g);
    for (auto& f : nhat) f.fill_zero();
    forcing.add_spectral(uhat, nhat, 0.0);
    const double expected = type == turbulence::ForcingType::kaneda ? eps : 0.3;
    EXPECT_NEAR(power_into(g, uhat, nhat), expected, 1e-13 * expected);
    EXPECT_NEAR(forcing.power(), expected, 1e-13 * expected);
    // Only 1.5 <= |k| <= 3.5 is forced.
    const double in_band = turbulence::band_energy(g, nhat, 1.5, 3.5), all = turbulence::band_energy(g, nhat, 0, 1e9);
    EXPECT_GT(in_band, 0.0);
    EXPECT_EQ(all, in_band);
  }
}

TEST(PrecursorPlan, RescaledRowHasTheTargetAndTheSameReynoldsNumber) {
  turbulence::InflowTarget t;  // the paper's state A/B: I = 0.33, Λ = 0.77 R at the tunnel's ν
  const auto p = turbulence::plan_precursor(t);
  EXPECT_FALSE(p.integral_capped);
  EXPECT_NEAR(p.insect.u_rms / t.u_inf, 0.33, 1e-12);
  EXPECT_NEAR(p.insect.integral, 0.77, 1e-12);
  EXPECT_NEAR(p.precursor.u_rms, 1.0, 1e-12);
  // Dynamic similarity: the dimensionless numbers do not change with the units.
  EXPECT_NEAR(p.insect.re_lambda, p.precursor.re_lambda, 1e-9 * p.precursor.re_lambda);
  EXPECT_NEAR(p.insect.kmax_eta, p.precursor.kmax_eta, 1e-12);
  EXPECT_NEAR(p.insect.taylor, p.precursor.taylor * p.length_scale, 1e-12);
  EXPECT_NEAR(p.nu * p.length_scale * p.rescale, t.nu, 1e-15);
  // The model's own relations: Re_λ² = 15 u Λ / (C_ε ν), C_ε from Donzis et al. at that Re_λ.
  EXPECT_NEAR(p.c_epsilon, turbulence::dissipation_coefficient(p.precursor.re_lambda), 1e-12);
  EXPECT_NEAR(p.precursor.re_lambda * p.precursor.re_lambda, 15.0 * p.precursor.integral / (p.c_epsilon * p.nu),
              1e-9 * p.precursor.re_lambda * p.precursor.re_lambda);
  // A larger Λ than kf = 1 allows in the box is capped and said so.
  t.integral = 1.54;
  const auto capped = turbulence::plan_precursor(t);
  EXPECT_TRUE(capped.integral_capped);
  EXPECT_DOUBLE_EQ(capped.kf, 1.0);
  t.n = 15;
  EXPECT_THROW(turbulence::plan_precursor(t), std::invalid_argument);
}

TEST(PrecursorPlan, MomentsGiveWhatTheStatisticsOfAFieldGive) {
  grid::Grid g({{32, 32, 32}, {4.0, 4.0, 4.0}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  auto uhat = fft::make_vector_field(g);
  single_mode(g, t, 0.7, 3, uhat);
  const auto s = turbulence::hit_statistics(g, uhat, 1e-2);
  const auto m = turbulence::statistics_from_moments(s.energy, s.dissipation, s.integral, 1e-2, 32, 4.0);
  EXPECT_NEAR(m.taylor, s.taylor, 1e-14);
  EXPECT_NEAR(m.kolmogorov, s.kolmogorov, 1e-14);
  EXPECT_NEAR(m.re_lambda, s.re_lambda, 1e-10);
  EXPECT_NEAR(m.kmax_eta, s.kmax_eta, 1e-14);
  EXPECT_NEAR(m.turnover, s.turnover, 1e-14);
}

TEST(HitStatistics, RescaledToOtherUnitsEqualTheFieldBuiltInThoseUnits) {
  grid::Grid hit({{32, 32, 32}, {tau, tau, tau}}, MPI_COMM_WORLD), tunnel({{32, 32, 32}, {4.0, 4.0, 4.0}}, MPI_COMM_WORLD);
  fft::Transform th(hit), tt(tunnel);
  auto a = fft::make_vector_field(hit), b = fft::make_vector_field(tunnel);
  single_mode(hit, th, 1.0, 3, a);
  single_mode(tunnel, tt, 0.4, 3, b);  // the same mode in a box of 4 with 0.4 times the amplitude
  const auto r = turbulence::rescaled_statistics(hit, a, 4.0 / tau, 0.4, 5.9e-4);
  const auto d = turbulence::hit_statistics(tunnel, b, 5.9e-4);
  EXPECT_NEAR(r.energy, d.energy, 1e-14);
  EXPECT_NEAR(r.dissipation, d.dissipation, 1e-14);
  EXPECT_NEAR(r.integral, d.integral, 1e-13);
  EXPECT_NEAR(r.taylor, d.taylor, 1e-13);
  EXPECT_NEAR(r.kolmogorov, d.kolmogorov, 1e-14);
  EXPECT_NEAR(r.re_lambda, d.re_lambda, 1e-9);
  EXPECT_NEAR(r.kmax_eta, d.kmax_eta, 1e-13);
  const auto m = turbulence::mean_statistics({r, d});
  EXPECT_NEAR(m.taylor, d.taylor, 1e-13);
}
