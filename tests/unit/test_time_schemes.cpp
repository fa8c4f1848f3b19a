// Every registered fluid time scheme (solver::fluid_schemes()), each test run for each: its
// order, its undo of a non-finite step, and the stages it shows the terms.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "solver/fluid_scheme.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

std::vector<std::string> scheme_keys() {
  std::vector<std::string> keys;
  for (const auto& e : solver::fluid_schemes()) keys.push_back(e.key);
  return keys;
}

class EveryScheme : public ::testing::TestWithParam<std::string> {};

/// The 3-D Taylor–Green vortex (ν = 0.02, 16³) at t = 0.5 after fixed steps dt.
void tgv_at(const grid::Grid& g, const std::string& scheme, double dt, fft::VectorField& out) {
  fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));
  solver::NavierStokes ns(g, t, {0.02, true, scheme});
  auto u = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u);
  ns.set_velocity(std::move(u));
  const long steps = std::lround(0.5 / dt);
  for (long k = 0; k < steps; ++k) ASSERT_EQ(ns.step(time::DtRule::fixed(dt)).status, solver::StepStatus::ok);
  ns.velocity_now(out);
}

/// Counts what the solver shows a term, to prove the stages' bookkeeping.
class StageCounter : public solver::Term {
 public:
  std::string name() const override { return "stage counter"; }
  void before_rhs(double t) override { times.push_back(t); }
  void add_physical(solver::PhysicalRhs& rhs) override { (rhs.diagnostic ? diagnostic : measured)++; }
  void after_step(fft::VectorField&, double) override { ++steps; }
  std::vector<double> times;
  int measured = 0, diagnostic = 0, steps = 0;
};

}  // namespace

TEST_P(EveryScheme, ConvergesAtItsOrderOnTheTaylorGreenVortex) {
  const auto& entry = solver::fluid_scheme(GetParam());
  grid::Grid g({{16, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  auto reference = fft::make_vector_field(g), u = fft::make_vector_field(g);
  // RK4 at dt = 0.1/16: its error (~2e-11) is 1/200 of the smallest one measured below.
  tgv_at(g, "RK4", 0.1 / 16, reference);
  const double dt0 = entry.order >= 4 ? 0.1 : 0.025;
  double previous = 0.0;
  for (int level = 0; level < 3; ++level) {
    tgv_at(g, entry.key, dt0 / (1 << level), u);
    const double e = solver::max_relative_difference(g, u, reference);
    if (level > 0) {
      const double order = std::log2(previous / e);
      EXPECT_NEAR(order, entry.order, 0.2) << entry.key << " between dt = " << dt0 / (1 << (level - 1)) << " and half";
    }
    previous = e;
  }
}

TEST_P(EveryScheme, UndoesANonFiniteStep) {
  // Velocities near the overflow limit make u × ω infinite: the step must report it and leave
  // û as it was at the step's start.
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {0.0, true, GetParam()});
  auto u = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u);
  for (auto& c : u)
    for (std::size_t p = 0; p < 2 * c.capacity(); ++p) c.real()[p] *= 1e160;
  ns.set_velocity(std::move(u));
  auto before = fft::make_vector_field(g), after = fft::make_vector_field(g);
  ns.velocity_now(before);
  const auto info = ns.step(time::DtRule::fixed(1e-170), 1e300);
  EXPECT_EQ(info.status, solver::StepStatus::non_finite);
  EXPECT_EQ(ns.step_count(), 0);
  ns.velocity_now(after);
  EXPECT_LT(solver::max_relative_difference(g, after, before), 1e-14);
}

TEST_P(EveryScheme, MeasuresOncePerStepAndEvaluatesItsStagesAtTheirTimes) {
  // A term's loads, unsteady corrections and a free body's loads are booked at the step's first
  // right-hand side only; the later stages are evaluated at their own times.
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {0.05, true, GetParam()});
  auto counter = std::make_unique<StageCounter>();
  StageCounter* seen = counter.get();
  ns.add_term(std::move(counter));
  auto u = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u);
  ns.set_velocity(std::move(u));
  const double dt = 0.01;
  for (int k = 0; k < 3; ++k) ns.step(time::DtRule::fixed(dt));
  const std::string key = GetParam();
  const std::vector<double> offsets = key == "RK4" ? std::vector<double>{0, 0.5, 0.5, 1}
                                      : key == "RK2" ? std::vector<double>{0, 1}
                                                     : std::vector<double>{0};
  const int stages = static_cast<int>(offsets.size());
  EXPECT_EQ(seen->measured, 3);
  EXPECT_EQ(seen->diagnostic, 3 * (stages - 1));
  EXPECT_EQ(seen->steps, 3);
  ASSERT_EQ(seen->times.size(), static_cast<std::size_t>(3 * stages));
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < stages; ++s) EXPECT_NEAR(seen->times[k * stages + s], (k + offsets[s]) * dt, 1e-15) << k << " " << s;
}

INSTANTIATE_TEST_SUITE_P(FluidSchemes, EveryScheme, ::testing::ValuesIn(scheme_keys()),
                         [](const auto& info) { return info.param; });

TEST(FluidSchemes, Rk4KeepsItsExplicitDiffusionStable) {
  // dt <= 0.5 dx²/ν (FLUSI's adjust_dt): here 0.5 (2π/8)²/1 = 0.308, below the fixed 1.0.
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {1.0, true, "RK4"});
  ns.set_velocity(fft::make_vector_field(g));
  const auto info = ns.step(time::DtRule::fixed(1.0));
  const double dx = tau / 8;
  EXPECT_DOUBLE_EQ(info.dt, 0.5 * dx * dx);
  solver::NavierStokes ab2(g, t, {1.0, true, "AB2"});  // implicit diffusion: no such limit
  ab2.set_velocity(fft::make_vector_field(g));
  EXPECT_DOUBLE_EQ(ab2.step(time::DtRule::fixed(1.0)).dt, 1.0);
}

TEST(FluidSchemes, AnUnknownNameIsRefusedWithTheListOfNames) {
  try {
    solver::fluid_scheme("RK3");
    FAIL() << "RK3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("AB2, AB2_ETD, RK2, RK4"), std::string::npos) << e.what();
  }
}
