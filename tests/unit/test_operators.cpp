#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "operators/diagnostics.hpp"
#include "operators/differential.hpp"
#include "operators/spectral_loop.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

// A box with unequal lengths so that 2π/L factors are exercised: L = (2π, π, 4π).
grid::Box box(int n) { return {{n, n, n}, {tau, tau / 2, 2 * tau}}; }

double f(double x, double y, double z) { return std::sin(2 * x) * std::cos(2 * y) * std::sin(0.5 * z + 0.3); }
double fx(double x, double y, double z) { return 2 * std::cos(2 * x) * std::cos(2 * y) * std::sin(0.5 * z + 0.3); }
double fy(double x, double y, double z) { return -2 * std::sin(2 * x) * std::sin(2 * y) * std::sin(0.5 * z + 0.3); }
double fz(double x, double y, double z) { return 0.5 * std::sin(2 * x) * std::cos(2 * y) * std::cos(0.5 * z + 0.3); }

}  // namespace

TEST(Operators, SpectralGradientIsExactOnTrigonometricFields) {
  grid::Grid g(box(16), MPI_COMM_WORLD);
  fft::Transform t(g);
  fft::Field s(g);
  auto grad = fft::make_vector_field(g);
  test_fields::fill(g, s, f);
  t.forward(s);
  ops::gradient(g, s, grad);
  t.backward(grad);
  EXPECT_LT(test_fields::max_error(g, grad[0], fx), 1e-12);
  EXPECT_LT(test_fields::max_error(g, grad[1], fy), 1e-12);
  EXPECT_LT(test_fields::max_error(g, grad[2], fz), 1e-12);
}

TEST(Operators, CurlOfGradientVanishes) {
  grid::Grid g(box(16), MPI_COMM_WORLD);
  fft::Transform t(g);
  fft::Field s(g);
  auto grad = fft::make_vector_field(g), c = fft::make_vector_field(g);
  test_fields::fill(g, s, [](double x, double y, double z) { return std::exp(std::sin(x) + std::cos(2 * y) * std::sin(0.5 * z)); });
  t.forward(s);
  ops::gradient(g, s, grad);
  ops::curl(g, grad, c);
  t.backward(c);
  for (auto& comp : c) EXPECT_LT(test_fields::max_error(g, comp, [](double, double, double) { return 0.0; }), 1e-12);
}

TEST(Operators, CurlIsExactOnAKnownField) {
  // u = (0, 0, sin x): ω = (0, −cos x, 0).
  grid::Grid g(box(8), MPI_COMM_WORLD);
  fft::Transform t(g);
  auto u = fft::make_vector_field(g), w = fft::make_vector_field(g);
  test_fields::fill(g, u[2], [](double x, double, double) { return std::sin(x); });
  t.forward(u);
  ops::curl(g, u, w);
  t.backward(w);
  EXPECT_LT(test_fields::max_error(g, w[1], [](double x, double, double) { return -std::cos(x); }), 1e-14);
  EXPECT_LT(test_fields::max_error(g, w[0], [](double, double, double) { return 0.0; }), 1e-14);
}

TEST(Operators, ProjectionLeavesNoDivergence) {
  grid::Grid g(box(16), MPI_COMM_WORLD);
  fft::Transform t(g);
  auto u = fft::make_vector_field(g);
  fft::Field work(g);
  test_fields::fill(g, u[0], [](double x, double y, double z) { return std::sin(x) * std::cos(2 * y + 0.5 * z); });
  test_fields::fill(g, u[1], [](double x, double y, double) { return std::exp(std::cos(x - 2 * y)); });
  test_fields::fill(g, u[2], [](double x, double, double z) { return std::cos(3 * x) * std::sin(0.5 * z); });
  t.forward(u);
  const double before = ops::max_divergence(g, t, u, work);
  ops::project_divergence_free(g, u);
  const double after = ops::max_divergence(g, t, u, work);
  EXPECT_GT(before, 0.1);
  EXPECT_LT(after, 1e-12);
}

TEST(Operators, InverseLaplacianUndoesTheLaplacian) {
  grid::Grid g(box(16), MPI_COMM_WORLD);
  fft::Transform t(g);
  fft::Field s(g);
  // ∇² of sin(2x)cos(2y)sin(z/2+0.3) is −(4 + 4 + 1/4) times itself (y has length π).
  test_fields::fill(g, s, [](double x, double y, double z) { return -8.25 * f(x, y, z); });
  t.forward(s);
  ops::inverse_laplacian(g, s);
  t.backward(s);
  EXPECT_LT(test_fields::max_error(g, s, f), 1e-12);
}

TEST(Operators, DealiasMaskFollowsTheEllipsoidalTwoThirdsRule) {
  grid::Grid g({{16, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  ops::DealiasMask mask(g);
  fft::Field s(g);
  for (std::size_t j = 0; j < g.spectral_size(); ++j) s.spectral()[j] = 1.0;
  mask.apply(s);
  const double t = (2.0 / 3.0) * 7.0;  // (2/3)(n/2 − 1)
  long kept = 0, expected = 0;
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b) {
      const auto r = ops::spectral_row(g, a, b);
      for (int i = 0; i < g.nkx(); ++i) {
        const double q = (i / t) * (i / t) + (r.my / t) * (r.my / t) + (r.mz / t) * (r.mz / t);
        const bool keep = q < 1.0;
        expected += keep;
        kept += s.spectral()[r.offset + i] != 0.0;
        EXPECT_EQ(s.spectral()[r.offset + i] != 0.0, keep) << "mode " << i << " " << r.my << " " << r.mz;
      }
    }
  EXPECT_EQ(kept, expected);
  ops::DealiasMask off(g, false);
  EXPECT_EQ(off.q(2, 7), 0.0);
}

TEST(Diagnostics, EnergyDissipationEnstrophyAndSpectrumOfASingleMode) {
  // u = (0, sin y cos z, −cos y sin z) on 2π³: E = 1/4, Z = ½⟨|ω|²⟩ = |k|² E = 1/2, ε = 2νZ.
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  auto u = fft::make_vector_field(g);
  test_fields::fill(g, u[1], [](double, double y, double z) { return std::sin(y) * std::cos(z); });
  test_fields::fill(g, u[2], [](double, double y, double z) { return -std::cos(y) * std::sin(z); });
  EXPECT_NEAR(ops::max_magnitude(g, u), 1.0, 1e-12);
  t.forward(u);
  EXPECT_NEAR(ops::kinetic_energy(g, u), 0.25, 1e-15);
  EXPECT_NEAR(ops::enstrophy(g, u), 0.5, 1e-14);
  EXPECT_NEAR(ops::dissipation(g, u, 0.1), 0.1, 1e-14);
  const auto spectrum = ops::energy_spectrum(g, u);
  EXPECT_NEAR(std::accumulate(spectrum.begin(), spectrum.end(), 0.0), 0.25, 1e-15);
  EXPECT_NEAR(spectrum[1], 0.25, 1e-15);  // |k| = √2 rounds to shell 1
}
