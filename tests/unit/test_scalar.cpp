// FLUSI's passive scalar (passive_scalar.f90): the finite-difference right-hand side's order in
// space, its exact discrete eigenvalue on a Fourier mode at any slab decomposition (the ghost
// planes), the AB2 stepping's order in time against the semi-discrete exact solution, FLUSI's
// form of grad D, and an exact continuation from the saved state.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "scalar/passive_scalar.hpp"

using namespace wingbeat;
using scalar::DiffusivityGradient;

namespace {

constexpr double pi = std::numbers::pi;
// FLUSI's stencils (the operator's are checked against these through the eigenvalues below).
constexpr double kA[3] = {0.79926643, -0.18941314, 0.02651995};
constexpr double kB[3] = {-5.0 / 2.0, 4.0 / 3.0, -1.0 / 12.0};

/// The discrete ∂ of e^{ikx}: i k̃, k̃ = (2/h) Σ a_j sin(j k h); the discrete ∂² gives −k̃₂.
double k_first(double k, double h) { return 2.0 / h * (kA[0] * std::sin(k * h) + kA[1] * std::sin(2 * k * h) + kA[2] * std::sin(3 * k * h)); }
double k_second(double k, double h) { return -(kB[0] + 2 * kB[1] * std::cos(k * h) + 2 * kB[2] * std::cos(2 * k * h)) / (h * h); }

bool root() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

double global_max(double v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return v;
}

void fill(const grid::Grid& g, fft::Field& f, const std::function<double(double, double, double)>& fn) {
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x)
        f.real()[g.physical_index(zl, y, x)] =
            fn(x * g.spacing(grid::X), y * g.spacing(grid::Y), (g.z_begin() + zl) * g.spacing(grid::Z));
}

double max_error(const grid::Grid& g, const fft::Field& f, const std::function<double(double, double, double)>& fn) {
  double e = 0.0;
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x)
        e = std::max(e, std::abs(f.real()[g.physical_index(zl, y, x)] -
                                 fn(x * g.spacing(grid::X), y * g.spacing(grid::Y), (g.z_begin() + zl) * g.spacing(grid::Z))));
  return global_max(e);
}

fft::VectorField uniform_velocity(const grid::Grid& g, std::array<double, 3> u) {
  auto v = fft::make_vector_field(g);
  for (int c = 0; c < 3; ++c) fill(g, v[c], [&](double, double, double) { return u[c]; });
  return v;
}

struct Case {
  std::array<double, 3> L{1.0, 2.0, 1.5}, u{0.7, -0.4, 1.1};
  double kappa = 0.05;
};

/// max |R − R_exact| for φ = sin(2πx/Lx + 2πz/Lz) cos(4πy/Ly) on an n³ grid, R_exact the
/// continuous −u·∇φ + κ∇²φ (+ κ(φx + φy + φz) with FLUSI's grad D).
double operator_error(int n, DiffusivityGradient gradient) {
  const Case c;
  const grid::Grid g(grid::Box{{n, n, n}, c.L}, MPI_COMM_WORLD);
  const double a = 2 * pi / c.L[0], b = 4 * pi / c.L[1], d = 2 * pi / c.L[2];
  const auto phi_of = [&](double x, double y, double z) { return std::sin(a * x + d * z) * std::cos(b * y); };
  const auto exact = [&](double x, double y, double z) {
    const double s = std::sin(a * x + d * z), co = std::cos(a * x + d * z), cy = std::cos(b * y), sy = std::sin(b * y);
    const double px = a * co * cy, py = -b * s * sy, pz = d * co * cy, lap = -(a * a + b * b + d * d) * s * cy;
    double r = -(c.u[0] * px + c.u[1] * py + c.u[2] * pz) + c.kappa * lap;
    if (gradient == DiffusivityGradient::flusi) r += c.kappa * (px + py + pz);
    return r;
  };
  fft::Field phi(g), rhs(g);
  fill(g, phi, phi_of);
  const auto u = uniform_velocity(g, c.u);
  scalar::ScalarParameters p;
  p.kappa = c.kappa;
  const scalar::ScalarOperator op(g, gradient);
  std::vector<double> halo;
  op.exchange(phi, halo);
  op.evaluate(p, phi, halo, u, nullptr, nullptr, nullptr, 1.0, rhs);
  return max_error(g, rhs, exact);
}

}  // namespace

TEST(PassiveScalar, RightHandSideIsFourthOrderInSpace) {
  for (auto gradient : {DiffusivityGradient::exact, DiffusivityGradient::flusi}) {
    const double e16 = operator_error(16, gradient), e32 = operator_error(32, gradient), e64 = operator_error(64, gradient);
    const double p1 = std::log2(e16 / e32), p2 = std::log2(e32 / e64);
    if (root()) std::printf("grad D %s: max error %.3e (16^3) %.3e (32^3) %.3e (64^3), orders %.2f %.2f\n",
                gradient == DiffusivityGradient::exact ? "exact" : "flusi", e16, e32, e64, p1, p2);
    EXPECT_GT(p2, 3.8);
    EXPECT_LT(p2, 4.3);
    EXPECT_LT(e64, 2e-4);
  }
}

// A Fourier mode along z is an eigenvector of the stencils: the result is exact to round-off
// whatever the slabs, here also with fewer planes per rank than the 3 ghost planes (nz = 4 on
// 2 ranks: the ghosts come from both neighbours and from the rank itself).
TEST(PassiveScalar, GhostPlanesGiveTheExactDiscreteEigenvalue) {
  for (int nz : {4, 6, 10}) {
    const double Lz = 1.3, W = 0.8, kappa = 0.02;
    const grid::Grid g(grid::Box{{4, 4, nz}, {1.0, 1.0, Lz}}, MPI_COMM_WORLD);
    const double k = 2 * pi / Lz, h = g.spacing(grid::Z);
    fft::Field phi(g), rhs(g);
    fill(g, phi, [&](double, double, double z) { return std::cos(k * z); });
    scalar::ScalarParameters p;
    p.kappa = kappa;
    const scalar::ScalarOperator op(g, DiffusivityGradient::exact);
    std::vector<double> halo;
    op.exchange(phi, halo);
    op.evaluate(p, phi, halo, uniform_velocity(g, {0.0, 0.0, W}), nullptr, nullptr, nullptr, 1.0, rhs);
    // −W ∂z cos(kz) + κ ∂z² cos(kz) in the discrete form: W k̃ sin(kz) − κ k̃₂ cos(kz).
    const double err = max_error(g, rhs, [&](double, double, double z) {
      return W * k_first(k, h) * std::sin(k * z) - kappa * k_second(k, h) * std::cos(k * z);
    });
    EXPECT_LT(err, 1e-12) << "nz = " << nz;
  }
}

namespace {

/// FLUSI's cosine initial condition cos(π x') + cos(4π x'), x' = x − xl/2, carried by u = U x̂ and
/// diffused for time T in steps of dt; returns max |φ − φ_semi-discrete|, the exact solution of
/// the finite-difference equations (each mode decays with −κ k̃₂ and travels at U k̃/k).
double time_error(double dt, double T) {
  const double L = 2.0, U = 1.0, kappa = 0.05;
  const grid::Grid g(grid::Box{{32, 4, 4}, {L, 1.0, 1.0}}, MPI_COMM_WORLD);
  scalar::PassiveScalarParameters p;
  p.scalars.resize(1);
  p.scalars[0].kappa = kappa;
  p.scalars[0].inicond = scalar::Inicond::cosine;
  scalar::PassiveScalars s(g, p, nullptr);
  auto u = uniform_velocity(g, {U, 0.0, 0.0});
  auto n = fft::make_vector_field(g);
  const int steps = static_cast<int>(std::lround(T / dt));
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    solver::PhysicalRhs rhs{u, n, 1.0, t, false};
    s.add_physical(rhs);
    t = (i + 1) * dt;
    s.after_step(u, t);
  }
  const double h = g.spacing(grid::X);
  return max_error(g, s.field(0), [&](double x, double, double) {
    double v = 0.0;
    for (double k : {pi, 4 * pi})
      v += std::exp(-kappa * k_second(k, h) * t) * std::cos(k * (x - 0.5 * L) - U * k_first(k, h) * t);
    return v;
  });
}

}  // namespace

TEST(PassiveScalar, AdamsBashforthIsSecondOrderInTime) {
  const double T = 0.2;
  const double e1 = time_error(0.004, T), e2 = time_error(0.002, T), e3 = time_error(0.001, T);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  if (root()) std::printf("AB2 (Euler start): max error %.3e %.3e %.3e for dt = 0.004 0.002 0.001, orders %.2f %.2f\n", e1, e2, e3,
              p1, p2);
  EXPECT_GT(p2, 1.9);
  EXPECT_LT(p2, 2.2);
}

// The state a checkpoint keeps (the term's values and its fields) continues the run bit for bit.
TEST(PassiveScalar, SavedStateContinuesExactly) {
  const grid::Grid g(grid::Box{{16, 8, 8}, {2.0, 1.0, 1.0}}, MPI_COMM_WORLD);
  scalar::PassiveScalarParameters p;
  p.scalars.resize(2);
  p.scalars[0].inicond = scalar::Inicond::cosine;
  p.scalars[1].inicond = scalar::Inicond::right_left_smooth2;
  auto u = uniform_velocity(g, {0.5, 0.3, -0.2});
  auto n = fft::make_vector_field(g);
  const auto advance = [&](scalar::PassiveScalars& s, int from, int to) {
    for (int i = from; i < to; ++i) {
      solver::PhysicalRhs rhs{u, n, 1.0, 0.01 * i, false};
      s.add_physical(rhs);
      solver::PhysicalRhs diagnostic{u, n, 1.0, 0.01 * i, true};  // the pressure output: changes nothing
      s.add_physical(diagnostic);
      s.after_step(u, 0.01 * (i + 1));
    }
  };
  scalar::PassiveScalars a(g, p, nullptr), b(g, p, nullptr);
  advance(a, 0, 5);
  b.restore_state(a.save_state());
  auto from = a.checkpoint_fields(), to = b.checkpoint_fields();
  ASSERT_EQ(from.size(), 4u);
  for (std::size_t k = 0; k < from.size(); ++k) to[k].second->copy_from(*from[k].second);
  advance(a, 5, 10);
  advance(b, 5, 10);
  for (int j = 0; j < 2; ++j) {
    double diff = 0.0;
    for (int zl = 0; zl < g.z_count(); ++zl)
      for (int y = 0; y < g.n(grid::Y); ++y)
        for (int x = 0; x < g.n(grid::X); ++x) {
          const std::size_t P = g.physical_index(zl, y, x);
          diff = std::max(diff, std::abs(a.field(j).real()[P] - b.field(j).real()[P]));
        }
    EXPECT_EQ(global_max(diff), 0.0) << "scalar " << j + 1;
  }
  EXPECT_THROW(b.restore_state({0.0, 0.0, 1.0}), std::invalid_argument);
}

// FLUSI's sanity test: a scalar above 1e4 ends the run with stop_on_fail, and otherwise freezes
// every scalar (no further update, no scalarJ.t rows) while the run goes on.
TEST(PassiveScalar, AScalarAbove1e4Fails) {
  const grid::Grid g(grid::Box{{8, 8, 8}, {1.0, 1.0, 1.0}}, MPI_COMM_WORLD);
  auto u = uniform_velocity(g, {1.0, 0.0, 0.0});
  auto n = fft::make_vector_field(g);
  for (bool stop : {true, false}) {
    scalar::PassiveScalarParameters p;
    p.scalars.resize(1);
    p.scalars[0].inicond = scalar::Inicond::cosine;
    p.stop_on_fail = stop;
    scalar::PassiveScalars s(g, p, nullptr);
    s.set_initial_condition();
    s.restore_state({0.0, 0.0, 1.0, 1.0});
    fft::Field& phi = *s.checkpoint_fields()[0].second;
    if (g.rank() == g.ranks() - 1) phi.real()[0] = 2e4;  // one point on one rank
    const double before = phi.real()[g.physical_index(0, 1, 1)];
    solver::PhysicalRhs rhs{u, n, 1.0, 0.0, false};
    if (stop) {
      EXPECT_THROW(s.add_physical(rhs), scalar::ScalarFailure);
      continue;
    }
    s.add_physical(rhs);
    s.after_step(u, 0.1);
    EXPECT_FALSE(s.active());
    EXPECT_EQ(phi.real()[g.physical_index(0, 1, 1)], before);  // not advanced
  }
}
