#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <memory>

#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "operators/differential.hpp"
#include "operators/diagnostics.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"
#include "test_fields.hpp"
#include "time/integrating_factor.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

TEST(IntegratingFactor, EqualsTheExponentialOfEachModeAndZeroWhereDealiased) {
  grid::Grid g({{16, 8, 12}, {tau, 3.0, 2.0}}, MPI_COMM_WORLD);
  ops::DealiasMask mask(g);
  time::IntegratingFactor e(g, mask, 0.03);
  e.set_dt(0.7);
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b) {
      const auto r = ops::spectral_row(g, a, b);
      for (int i = 0; i < g.nkx(); ++i) {
        const double expected = std::exp(-0.03 * (g.k2(2)[i] + r.ky2 + r.kz2) * 0.7);
        const bool kept = ops::DealiasMask::keeps(mask.q(0, a) + mask.q(1, b) + mask.q(2, i));
        EXPECT_NEAR(e.mode(a, b, i), kept ? expected : 0.0, 1e-15);
      }
    }
}

TEST(NavierStokes, TaylorGreen2dDecaysExactly) {
  grid::Grid g({{16, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  const double nu = 0.1;
  solver::NavierStokes ns(g, t, {nu, true});
  auto u0 = fft::make_vector_field(g);
  solver::taylor_green_2d(g, nu, 0.0, u0);
  ns.set_velocity(std::move(u0));
  const auto rule = time::DtRule::cfl(0.5);
  while (ns.time() < 0.3) ns.step(rule);
  auto u = fft::make_vector_field(g), exact = fft::make_vector_field(g);
  ns.velocity_now(u);
  solver::taylor_green_2d(g, nu, ns.time(), exact);
  EXPECT_LT(solver::max_relative_difference(g, u, exact), 1e-13);
  EXPECT_NEAR(ops::kinetic_energy(g, ns.velocity_hat()), 0.25 * std::exp(-4 * nu * ns.time()), 1e-14);
}

namespace {
// A linear damping −α u in physical space and a counter of the spectral hook, to prove that
// terms plug in without touching the solver.
class Damping : public solver::Term {
 public:
  explicit Damping(double alpha, int* spectral_calls) : alpha_(alpha), calls_(spectral_calls) {}
  std::string name() const override { return "test damping"; }
  void add_physical(solver::PhysicalRhs& rhs) override {
    const std::size_t n = rhs.u[0].capacity() * 2;
    for (int c = 0; c < 3; ++c)
      for (std::size_t p = 0; p < n; ++p) rhs.n[c].real()[p] -= rhs.scale * alpha_ * rhs.u[c].real()[p];
  }
  void add_spectral(const fft::VectorField&, fft::VectorField&, double) override { ++*calls_; }
  double dt_limit() const override { return 0.004; }

 private:
  double alpha_;
  int* calls_;
};
}  // namespace

TEST(NavierStokes, TermsPlugInThroughTheirHooks) {
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  const double nu = 0.05, alpha = 0.8;
  solver::NavierStokes ns(g, t, {nu, true});
  int calls = 0;
  ns.add_term(std::make_unique<Damping>(alpha, &calls));
  EXPECT_EQ(ns.term_names().size(), 2u);
  auto u0 = fft::make_vector_field(g);
  solver::taylor_green_2d(g, nu, 0.0, u0);
  ns.set_velocity(std::move(u0));
  solver::StepInfo info;
  for (int s = 0; s < 50; ++s) info = ns.step(time::DtRule::fixed(0.01));
  EXPECT_DOUBLE_EQ(info.dt, 0.004);  // the term's limit wins over the fixed 0.01
  EXPECT_EQ(calls, 50);
  const double expected = 0.25 * std::exp(-2 * (2 * nu + alpha) * ns.time());
  EXPECT_NEAR(ops::kinetic_energy(g, ns.velocity_hat()) / expected, 1.0, 1e-5);
}

TEST(NavierStokes, NonlinearTermHasTheRotationalFormAndSign) {
  // u = (cos y, 0, cos x): ω = (0, sin x, sin y), u × ω = (−½ sin 2x, −½ sin 2y, sin x cos y);
  // the first two components are a gradient, so P(u × ω) = (0, 0, sin x cos y). One Euler step
  // with ν = 0 must give u_z = cos x + dt sin x cos y exactly (a wrong sign gives − dt).
  grid::Grid g({{16, 16, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {0.0, true});
  auto u = fft::make_vector_field(g);
  test_fields::fill(g, u[0], [](double, double y, double) { return std::cos(y); });
  test_fields::fill(g, u[2], [](double x, double, double) { return std::cos(x); });
  ns.set_velocity(std::move(u));
  const double dt = 0.01;
  ns.step(time::DtRule::fixed(dt));
  auto now = fft::make_vector_field(g);
  ns.velocity_now(now);
  EXPECT_LT(test_fields::max_error(g, now[2], [&](double x, double y, double) {
              return std::cos(x) + dt * std::sin(x) * std::cos(y);
            }), 1e-14);
  EXPECT_LT(test_fields::max_error(g, now[0], [](double, double y, double) { return std::cos(y); }), 1e-14);
  EXPECT_LT(test_fields::max_error(g, now[1], [](double, double, double) { return 0.0; }), 1e-14);
}

TEST(NavierStokes, AStepAboveTheCflLimitIsNotTaken) {
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {0.01, true});
  auto u = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u);
  ns.set_velocity(std::move(u));
  const auto info = ns.step(time::DtRule::fixed(1.0));  // CFL = 1 · 1 / (2π/8) ≈ 1.27
  EXPECT_EQ(info.status, solver::StepStatus::cfl_exceeded);
  EXPECT_GT(info.cfl, 1.0);
  EXPECT_EQ(ns.step_count(), 0);
  EXPECT_DOUBLE_EQ(ns.time(), 0.0);
}

// A non-finite update undone: FluidSchemes/EveryScheme.UndoesANonFiniteStep, for every scheme.

namespace {
/// The x impulse ½∫(r × ω)_x dV of the vortex ring's velocity (ω = ∇ × u spectrally, r from the
/// ring's centre), against the exact impulse of its Gaussian core, Γ√π/a · J with
/// J = ∫₀^∞ r² exp(−(r − R)²/a²) dr = A0 (R² + a²/2) + (a²/2) R e^{−R²/a²},
/// A0 = (a√π/2)(1 + erf(R/a)): (r × ω)_x = r ω_θ in the ring's cylinder coordinates.
double vortex_ring_impulse_error(int n) {
  const double L = 2.5;
  grid::Grid g({{n, n, n}, {L, L, L}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::VortexRing ring;
  ring.radius = 0.3125, ring.circulation = 12.0, ring.centre = {1.25, 1.25, 1.25};
  auto u = fft::make_vector_field(g), w = fft::make_vector_field(g);
  solver::vortex_ring(g, t, ring, u);
  t.forward(u);
  ops::curl(g, u, w);
  t.backward(w);
  const double d = L / n, dv = d * d * d;
  double impulse = 0.0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const std::size_t p = g.physical_index(z, y, x);
        const double Y = y * d - 1.25, Z = (g.z_begin() + z) * d - 1.25;
        impulse += 0.5 * (Y * w[2].real()[p] - Z * w[1].real()[p]) * dv;
      }
  MPI_Allreduce(MPI_IN_PLACE, &impulse, 1, MPI_DOUBLE, MPI_SUM, g.comm());
  const double R = ring.radius, a = ring.core(), E = std::exp(-R * R / (a * a));
  const double A0 = 0.5 * a * std::sqrt(std::numbers::pi) * (1.0 + std::erf(R / a));
  const double J = A0 * (R * R + 0.5 * a * a) + 0.5 * a * a * R * E;
  const double exact = ring.circulation * std::sqrt(std::numbers::pi) / a * J;
  return std::abs(impulse - exact) / exact;
}
}  // namespace

TEST(InitialConditions, VortexRingCarriesTheImpulseOfItsGaussianCore) {
  // FLUSI's ring (inicond=VortexRing) at the resolution of its test, and twice as fine: the
  // sampled core (a = 0.82 R = 3.3 dx at 32³) resolves better.
  const double coarse = vortex_ring_impulse_error(32), fine = vortex_ring_impulse_error(64);
  std::printf("vortex ring impulse, relative error: 32^3 %.3e, 64^3 %.3e\n", coarse, fine);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 1e-4);  // measured 8.7e-6 (32³: 6.5e-5); a wrong core, sign or inverse fails by O(1)
}
