// The pruned dealiased transforms: exact inside the 2/3 box, zero outside, bit-for-bit equal
// to the unpruned path and to one rank, and a solver whose steps are bit-identical with them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "fft/pruned_transform.hpp"
#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "operators/differential.hpp"
#include "operators/spectral_loop.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

/// A value in [-1, 1) for every global point: all modes of the spectrum are populated.
double noise(int x, int y, int z) {
  std::uint64_t h = (static_cast<std::uint64_t>(x) * 73856093u) ^ (static_cast<std::uint64_t>(y) * 19349663u) ^
                    (static_cast<std::uint64_t>(z) * 83492791u);
  h ^= h >> 33, h *= 0xff51afd7ed558ccdULL, h ^= h >> 33;
  return static_cast<double>(h % 2000003) / 1000001.5 - 1.0;
}

void fill_noise(const grid::Grid& g, fft::Field& f) {
  f.fill_zero();
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x) f.real()[g.physical_index(z, y, x)] = noise(x, y, g.z_begin() + z);
}

struct Mode {
  int y, z, i;
};
Mode mode_of(const grid::Grid& g, int a, int b, int i) {
  const bool t = g.order() == grid::SpectralOrder::transposed;
  return t ? Mode{g.s0_begin() + a, b, i} : Mode{b, g.s0_begin() + a, i};
}
/// Index of a global mode in the spectral array of a one-rank grid.
std::size_t whole_index(const grid::Grid& whole, const Mode& m) {
  const int nk = whole.nkx();
  return whole.order() == grid::SpectralOrder::transposed
             ? (static_cast<std::size_t>(m.y) * whole.n(grid::Z) + m.z) * nk + m.i
             : (static_cast<std::size_t>(m.z) * whole.n(grid::Y) + m.y) * nk + m.i;
}
bool in_box(const grid::Grid& g, const fft::SpectralBox& box, const Mode& m) {
  return m.i < box.kx_count && std::abs(grid::Grid::mode_number(m.y, g.n(grid::Y))) <= box.my_max &&
         std::abs(grid::Grid::mode_number(m.z, g.n(grid::Z))) <= box.mz_max;
}
/// Bit for bit, except that +0 and −0 count as the same (the update writes (û + Δ)·0 into the
/// modes the 2/3 rule discards, whose sign follows Δ, which pruning does not compute).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0.0 && b == 0.0); }
bool same_bits(fft::Complex a, fft::Complex b) { return same_bits(a.real(), b.real()) && same_bits(a.imag(), b.imag()); }

template <class F>
void for_each_mode(const grid::Grid& g, F&& f) {
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b)
      for (int i = 0; i < g.nkx(); ++i) f(g.spectral_index(a, b, i), mode_of(g, a, b, i));
}

int all_ranks_sum(int v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return v;
}

const grid::Box kBox{{24, 20, 18}, {tau, 3.0, 2.0}};

}  // namespace

class PrunedTransformTest : public ::testing::TestWithParam<grid::SpectralOrder> {};

TEST_P(PrunedTransformTest, BoxOfTheTwoThirdsRuleHoldsEveryKeptModeAndLittleMore) {
  grid::Grid g(kBox, MPI_COMM_WORLD, GetParam());
  ops::DealiasMask mask(g);
  const fft::SpectralBox box = *mask.box();
  // t = (2/3)(n/2 − 1): 7.33 (x), 6 (y), 5.33 (z); kept |m| < t.
  EXPECT_EQ(box.kx_count, 8);
  EXPECT_EQ(box.my_max, 5);
  EXPECT_EQ(box.mz_max, 5);
  int outside = 0;
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b)
      for (int i = 0; i < g.nkx(); ++i)
        if (ops::DealiasMask::keeps(mask.q(0, a) + mask.q(1, b) + mask.q(2, i)) && !in_box(g, box, mode_of(g, a, b, i)))
          ++outside;
  EXPECT_EQ(all_ranks_sum(outside), 0);
  EXPECT_FALSE(ops::dealias_box(g, false).has_value());
}

TEST_P(PrunedTransformTest, ForwardEqualsTheFullTransformInsideTheBoxAndIsZeroOutside) {
  grid::Grid g(kBox, MPI_COMM_WORLD, GetParam());
  const fft::SpectralBox box = *ops::dealias_box(g);
  fft::Transform t(g, fft::Planner::estimate, "", box);
  if (!t.pruned()) {
    // Natural order on several ranks: the truncated transforms are the full ones.
    ASSERT_TRUE(g.order() == grid::SpectralOrder::natural && g.ranks() > 1);
    GTEST_SKIP() << "natural order on several ranks falls back to the full transform";
  }
  fft::Field full(g), pruned(g);
  fill_noise(g, full);
  pruned.copy_from(full);
  t.forward(full);
  t.forward_truncated(pruned);
  double worst = 0.0;
  int nonzero_outside = 0;
  for_each_mode(g, [&](std::size_t j, const Mode& m) {
    if (in_box(g, box, m))
      worst = std::max(worst, std::abs(pruned.spectral()[j] - full.spectral()[j]));
    else if (pruned.spectral()[j] != fft::Complex{0.0, 0.0})
      ++nonzero_outside;
  });
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_LT(worst, 1e-15);  // values are O(1/sqrt(N)) ~ 0.01
  EXPECT_EQ(all_ranks_sum(nonzero_outside), 0);
}

TEST_P(PrunedTransformTest, BackwardOfATruncatedSpectrumEqualsTheFullTransform) {
  grid::Grid g(kBox, MPI_COMM_WORLD, GetParam());
  const fft::SpectralBox box = *ops::dealias_box(g);
  fft::Transform t(g, fft::Planner::estimate, "", box);
  if (!t.pruned()) GTEST_SKIP() << "natural order on several ranks falls back to the full transform";
  fft::Field full(g), pruned(g);
  fill_noise(g, full);
  t.forward_truncated(full);  // a real field's spectrum, zero outside the box
  pruned.copy_from(full);
  // Garbage outside the box must be ignored by the pruned backward transform.
  for_each_mode(g, [&](std::size_t j, const Mode& m) {
    if (!in_box(g, box, m)) pruned.spectral()[j] = {1e3, -1e3};
  });
  t.backward(full);
  t.backward_truncated(pruned);
  double worst = 0.0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x) {
        const std::size_t p = g.physical_index(z, y, x);
        worst = std::max(worst, std::abs(pruned.real()[p] - full.real()[p]));
      }
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_LT(worst, 1e-13);
}

TEST_P(PrunedTransformTest, PrunedAndUnprunedAreBitIdenticalInsideTheBox) {
  grid::Grid g(kBox, MPI_COMM_WORLD, GetParam());
  if (g.order() == grid::SpectralOrder::natural && g.ranks() > 1) GTEST_SKIP() << "no pruned path here";
  const fft::SpectralBox box = *ops::dealias_box(g);
  fft::PrunedTransform pruned_t(g, box, 64 /* FFTW_ESTIMATE */, true), unpruned_t(g, box, 64, false);
  fft::Field a(g), b(g);
  fill_noise(g, a);
  b.copy_from(a);
  pruned_t.forward(a);
  unpruned_t.forward(b);
  int differ = 0, modes = 0;
  for_each_mode(g, [&](std::size_t j, const Mode& m) {
    if (!in_box(g, box, m)) return;
    ++modes;
    if (!same_bits(a.spectral()[j], b.spectral()[j])) ++differ;
  });
  EXPECT_GT(all_ranks_sum(modes), 0);
  EXPECT_EQ(all_ranks_sum(differ), 0);
  // Backward of the (truncated) spectrum: every physical value bit for bit.
  b.copy_from(a);
  pruned_t.backward(a);
  unpruned_t.backward(b);
  differ = 0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x) {
        const std::size_t p = g.physical_index(z, y, x);
        if (!same_bits(a.real()[p], b.real()[p])) ++differ;
      }
  EXPECT_EQ(all_ranks_sum(differ), 0);
}

INSTANTIATE_TEST_SUITE_P(Orders, PrunedTransformTest,
                         ::testing::Values(grid::SpectralOrder::transposed, grid::SpectralOrder::natural));

TEST(PrunedTransform, OneRankAndAllRanksAreBitIdentical) {
  // Each rank also transforms the whole box alone (automatic order: natural on one rank).
  grid::Grid g(kBox, MPI_COMM_WORLD), whole(kBox, MPI_COMM_SELF);
  const fft::SpectralBox box = *ops::dealias_box(g);
  ASSERT_EQ(box, *ops::dealias_box(whole));
  fft::Transform t(g, fft::Planner::estimate, "", box), t_whole(whole, fft::Planner::estimate, "", box);
  fft::Field f(g), w(whole);
  fill_noise(g, f);
  fill_noise(whole, w);
  t.forward_truncated(f);
  t_whole.forward_truncated(w);
  int differ = 0;
  for_each_mode(g, [&](std::size_t j, const Mode& m) {
    if (!same_bits(f.spectral()[j], w.spectral()[whole_index(whole, m)])) ++differ;
  });
  EXPECT_EQ(all_ranks_sum(differ), 0);
  t.backward_truncated(f);
  t_whole.backward_truncated(w);
  differ = 0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x)
        if (!same_bits(f.real()[g.physical_index(z, y, x)], w.real()[whole.physical_index(g.z_begin() + z, y, x)]))
          ++differ;
  EXPECT_EQ(all_ranks_sum(differ), 0);
}

TEST(PrunedTransform, RejectsABoxOutsideTheSpectrum) {
  grid::Grid g(kBox, MPI_COMM_WORLD, grid::SpectralOrder::transposed);
  EXPECT_THROW(fft::PrunedTransform(g, {g.nkx() + 1, 2, 2}, 64), std::invalid_argument);
  EXPECT_THROW(fft::PrunedTransform(g, {0, 2, 2}, 64), std::invalid_argument);
}

namespace {
/// û after `steps` steps of 3-D Taylor–Green at Re 1600 on grid g with the given transform.
fft::VectorField evolve(const grid::Grid& g, const fft::Transform& t, int steps) {
  solver::NavierStokes ns(g, t, {1.0 / 1600, true});
  auto u0 = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u0);
  ns.set_velocity(std::move(u0));
  const auto rule = time::DtRule::fixed(0.02);
  for (int s = 0; s < steps; ++s) ns.step(rule);
  auto uhat = fft::make_vector_field(g);
  for (int c = 0; c < 3; ++c) uhat[c].copy_from(ns.velocity_hat()[c]);
  return uhat;
}
}  // namespace

TEST(PrunedTransform, SolverStepsAreBitIdenticalPrunedUnprunedAndOnOneRank) {
  const grid::Box box{{32, 32, 32}, {tau, tau, tau}};
  grid::Grid g(box, MPI_COMM_WORLD), whole(box, MPI_COMM_SELF);
  const auto dealias = ops::dealias_box(g);
  const fft::Transform pruned(g, fft::Planner::estimate, "", dealias, true),
      unpruned(g, fft::Planner::estimate, "", dealias, false), alone(whole, fft::Planner::estimate, "", dealias);
  const auto a = evolve(g, pruned, 12), b = evolve(g, unpruned, 12), w = evolve(whole, alone, 12);
  int differ_unpruned = 0, differ_alone = 0, nonzero = 0;
  for (int c = 0; c < 3; ++c)
    for_each_mode(g, [&](std::size_t j, const Mode& m) {
      if (std::abs(a[c].spectral()[j]) > 1e-12) ++nonzero;
      if (!same_bits(a[c].spectral()[j], b[c].spectral()[j])) ++differ_unpruned;
      if (!same_bits(a[c].spectral()[j], w[c].spectral()[whole_index(whole, m)])) ++differ_alone;
    });
  EXPECT_GT(all_ranks_sum(nonzero), 100);  // the cascade has filled many modes
  EXPECT_EQ(all_ranks_sum(differ_unpruned), 0);
  EXPECT_EQ(all_ranks_sum(differ_alone), 0);
}

TEST(PrunedTransform, SolverRejectsATruncationThatIsNotItsDealiasing) {
  grid::Grid g({{16, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  const fft::Transform t(g, fft::Planner::estimate, "", fft::SpectralBox{4, 3, 3});
  EXPECT_THROW(solver::NavierStokes(g, t, {0.1, true}), std::invalid_argument);
  const fft::Transform t2(g, fft::Planner::estimate, "", ops::dealias_box(g));
  EXPECT_THROW(solver::NavierStokes(g, t2, {0.1, false}), std::invalid_argument);
}

namespace {
/// A Taylor–Green solver on g after `steps` steps (dt 0.02, Re 1600).
std::unique_ptr<solver::NavierStokes> evolved_solver(const grid::Grid& g, const fft::Transform& t, int steps) {
  auto ns = std::make_unique<solver::NavierStokes>(g, t, solver::FluidParameters{1.0 / 1600, true});
  auto u0 = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u0);
  ns->set_velocity(std::move(u0));
  for (int s = 0; s < steps; ++s) ns->step(time::DtRule::fixed(0.02));
  return ns;
}
int modes_differing(const grid::Grid& g, const fft::VectorField& a, const fft::VectorField& b) {
  int differ = 0;
  for (int c = 0; c < 3; ++c)
    for_each_mode(g, [&](std::size_t j, const Mode&) { differ += !same_bits(a[c].spectral()[j], b[c].spectral()[j]); });
  return all_ranks_sum(differ);
}
}  // namespace

TEST(PrunedTransform, SolverHistoryIsStoredOnTheBoxRowsAndRestartsBitForBit) {
  grid::Grid g({{32, 32, 32}, {tau, tau, tau}}, MPI_COMM_WORLD);
  const auto dealias = ops::dealias_box(g);
  const fft::Transform t(g, fft::Planner::estimate, "", dealias);
  auto a = evolved_solver(g, t, 5);
  // A second solver continued from what a checkpoint holds: û, the history as full fields, the clock.
  solver::NavierStokes b(g, t, {1.0 / 1600, true});
  fft::Field h(g);
  int inside = 0, outside = 0;
  for (int c = 0; c < 3; ++c) {
    b.velocity_hat()[c].copy_from(a->velocity_hat()[c]);
    a->rhs_history(c, h);
    for_each_mode(g, [&](std::size_t j, const Mode& m) {
      if (h.spectral()[j] == fft::Complex{0.0, 0.0}) return;
      ++(in_box(g, *dealias, m) ? inside : outside);
    });
    b.set_rhs_history(c, h);
  }
  b.restore(a->clock());
  EXPECT_GT(all_ranks_sum(inside), 1000);
  EXPECT_EQ(all_ranks_sum(outside), 0);  // nothing is kept beyond the box
  for (int s = 0; s < 4; ++s) a->step(time::DtRule::fixed(0.02)), b.step(time::DtRule::fixed(0.02));
  EXPECT_EQ(modes_differing(g, a->velocity_hat(), b.velocity_hat()), 0);
}

TEST(PrunedTransform, VorticityMagnitudeIsTheNormOfTheCurlAndLeavesTheStepsAlone) {
  grid::Grid g({{32, 32, 32}, {tau, tau, tau}}, MPI_COMM_WORLD);
  const fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));
  auto a = evolved_solver(g, t, 6), b = evolved_solver(g, t, 6);
  a->prepare_rhs(), b->prepare_rhs();
  fft::Field magnitude(g), w(g), sum(g);
  a->vorticity_magnitude(magnitude);
  sum.fill_zero();
  for (int c = 0; c < 3; ++c) {  // the plain way: each component by the full FFTW-MPI transform
    ops::curl_component(g, a->velocity_hat(), c, w);
    t.backward(w);
    for (std::size_t p = 0; p < 2 * w.capacity(); ++p) sum.real()[p] += w.real()[p] * w.real()[p];
  }
  double worst = 0.0, largest = 0.0;
  ops::for_each_point(g, [&](std::size_t p, int, int, int) {
#pragma omp critical
    worst = std::max(worst, std::abs(magnitude.real()[p] - std::sqrt(sum.real()[p]))),
    largest = std::max(largest, magnitude.real()[p]);
  });
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_GT(largest, 0.5);
  EXPECT_LT(worst, 1e-13 * largest);
  // The buffer it borrowed holds u(t) again, bit for bit, and the prepared right-hand side is
  // untouched: the next steps are those of the solver that wrote no snapshot.
  int differ = 0;
  for (int c = 0; c < 3; ++c)
    ops::for_each_point(g, [&](std::size_t p, int, int, int) {
      if (!same_bits(a->velocity_physical()[c].real()[p], b->velocity_physical()[c].real()[p])) {
#pragma omp atomic
        ++differ;
      }
    });
  EXPECT_EQ(all_ranks_sum(differ), 0);
  for (int s = 0; s < 3; ++s) a->step(time::DtRule::fixed(0.02)), b->step(time::DtRule::fixed(0.02));
  EXPECT_EQ(modes_differing(g, a->velocity_hat(), b->velocity_hat()), 0);
}

TEST(PrunedTransform, TheLentWorkBufferGivesTheSameFieldsAndIsRefilledBitForBit) {
  // The outputs borrow the solver's physical-velocity buffer: |ω| and the pressure computed in
  // it are those computed in a field of their own, and the loan's end leaves the solver as one
  // that lent nothing (its prepared right-hand side included: the next steps match).
  grid::Grid g({{32, 32, 32}, {tau, tau, tau}}, MPI_COMM_WORLD);
  const fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));
  auto a = evolved_solver(g, t, 6), b = evolved_solver(g, t, 6);
  a->prepare_rhs(), b->prepare_rhs();
  fft::Field own_magnitude(g), own_pressure(g), lent_magnitude(g), lent_pressure(g);
  b->vorticity_magnitude(own_magnitude);
  b->pressure(own_pressure);
  auto differing = [&](const fft::Field& x, const fft::Field& y) {
    int differ = 0;
    ops::for_each_point(g, [&](std::size_t p, int, int, int) {
      if (!same_bits(x.real()[p], y.real()[p])) {
#pragma omp atomic
        ++differ;
      }
    });
    return all_ranks_sum(differ);
  };
  {
    solver::NavierStokes::WorkLoan loan(*a);
    EXPECT_THROW({ solver::NavierStokes::WorkLoan second(*a); }, std::logic_error);  // one at a time
    EXPECT_THROW(a->step(time::DtRule::fixed(0.02)), std::logic_error);
    loan.field().fill_zero();  // what an output leaves there: not u_x
    a->vorticity_magnitude(loan.field());
    lent_magnitude.copy_from(loan.field());
    a->pressure(loan.field());
    lent_pressure.copy_from(loan.field());
  }
  double largest = 0.0;
  ops::for_each_point(g, [&](std::size_t p, int, int, int) {
#pragma omp critical
    largest = std::max(largest, std::abs(own_pressure.real()[p]));
  });
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_GT(largest, 0.01);  // a pressure field, not zeros
  EXPECT_EQ(differing(lent_magnitude, own_magnitude), 0);
  EXPECT_EQ(differing(lent_pressure, own_pressure), 0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(differing(a->velocity_physical()[c], b->velocity_physical()[c]), 0) << c;
  for (int s = 0; s < 3; ++s) a->step(time::DtRule::fixed(0.02)), b->step(time::DtRule::fixed(0.02));
  EXPECT_EQ(modes_differing(g, a->velocity_hat(), b->velocity_hat()), 0);
}
