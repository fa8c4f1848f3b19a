#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "time/ab2.hpp"
#include "time/dt_rule.hpp"

using namespace wingbeat::time;

TEST(Ab2, ConstantStepGivesTheClassicalWeights) {
  const auto w = ab2_weights(0.1, 0.1);
  EXPECT_DOUBLE_EQ(w.current, 0.15);
  EXPECT_DOUBLE_EQ(w.previous, -0.05);
}

TEST(Ab2, VariableStepWeightsIntegrateLinearFunctionsExactly) {
  // For f(t) = a + b t the step ∫_{t1}^{t1+h1} f dt must be b10 f(t1) + b11 f(t0) exactly.
  const double h0 = 0.3, h1 = 0.17, t1 = 2.0, t0 = t1 - h0, a = 0.7, b = -1.9;
  const auto w = ab2_weights(h1, h0);
  const double exact = a * h1 + 0.5 * b * ((t1 + h1) * (t1 + h1) - t1 * t1);
  EXPECT_NEAR(w.current * (a + b * t1) + w.previous * (a + b * t0), exact, 1e-15);
  EXPECT_DOUBLE_EQ(w.current, h1 / h0 * (0.5 * h1 + h0));
  EXPECT_DOUBLE_EQ(w.previous, -h1 * h1 / (2 * h0));
}

TEST(Ab2, FirstStepIsEulerAndBadStepsAreRejected) {
  Ab2Clock clock;
  EXPECT_DOUBLE_EQ(clock.weights(0.2).current, 0.2);
  EXPECT_DOUBLE_EQ(clock.weights(0.2).previous, 0.0);
  clock.advance(0.2);
  EXPECT_DOUBLE_EQ(clock.time(), 0.2);
  EXPECT_EQ(clock.step(), 1);
  EXPECT_DOUBLE_EQ(clock.weights(0.2).current, 0.3);
  EXPECT_THROW(ab2_weights(0.0, 0.1), std::invalid_argument);
}

namespace {
// y' = −y + cos t with varying steps; returns |y(T) − exact|.
double ab2_error(double h) {
  auto rhs = [](double t, double y) { return -y + std::cos(t); };
  auto exact = [](double t) { return 0.5 * (std::cos(t) + std::sin(t)) + 0.5 * std::exp(-t); };
  std::array<double, 1> y{1.0}, f_prev{0.0};
  Ab2Clock clock;
  const double T = 2.0;
  int k = 0;
  while (clock.time() < T - 1e-12) {
    const double dt = std::min(h * (k++ % 2 ? 1.3 : 0.7), T - clock.time());  // alternate steps
    std::array<double, 1> f{rhs(clock.time(), y[0])};
    ab2_update(y, f, f_prev, clock.weights(dt));
    f_prev = f;
    clock.advance(dt);
  }
  return std::abs(y[0] - exact(T));
}
}  // namespace

TEST(Ab2, VariableStepSchemeIsSecondOrder) {
  const double e1 = ab2_error(0.02), e2 = ab2_error(0.01);
  const double order = std::log2(e1 / e2);
  EXPECT_NEAR(order, 2.0, 0.15) << "errors " << e1 << " " << e2;
}

TEST(DtRule, RoundsLikeFortranEs71AndAppliesCaps) {
  EXPECT_DOUBLE_EQ(round_es71(1.246e-2), 1.2e-2);
  EXPECT_DOUBLE_EQ(round_es71(9.96e-3), 1.0e-2);
  auto rule = DtRule::cfl(0.5, 0.05);
  EXPECT_DOUBLE_EQ(rule.choose(1.0, 0.0491), 0.025);  // 0.02455 -> 2.5e-2
  EXPECT_DOUBLE_EQ(rule.choose(1e-12, 0.1), 1e-3);      // fluid at rest
  EXPECT_DOUBLE_EQ(rule.choose(0.1, 0.1), 0.05);        // dt_max
  rule.add_cap("CFL_eta*C_eta", 0.004);
  EXPECT_DOUBLE_EQ(rule.choose(1.0, 0.1), 0.004);
  EXPECT_DOUBLE_EQ(DtRule::fixed(0.01).choose(100.0, 0.1), 0.01);
  EXPECT_THROW(DtRule::cfl(1.5), std::invalid_argument);
  EXPECT_THROW(DtRule::fixed(-1.0), std::invalid_argument);
}

TEST(DtRule, LandsOnOutputTimesAndEndsAtTmax) {
  auto rule = DtRule::cfl(0.1);
  rule.end_at(0.25);
  EXPECT_DOUBLE_EQ(rule.land(0.2, 0.1), 0.05);  // never past Tmax, intelligent or not
  EXPECT_DOUBLE_EQ(rule.land(0.1, 0.01), 0.01);
  rule.land_on(0.25, 0.0);  // tsave
  rule.land_on(0.01);       // tintegral
  // FLUSI's insects_flow_BB_tethered_AB2 steps (its dt.t): 9.9e-3 from t = 1e-3 lands on 0.01,
  EXPECT_NEAR(rule.land(0.001, 0.0099), 0.009, 1e-15);
  // 1.4e-3 from 0.0197 on 0.02, and no step is longer than 0.98 tintegral.
  EXPECT_NEAR(rule.land(0.0197, 0.0014), 0.0003, 1e-15);
  EXPECT_DOUBLE_EQ(rule.land(0.0, 0.5), 0.98 * 0.01);
  // A target within 1e-6 counts as reached: no step of round-off size.
  EXPECT_DOUBLE_EQ(rule.land(0.02 - 1e-9, 0.001), 0.001);
  // A fixed dt only ends at Tmax.
  auto fixed = DtRule::fixed(0.007);
  fixed.end_at(1.0);
  fixed.land_on(0.01);
  EXPECT_DOUBLE_EQ(fixed.land(0.005, 0.007), 0.007);
  EXPECT_DOUBLE_EQ(fixed.land(0.996, 0.007), 1.0 - 0.996);
}
