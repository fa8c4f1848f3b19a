// Cycle averages: exact means of known signals on uneven rows, the paper's normalizations, and
// the errors a bad .t file gets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "post/cycle_average.hpp"
#include "post/ensemble.hpp"

using namespace wingbeat::post;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(CycleAverage, MeansOfALinearSignalOnUnevenRowsAreExact) {
  // f = 3 + 2t on rows at uneven times that do not fall on the beat boundaries: the trapezoidal
  // rule with interpolated ends is exact for linear data, the mean over [k, k+1] is 4 + 2k.
  TimeSeries s{{"time", "f", "g"}, {}, ""};
  for (double t = 0.0; t < 2.95; t += 0.037 + 0.02 * std::sin(7 * t)) s.rows.push_back({t, 3 + 2 * t, -1.0});
  const auto c = cycle_means(s, 1.0);
  ASSERT_EQ(c.size(), 2u);  // [0,1], [1,2]; [2,3] is not complete if the last row is before 3
  for (const auto& m : c) {
    EXPECT_NEAR(m.means[0], 4.0 + 2.0 * (m.cycle - 1), 1e-12);
    EXPECT_NEAR(m.means[1], -1.0, 1e-14);
  }
}

TEST(CycleAverage, SinusoidAveragesToItsMeanAndPeriodAndOffsetAreHonoured) {
  TimeSeries s{{"time", "f"}, {}, ""};
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double t = 4.0 * i / n;
    s.rows.push_back({t, 0.5 + std::cos(2 * std::numbers::pi * t / 2.0)});
  }
  const auto c = cycle_means(s, 2.0, 0.0);
  ASSERT_EQ(c.size(), 2u);
  for (const auto& m : c) EXPECT_NEAR(m.means[0], 0.5, 1e-12);
  const auto shifted = cycle_means(s, 2.0, 0.5);
  ASSERT_EQ(shifted.size(), 1u);
  EXPECT_DOUBLE_EQ(shifted[0].t_begin, 0.5);
  EXPECT_NEAR(shifted[0].means[0], 0.5, 1e-6);  // second-order error of the trapezoidal rule
  EXPECT_THROW(cycle_means(s, 10.0), std::invalid_argument);
  EXPECT_THROW(cycle_means(s, 0.0), std::invalid_argument);
}

TEST(CycleAverage, NormalizationsOfTheModelBumblebee) {
  const Bumblebee bee;
  EXPECT_NEAR(bee.weight(), 1.998, 1e-3);  // MODEL.md §4: mg = 2.00 in rho R^4 f^2
  // 1.225 * 0.0132^5 * 152^3 / 175e-6
  EXPECT_NEAR(bee.watts_per_kg(), 1.225 * std::pow(0.0132, 5) * std::pow(152.0, 3) / 175e-6, 1e-12);
}

TEST(CycleAverage, ReadsFlusiFilesAndNamesTheLineOfABadOne) {
  const auto good = write_file("good.t", "%  time  Fx\n 0.0 1.0\n 0.5 2.0E+00\n 1.0 3.0\n");
  const auto s = read_time_series(good);
  EXPECT_EQ(s.columns, (std::vector<std::string>{"time", "Fx"}));
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(cycle_means(s, 1.0)[0].means[0], 2.0);
  const auto ragged = write_file("ragged.t", "% time Fx\n0 1\n1 2 3\n");
  try {
    read_time_series(ragged);
    FAIL() << "no error for a ragged row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.t:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_time_series(write_file("word.t", "% t f\n0 x\n")), std::runtime_error);
  EXPECT_THROW(read_time_series(write_file("back.t", "% t f\n1 0\n0.5 0\n")), std::runtime_error);
  // FLUSI's judge compares row by row: a resumed FLUSI run's file repeats times, and is read.
  EXPECT_EQ(read_time_series(write_file("resumed.t", "% t f\n0 0\n1 0\n0.5 1\n"), true).rows.size(), 3u);
  EXPECT_THROW(read_time_series(testing::TempDir() + "missing.t"), std::runtime_error);
}

TEST(CycleMeans, HugeOrNonFiniteTimesAreClearErrorsNotLoops) {
  // Found by fuzz_time_series (tests/fuzz/regressions/time_series): a time of 1e39 made the beat
  // counter overflow, one of 4e33 allocated a beat per period until memory ran out.
  TimeSeries s;
  s.columns = {"time", "a"};
  s.rows = {{0.0, 1.0}, {4e33, 2.0}};
  EXPECT_THROW(cycle_means(s, 1.0), std::invalid_argument);
  s.rows = {{1e39, 1.0}, {2e39, 2.0}};
  EXPECT_THROW(cycle_means(s, 1.0), std::invalid_argument);
  s.rows = {{0.0, 1.0}, {1.0, 3.0}, {2.0, 1.0}};
  const auto m = cycle_means(s, 1.0);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_DOUBLE_EQ(m[0].means[0], 2.0);
  const std::string path = ::testing::TempDir() + "wingbeat_nan.t";
  {
    std::ofstream out(path);
    out << "% time a\n0 1\nnan 2\n";
  }
  EXPECT_THROW(read_time_series(path), std::runtime_error);
}

TEST(Ensemble, BoxStatisticsAsNumpyAndThePaperDrawThem) {
  // numpy: percentile(v, [25, 50, 75]) = 3.25, 5.5, 7.75; mean 14.5; std(ddof=1) 30.15239072887367.
  const BoxStatistics s = box_statistics({9, 1, 100, 3, 2, 8, 4, 7, 6, 5});
  EXPECT_EQ(s.n, 10u);
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.mean, 14.5);
  EXPECT_NEAR(s.std, 30.152390728873666, 1e-12);
  EXPECT_NEAR(s.cv, 30.152390728873666 / 14.5, 1e-12);
  // Whiskers at the extreme samples within 1.5 IQR of the quartiles ([−3.5, 14.5]); 100 beyond.
  EXPECT_DOUBLE_EQ(s.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 9.0);
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0], 100.0);
  // Three samples, one negative: quartiles between order statistics.
  const BoxStatistics t = box_statistics({0.5, -0.25, 2.0});
  EXPECT_DOUBLE_EQ(t.q1, 0.125);
  EXPECT_DOUBLE_EQ(t.q3, 1.25);
  EXPECT_NEAR(t.std, 1.14564392373896, 1e-13);
  EXPECT_TRUE(t.outliers.empty());
  const BoxStatistics one = box_statistics({4.0});
  EXPECT_EQ(one.std, 0.0);
  EXPECT_EQ(one.whisker_low, 4.0);
  EXPECT_EQ(one.whisker_high, 4.0);
  EXPECT_THROW(box_statistics({}), std::invalid_argument);
  EXPECT_THROW(box_statistics({1.0, std::nan("")}), std::invalid_argument);
}

TEST(Ensemble, NormalizedLoadsAddTheUnsteadyCorrectionsAndUseTheBeesUnits) {
  const Bumblebee bee;
  std::vector<double> m(14, 0.0);
  m[2] = 0.75 * bee.weight(), m[5] = 0.25 * bee.weight();  // Fz + Fz_unst = mg
  m[6] = 2 * bee.weight();                                  // Mx = 2 mgR
  m[12] = 1.0;                                              // P_aero = 1 ρR⁵f³
  const auto q = normalized_loads(m, bee);
  EXPECT_DOUBLE_EQ(q[2], 1.0);
  EXPECT_DOUBLE_EQ(q[3], 2.0);
  EXPECT_DOUBLE_EQ(q[6], bee.watts_per_kg());
  EXPECT_THROW(normalized_loads(std::vector<double>(13, 0.0), bee), std::invalid_argument);
}

TEST(Ensemble, ColumnAtInterpolatesLinearlyAndRefusesTimesOutside) {
  TimeSeries s;
  s.columns = {"time", "a"};
  s.rows = {{0.0, 1.0}, {0.5, 2.0}, {2.0, 5.0}};
  const auto v = column_at(s, 1, {0.0, 0.25, 0.5, 1.25, 2.0});
  ASSERT_EQ(v.size(), 5u);
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_DOUBLE_EQ(v[1], 1.5);
  EXPECT_DOUBLE_EQ(v[2], 2.0);
  EXPECT_DOUBLE_EQ(v[3], 3.5);
  EXPECT_DOUBLE_EQ(v[4], 5.0);
  EXPECT_THROW(column_at(s, 1, {2.1}), std::invalid_argument);
  EXPECT_THROW(column_at(s, 2, {1.0}), std::invalid_argument);
}

TEST(Ensemble, UnwrappedDegreesRemoveTheJumpsAtPlusMinus180) {
  TimeSeries s;
  s.columns = {"time", "yaw"};
  for (int k = 0; k <= 40; ++k) {  // 170 + 5 t, wrapped into (-180, 180], twice around
    double yaw = 170.0 + 20.0 * k;
    yaw -= 360.0 * std::round(yaw / 360.0);
    s.rows.push_back({0.1 * k, yaw});
  }
  const auto u = unwrapped_degrees(s, 1);
  for (int k = 0; k <= 40; ++k) EXPECT_NEAR(u[static_cast<std::size_t>(k)], 170.0 + 20.0 * k, 1e-12) << k;
  const MeanStd m = mean_std({1.0, 2.0, 3.0, 6.0});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.std, std::sqrt(14.0 / 3.0), 1e-15);
  EXPECT_EQ(mean_std({4.0}).std, 0.0);
  EXPECT_THROW(mean_std({}), std::invalid_argument);
}
