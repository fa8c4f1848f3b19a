// FLUSI's kinematics_loader wing motion: its Hermite interpolation against exact values (a cubic
// reproduced with its rate; FLUSI's own rate scheme on an inner interval), no periodic wrap, the
// file's normalisation and sign of the elevation, and a bad file refused naming file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "insect/kinematics_loader.hpp"
#include "io/insect_config.hpp"
#include "io/kinematics_file.hpp"

using namespace wingbeat;
using insect::AngleTable;

namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

/// t_k = k / 4 for k = 0..8, each angle a polynomial u(t) of degree <= 3 with its exact rate.
AngleTable polynomial_table() {
  AngleTable k;
  for (int j = 0; j <= 8; ++j) {
    const double t = 0.25 * j;
    k.t.push_back(t);
    k.phi.push_back(1.0 + 2.0 * t - 3.0 * t * t + 0.5 * t * t * t), k.dphi.push_back(2.0 - 6.0 * t + 1.5 * t * t);
    k.alpha.push_back(40.0 - 5.0 * t), k.dalpha.push_back(-5.0);
    k.theta.push_back(7.0 * t * t), k.dtheta.push_back(14.0 * t);
  }
  return k;
}

/// A file in the test's own folder, removed with the fixture.
class KinematicsLoaderFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("wingbeat_kineloader_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

/// t_period = 2 s, 5 rows t = 0, 0.5, ..., 2 s: phi = 10 + 4 t deg, alpha = 45 deg, theta = 6 t deg
/// (t in s) with their rates in deg/s; the body's columns (pitch, vert, horz) are noise.
std::string linear_file() {
  std::string s = "2.0\n3.0\n5\n";
  for (int j = 0; j < 5; ++j) {
    const double t = 0.5 * j;
    s += std::to_string(t) + " " + std::to_string(10.0 + 4.0 * t) + " 45.0 " + std::to_string(6.0 * t) +
         " 9.1 0.3 -0.2 4.0 0.0 6.0 1.5 0.1 0.7\n";
  }
  return s;
}

}  // namespace

TEST(KinematicsLoader, ReproducesACubicAngleAndItsRateExactly) {
  const insect::KinematicsLoaderMotion m(polynomial_table());
  // The first interval, inner ones, a sample, the last interval and the table's end.
  for (double t : {0.1, 0.25, 0.6, 1.0, 1.3, 1.9, 2.0}) {
    SCOPED_TRACE(t);
    const insect::WingAngles a = m.at(t);
    EXPECT_NEAR(a.phi, rad(1.0 + 2.0 * t - 3.0 * t * t + 0.5 * t * t * t), 1e-15);
    EXPECT_NEAR(a.dphi, rad(2.0 - 6.0 * t + 1.5 * t * t), 1e-15);
    EXPECT_NEAR(a.alpha, rad(40.0 - 5.0 * t), 1e-15);
    EXPECT_NEAR(a.dalpha, rad(-5.0), 1e-15);
    // FLUSI's deviation is minus the file's elevation.
    EXPECT_NEAR(a.theta, -rad(7.0 * t * t), 1e-15);
    EXPECT_NEAR(a.dtheta, -rad(14.0 * t), 1e-15);
  }
}

TEST(KinematicsLoader, InnerIntervalsInterpolateTheRatesAsFlusi) {
  // u = 0 at every sample and one nonzero rate: the value is the slope's Hermite term, the rate
  // on an inner interval FLUSI's interpolated rates with central-difference slopes, on the first
  // interval the derivative of the value's cubic. dt = 1/4, midpoints x = 1/2: f = 1/2, g = 1/8.
  const std::vector<double> t{0.0, 0.25, 0.5, 0.75, 1.0}, u(5, 0.0);
  {
    const std::vector<double> du{0.0, 0.0, 1.0, 0.0, 0.0};
    // [0.25, 0.5]: rate = du_2 f + dt (slope_1 g - slope_2 g), slope_1 = (du_2 - du_0)/(2 dt) = 2, slope_2 = 0.
    const insect::HermiteSample s = insect::hermite_flusi(t, u, du, 0.375);
    EXPECT_DOUBLE_EQ(s.value, -0.25 * 0.125);
    EXPECT_DOUBLE_EQ(s.rate, 0.5 + 0.25 * 2.0 * 0.125);
    // [0.5, 0.75], the mirror image: slope_2 = (du_4 - du_2)/(2 dt) = -2.
    const insect::HermiteSample r = insect::hermite_flusi(t, u, du, 0.625);
    EXPECT_DOUBLE_EQ(r.value, 0.25 * 0.125);
    EXPECT_DOUBLE_EQ(r.rate, 0.5 + 0.25 * 2.0 * 0.125);
  }
  {
    const std::vector<double> du{0.0, 1.0, 0.0, 0.0, 0.0};
    // [0, 0.25], the first interval: rate = du_1 g'(1 - x) with g'(1/2) = -1/4.
    const insect::HermiteSample s = insect::hermite_flusi(t, u, du, 0.125);
    EXPECT_DOUBLE_EQ(s.value, -0.25 * 0.125);
    EXPECT_DOUBLE_EQ(s.rate, -0.25);
  }
}

TEST(KinematicsLoader, IsNotPeriodic) {
  const insect::KinematicsLoaderMotion m(polynomial_table());
  EXPECT_NO_THROW(m.at(0.0));
  EXPECT_NO_THROW(m.at(2.0));
  EXPECT_THROW(m.at(2.0 + 1e-9), std::out_of_range);  // FLUSI stops there; no wrap to t = 0
  EXPECT_THROW(m.at(-1e-9), std::out_of_range);
}

TEST(KinematicsLoader, NeedsTwoSamplesAndFullColumns) {
  AngleTable k = polynomial_table();
  k.dtheta.pop_back();
  EXPECT_THROW(insect::KinematicsLoaderMotion{k}, std::invalid_argument);
  AngleTable one;
  one.t = one.phi = one.alpha = one.theta = one.dphi = one.dalpha = one.dtheta = {0.0};
  EXPECT_THROW(insect::KinematicsLoaderMotion{one}, std::invalid_argument);
}

TEST_F(KinematicsLoaderFile, IsNormalisedAsFlusi) {
  const AngleTable k = io::read_kinematics_loader_file(write("kin.dat", linear_file()));
  ASSERT_EQ(k.t.size(), 5u);
  EXPECT_DOUBLE_EQ(k.t[4], 1.0);        // 2 s / t_period
  EXPECT_DOUBLE_EQ(k.dphi[0], 8.0);     // 4 deg/s * t_period: deg per beat
  EXPECT_DOUBLE_EQ(k.dtheta[3], 12.0);  // the rates' columns, not the body's
  const insect::KinematicsLoaderMotion m(k);
  for (double tau : {0.1, 0.3, 0.55, 0.95}) {  // tau = t / t_period
    SCOPED_TRACE(tau);
    const insect::WingAngles a = m.at(tau);
    EXPECT_NEAR(a.phi, rad(10.0 + 8.0 * tau), 1e-15);
    EXPECT_NEAR(a.dphi, rad(8.0), 1e-14);
    EXPECT_NEAR(a.alpha, rad(45.0), 1e-15);
    EXPECT_NEAR(a.dalpha, 0.0, 1e-15);
    EXPECT_NEAR(a.theta, -rad(12.0 * tau), 1e-15);
    EXPECT_NEAR(a.dtheta, -rad(12.0), 1e-14);
  }
}

TEST_F(KinematicsLoaderFile, BadFileNamesFileAndLine) {
  auto message = [&](const std::string& text) -> std::string {
    const std::string path = write("bad.dat", text);
    try {
      io::read_kinematics_loader_file(path);
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string path = (dir_ / "bad.dat").string();
  std::string text = linear_file();
  // Line 6 (the third row) loses its last number.
  const std::size_t end6 = [&] {
    std::size_t pos = 0;
    for (int i = 0; i < 6; ++i) pos = text.find('\n', pos) + 1;
    return pos - 1;
  }();
  std::string short_row = text;
  short_row.erase(short_row.rfind(' ', end6), end6 - short_row.rfind(' ', end6));
  EXPECT_NE(message(short_row).find(path + ":6: 12 numbers"), std::string::npos) << message(short_row);
  std::string word = text;
  word.replace(word.find("45.0"), 4, "abc");
  EXPECT_NE(message(word).find(path + ":4: 'abc' is not a number"), std::string::npos) << message(word);
  std::string few = text;
  few.replace(few.find("\n5\n"), 3, "\n6\n");
  EXPECT_NE(message(few).find(path + ":9: missing row 6"), std::string::npos) << message(few);
  std::string uneven = text;
  uneven.replace(uneven.find("1.500000 "), 9, "1.600000 ");
  EXPECT_NE(message(uneven).find(path + ":7: the times must be"), std::string::npos) << message(uneven);
  EXPECT_NE(message("0\n1\n2\n").find(path + ":1: t_period must be > 0"), std::string::npos);
  EXPECT_NE(message("1\n1\n1\n").find(path + ":3: nk must be"), std::string::npos);
  EXPECT_THROW(io::read_kinematics_loader_file((dir_ / "missing.dat").string()), io::InputError);
}

TEST_F(KinematicsLoaderFile, InsectReadsTheTableBesideItsParameterFileAndRefusesATmaxPastIt) {
  write("kin.dat", linear_file());
  const grid::Box box{{8, 8, 8}, {1.0, 1.0, 1.0}};
  auto insect_of = [&](const std::string& tmax) {
    const std::string ini = write("run.ini", "[Resolution]\nnx=8;\nny=8;\nnz=8;\n[Penalization]\niPenalization=1;\niMoving=1;\niMask=Insect;\n[Time]\nTmax=" + tmax +
                                                 ";\n[Insects]\nFlappingMotion_left=kinematics_loader::kin.dat;\n"
                                                 "FlappingMotion_right=kinematics_loader;\ninfile=kin.dat;\n");
    return io::read_insect(io::Parameters::load(ini), 0, box);
  };
  const io::InsectConfig ic = insect_of("0.9");
  EXPECT_EQ(ic.parameters.left->name(), "kinematics_loader");
  EXPECT_EQ(ic.parameters.right->name(), "kinematics_loader");
  EXPECT_NEAR(ic.parameters.left->at(0.3).phi, rad(10.0 + 8.0 * 0.3), 1e-15);
  try {
    insect_of("1.0");  // the table ends at t = 2 s / t_period = 1
    ADD_FAILURE() << "Tmax past the table accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Tmax"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("kin.dat"), std::string::npos) << e.what();
  }
}
