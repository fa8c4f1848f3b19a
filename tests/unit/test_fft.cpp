#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "fft/field.hpp"
#include "fft/transform.hpp"
#include "operators/diagnostics.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {
double sample(double x, double y, double z) {
  return 0.3 + std::sin(x) * std::cos(2 * y) + 0.5 * std::cos(3 * z + 0.4) * std::sin(y + 1.0) +
         0.1 * std::sin(x + 2 * y - z);
}
}  // namespace

class FftTest : public ::testing::TestWithParam<grid::SpectralOrder> {};

TEST_P(FftTest, RoundTripRestoresTheField) {
  grid::Grid g({{16, 12, 10}, {tau, tau, tau}}, MPI_COMM_WORLD, GetParam());
  fft::Transform t(g);
  fft::Field f(g);
  test_fields::fill(g, f, sample);
  t.forward(f);
  t.backward(f);
  EXPECT_LT(test_fields::max_error(g, f, sample), 1e-13);
}

TEST_P(FftTest, ForwardIsNormalizedSoTheMeanIsModeZero) {
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD, GetParam());
  fft::Transform t(g);
  fft::Field f(g);
  test_fields::fill(g, f, sample);
  t.forward(f);
  double mean = (g.s0_begin() == 0) ? f.spectral()[0].real() : 0.0;
  MPI_Allreduce(MPI_IN_PLACE, &mean, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_NEAR(mean, 0.3, 1e-14);
}

TEST_P(FftTest, ParsevalEnergyAgreesInBothSpaces) {
  grid::Grid g({{16, 8, 12}, {tau, 2.0, 3.0}}, MPI_COMM_WORLD, GetParam());
  fft::Transform t(g);
  auto u = fft::make_vector_field(g);
  test_fields::fill(g, u[0], sample);
  test_fields::fill(g, u[1], [](double x, double y, double z) { return std::cos(x + y) + z; });
  test_fields::fill(g, u[2], [](double x, double, double) { return std::sin(4 * x); });
  double physical = 0.0;
  for (auto& f : u) physical += ops::physical_half_mean_square(g, f);
  t.forward(u);
  EXPECT_NEAR(ops::kinetic_energy(g, u), physical, 1e-13 * physical);
}

INSTANTIATE_TEST_SUITE_P(Orders, FftTest,
                         ::testing::Values(grid::SpectralOrder::automatic, grid::SpectralOrder::transposed, grid::SpectralOrder::natural));

TEST(Planner, NamesParseAndBadNamesAreRejected) {
  EXPECT_EQ(fft::parse_planner("measure"), fft::Planner::measure);
  EXPECT_THROW(fft::parse_planner("fast"), std::invalid_argument);
}

TEST(FieldMemory, AllocationsAreCounted) {
  grid::Grid g({{8, 8, 8}, {1, 1, 1}}, MPI_COMM_WORLD);
  const auto before = fft::field_bytes_allocated();
  {
    fft::Field f(g);
    EXPECT_EQ(fft::field_bytes_allocated() - before, g.alloc_complex() * sizeof(fft::Complex));
  }
  EXPECT_EQ(fft::field_bytes_allocated(), before);
}

TEST(Wisdom, IsWrittenAtomicallyThenReadBackAndAProblemNeverStopsTheRun) {
  grid::Grid g({{16, 12, 10}, {tau, tau, tau}}, MPI_COMM_WORLD);
  const auto box = fft::SpectralBox{6, 3, 3};
  char name[256] = {};
  std::snprintf(name, sizeof name, "%swingbeat_wisdom_%d", testing::TempDir().c_str(), static_cast<int>(::getpid()));
  MPI_Bcast(name, sizeof name, MPI_CHAR, 0, MPI_COMM_WORLD);  // rank 0's name on every rank
  const std::string dir = name;
  const std::string file = dir + "/plans.txt";
  {
    fft::Transform first(g, fft::Planner::measure, file, box);
    EXPECT_FALSE(first.wisdom_read());
    EXPECT_EQ(first.wisdom_problem(), "");
  }
  int exists = std::ifstream(file).good() ? 1 : 0;
  MPI_Bcast(&exists, 1, MPI_INT, 0, MPI_COMM_WORLD);
  EXPECT_EQ(exists, 1);
  fft::Transform second(g, fft::Planner::measure, file, box);
  EXPECT_TRUE(second.wisdom_read());
  // No temporary file is left beside it.
  int leftovers = 0;
  if (g.rank() == 0)
    for (const auto& e : std::filesystem::directory_iterator(dir)) leftovers += e.path().filename() != "plans.txt";
  EXPECT_EQ(leftovers, 0);
  // A folder that cannot be created: a warning, and the transforms work.
  fft::Transform third(g, fft::Planner::measure, "/proc/wingbeat/no/plans.txt", box);
  if (g.rank() == 0) {
    EXPECT_NE(third.wisdom_problem(), "");
  }
  fft::Field f(g);
  test_fields::fill(g, f, sample);
  third.forward(f);
  third.backward(f);
  EXPECT_LT(test_fields::max_error(g, f, sample), 1e-13);
  // The estimate planner uses no wisdom; `auto` names a file per grid and layout.
  EXPECT_EQ(fft::Transform(g, fft::Planner::estimate, file).wisdom_file(), "");
  EXPECT_NE(fft::default_wisdom_file(g, fft::Planner::measure).find("16x12x10-"), std::string::npos);
  MPI_Barrier(MPI_COMM_WORLD);
  if (g.rank() == 0) std::filesystem::remove_all(dir);
}
