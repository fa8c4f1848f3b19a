// Derived fields on analytic velocity fields (Taylor–Green: ω and Q in closed form), field
// statistics, and FLUSI's key values and comparison rules.
#include <gtest/gtest.h>

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "fft/transform.hpp"
#include "post/derived_fields.hpp"
#include "post/flusi_checks.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

constexpr double pi = std::numbers::pi;

// Taylor–Green: u = (sin x cos y cos z, −cos x sin y cos z, 0).
double tg_u(double x, double y, double z) { return std::sin(x) * std::cos(y) * std::cos(z); }
double tg_v(double x, double y, double z) { return -std::cos(x) * std::sin(y) * std::cos(z); }
// ω = ∇ × u and Q = −½ ∂_i u_j ∂_j u_i = cos²z (sin²x sin²y − cos²x cos²y), worked by hand.
double tg_wx(double x, double y, double z) { return -std::cos(x) * std::sin(y) * std::sin(z); }
double tg_wy(double x, double y, double z) { return -std::sin(x) * std::cos(y) * std::sin(z); }
double tg_wz(double x, double y, double z) { return 2 * std::sin(x) * std::sin(y) * std::cos(z); }
double tg_q(double x, double y, double z) {
  const double s = std::sin(x) * std::sin(y), c = std::cos(x) * std::cos(y);
  return std::cos(z) * std::cos(z) * (s * s - c * c);
}

struct TaylorGreen {
  grid::Grid g;
  fft::Transform t;
  fft::VectorField uhat;
  explicit TaylorGreen(int n) : g(grid::Box{{n, n, n}, {tau, tau, tau}}, MPI_COMM_WORLD), t(g), uhat(fft::make_vector_field(g)) {
    test_fields::fill(g, uhat[0], tg_u);
    test_fields::fill(g, uhat[1], tg_v);
    t.forward(uhat);
  }
};

double value_at(const grid::Grid& g, const fft::Field& f, int x, int y, int z) {
  double v = 0;
  if (z >= g.z_begin() && z < g.z_begin() + g.z_count()) v = f.real()[g.physical_index(z - g.z_begin(), y, x)];
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, g.comm());
  return v;
}

}  // namespace

TEST(DerivedFields, TaylorGreenVorticityAndItsMagnitudeToRoundOff) {
  TaylorGreen tg(16);
  auto w = fft::make_vector_field(tg.g);
  post::vorticity(tg.g, tg.t, tg.uhat, w);
  EXPECT_LT(test_fields::max_error(tg.g, w[0], tg_wx), 1e-13);
  EXPECT_LT(test_fields::max_error(tg.g, w[1], tg_wy), 1e-13);
  EXPECT_LT(test_fields::max_error(tg.g, w[2], tg_wz), 1e-13);
  fft::Field m(tg.g);
  post::magnitude(tg.g, w, m);
  EXPECT_LT(test_fields::max_error(tg.g, m, [](double x, double y, double z) {
              return std::hypot(tg_wx(x, y, z), tg_wy(x, y, z), tg_wz(x, y, z));
            }), 1e-13);
}

TEST(DerivedFields, TaylorGreenQCriterionToRoundOffAndSolidBodyRotationAtTheCellCentre) {
  TaylorGreen tg(16);
  fft::Field q(tg.g), a(tg.g), b(tg.g);
  post::q_criterion(tg.g, tg.t, tg.uhat, q, a, b);
  EXPECT_LT(test_fields::max_error(tg.g, q, tg_q), 1e-13);
  // At (π/2, π/2, 0) the flow is a solid-body rotation about z (the strain vanishes there) with
  // rate Ω = ω_z/2 = 1: Q = Ω². Grid point (4, 4, 0) of 16 is that point.
  EXPECT_NEAR(value_at(tg.g, q, 4, 4, 0), 1.0, 1e-13);
  // And at the cell corner (0, 0, 0) pure strain: Q = −1.
  EXPECT_NEAR(value_at(tg.g, q, 0, 0, 0), -1.0, 1e-13);
}

TEST(DerivedFields, DivergenceVanishesForTaylorGreenAndIsExactOtherwise) {
  TaylorGreen tg(16);
  fft::Field d(tg.g);
  post::divergence(tg.g, tg.t, tg.uhat, d);
  EXPECT_LT(test_fields::max_error(tg.g, d, [](double, double, double) { return 0.0; }), 1e-14);
  // u = (sin x, sin 2y, 0): ∇·u = cos x + 2 cos 2y.
  test_fields::fill(tg.g, tg.uhat[0], [](double x, double, double) { return std::sin(x); });
  test_fields::fill(tg.g, tg.uhat[1], [](double, double y, double) { return std::sin(2 * y); });
  tg.uhat[2].fill_zero();
  tg.t.forward(tg.uhat);
  post::divergence(tg.g, tg.t, tg.uhat, d);
  EXPECT_LT(test_fields::max_error(tg.g, d, [](double x, double y, double) { return std::cos(x) + 2 * std::cos(2 * y); }),
            1e-13);
}

TEST(DerivedFields, StatisticsDifferenceAndMeanOfKnownFields) {
  grid::Grid g(grid::Box{{16, 8, 12}, {tau, 2.0, 3.0}}, MPI_COMM_WORLD);
  fft::Field f(g), h(g), out(g);
  test_fields::fill(g, f, [](double x, double, double) { return 2 + std::sin(x); });
  const post::FieldStatistics s = post::statistics(g, f);
  EXPECT_NEAR(s.mean, 2.0, 1e-14);
  EXPECT_NEAR(s.std, std::sqrt(0.5), 1e-14);  // the grid mean of sin² is ½ exactly
  EXPECT_NEAR(s.min, 1.0, 1e-14);
  EXPECT_NEAR(s.max, 3.0, 1e-14);
  // Negative everywhere: the extremes are not clipped at 0.
  test_fields::fill(g, h, [](double, double y, double) { return -5 - y; });
  const post::FieldStatistics n = post::statistics(g, h);
  EXPECT_DOUBLE_EQ(n.max, -5.0);
  EXPECT_DOUBLE_EQ(n.min, -5.0 - 2.0 * 7 / 8);
  post::difference(g, f, h, out);
  EXPECT_LT(test_fields::max_error(g, out, [](double x, double y, double) { return 7 + std::sin(x) + y; }), 1e-14);
  out.fill_zero();
  post::accumulate_mean(g, f, 2, out);
  post::accumulate_mean(g, h, 2, out);
  EXPECT_LT(test_fields::max_error(g, out, [](double x, double y, double) { return (-3 + std::sin(x) - y) / 2; }), 1e-14);
}

TEST(FlusiChecks, KeyValuesOfAConstantAndOfAKnownField) {
  // Unequal n and L per axis, so that a mixed-up axis shows.
  const int nx = 16, ny = 8, nz = 12;
  const double lx = tau, ly = 2.0, lz = 3.0;
  grid::Grid g(grid::Box{{nx, ny, nz}, {lx, ly, lz}}, MPI_COMM_WORLD);
  fft::Field f(g);
  test_fields::fill(g, f, [](double, double, double) { return 1.0; });
  const post::KeyValues k = post::key_values(g, f, 0.25);
  // mean(x + y + z) with x = i lx/nx: lx (nx − 1)/(2 nx) + ...
  const double q = lx * (nx - 1) / (2.0 * nx) + ly * (ny - 1) / (2.0 * ny) + lz * (nz - 1) / (2.0 * nz);
  EXPECT_EQ(k.time, 0.25);
  EXPECT_DOUBLE_EQ(k.max, 1.0);
  EXPECT_DOUBLE_EQ(k.min, 1.0);
  EXPECT_NEAR(k.mean, 1.0, 1e-15);
  EXPECT_NEAR(k.mean_square, 1.0, 1e-15);
  EXPECT_NEAR(k.q, q, 1e-14 * q);  // a sum of 1536 terms: round-off relative to the value
  // f = z: mean f² = lz² (nz − 1)(2 nz − 1)/(6 nz²); Q = mean((x + y) z) + mean(z²).
  test_fields::fill(g, f, [](double, double, double z) { return z; });
  const post::KeyValues kz = post::key_values(g, f, 0.0);
  const double z_mean = lz * (nz - 1) / (2.0 * nz), z2 = lz * lz * (nz - 1) * (2.0 * nz - 1) / (6.0 * nz * nz);
  EXPECT_NEAR(kz.mean, z_mean, 1e-14);
  EXPECT_NEAR(kz.mean_square, z2, 1e-14);
  const double qz = (lx * (nx - 1) / (2.0 * nx) + ly * (ny - 1) / (2.0 * ny)) * z_mean + z2;
  EXPECT_NEAR(kz.q, qz, 1e-14 * qz);
  EXPECT_DOUBLE_EQ(kz.max, lz * (nz - 1) / nz);
  EXPECT_DOUBLE_EQ(kz.min, 0.0);
}

TEST(FlusiChecks, KeyLineReadsBackAndTheComparisonFollowsFlusisRule) {
  const post::KeyValues r{0.25, 1.0, -2.0, 1e-8, 0.5, 3.0};
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);  // each rank its own file: they run this test side by side
  const std::string path = ::testing::TempDir() + "wingbeat_test_" + std::to_string(rank) + ".key";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fprintf(f, "%s\n", post::key_line(r).c_str());
    std::fclose(f);
  }
  const post::KeyValues back = post::read_key_file(path);
  EXPECT_TRUE(post::compare_keys(back, r).pass);
  EXPECT_EQ(post::key_line(back), post::key_line(r));
  post::KeyValues a = r;
  a.max = 1.0 + 0.9e-4;  // relative 0.9e-4: passes
  a.mean = 5e-5;         // |reference| < 1e-7: the absolute error, 5e-5, passes
  EXPECT_TRUE(post::compare_keys(a, r).pass);
  a.q = 3.0 * (1 + 1.1e-4);  // relative 1.1e-4: fails
  const post::KeyComparison c = post::compare_keys(a, r);
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.errors[5], 1.1e-4, 1e-12);
  EXPECT_NEAR(c.errors[3], 5e-5 - 1e-8, 1e-18);  // absolute: |5e-5 − 1e-8|
  std::remove(path.c_str());
  EXPECT_THROW(post::read_key_file(path), std::runtime_error);
}

TEST(FlusiChecks, SeriesComparisonFollowsFlusisRuleAndFailsASeriesCutShort) {
  post::TimeSeries r{{"time", "a", "b"}, {{0.0, 1.0, 1e-5}, {0.5, 2.0, 2e-5}, {1.0, 3.0, 3e-5}}, ""};
  post::TimeSeries a = r;
  a.rows[1][2] = 9e-5;        // |reference| ≤ 1e-4: not judged
  a.rows[2][1] = 3.0 + 2e-4;  // relative 0.67e-4: passes
  EXPECT_TRUE(post::compare_series(a, r).pass);
  a.rows[1][1] = 2.0 * (1 + 2e-4);
  const post::SeriesComparison c = post::compare_series(a, r);
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.worst_row, 1u);
  EXPECT_EQ(c.worst_column, 1u);
  EXPECT_NEAR(c.max_error, 2e-4, 1e-12);
  post::TimeSeries shorter = r;
  shorter.rows.pop_back();
  EXPECT_FALSE(post::compare_series(shorter, r).pass);
  EXPECT_TRUE(post::compare_series(r, shorter).pass);  // a longer present series passes, as in FLUSI
  post::TimeSeries other{{"time", "a"}, {{0.0, 1.0}}, ""};
  EXPECT_FALSE(post::compare_series(other, r).same_columns);
  EXPECT_FALSE(post::compare_series(other, r).pass);
}

TEST(FlusiChecks, ColumnsAreCountedAsFlusiCountsThemOnTheSecondLine) {
  // FLUSI's (N(es15.8,1x)) line: one blank before a positive first value.
  EXPECT_EQ(post::flusi_column_count(" 0.00000000E+00  1.50000000E+00 -2.00000000E-03 "), 3u);
  EXPECT_EQ(post::flusi_column_count("-1.00000000E+00  1.50000000E+00"), 2u);
  // Two leading blanks (Wingbeat's rows before they followed FLUSI) count one column more, which
  // made FLUSI's compare-timeseries reject every Wingbeat file.
  EXPECT_EQ(post::flusi_column_count("  0.00000000e+00  1.50000000e+00"), 3u);
  post::TimeSeries r{{"time", "a"}, {{0.0, 1.0}}, " 0.00000000E+00  1.00000000E+00 "};
  post::TimeSeries a = r;
  EXPECT_TRUE(post::compare_series(a, r).pass);
  a.second_line = "  0.00000000e+00  1.00000000e+00";  // same numbers, FLUSI counts 3 columns against 2
  EXPECT_FALSE(post::compare_series(a, r).same_columns);
  EXPECT_FALSE(post::compare_series(a, r).pass);
}
