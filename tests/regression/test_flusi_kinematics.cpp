// FLUSI regression of the wing kinematics: the kinematics.t of FLUSI's bumblebee dry-run (mask)
// tests in ../shared/data/bumblebee/flusi_tests (read in place), against Wingbeat's kinematics of
// the same kinematics.ini and attitude, with FLUSI's own rule (compare_timeseries.f90): a value
// fails if its relative error exceeds 1e-4 where |ref| > 1e-4 and |diff| > 1e-7.
// The flow tests' kinematics.t rows are compared too, at their state's time: FLUSI writes them
// after a step, labelled t_{n+1}, with the insect state of the step's right-hand side at t_n
// (the row at t = 0.01 of insects_flow_BB_tethered_AB2 holds alpha(0.001)); t_n is read from
// the case's dt.t (the row whose t + dt is the label). Wingbeat's own kinematics.t rows hold
// the state at their time.
// The largest difference, 7.5e-5 in rot_dt_l_y at t = 0, is FLUSI's own finite-difference noise:
// its reference holds -4.33215941 at t = 0 and -4.33179659 at t = 1 for the same periodic state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "insect/kinematics.hpp"
#include "io/ini_file.hpp"
#include "io/kinematics_file.hpp"
#include "post/cycle_average.hpp"
#include "shared_data.hpp"

using namespace wingbeat;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<double>> read_rows(const fs::path& file) {
  return post::read_time_series(file.string()).rows;  // FLUSI's .t format
}

std::vector<double> vector3(const io::IniFile& ini, const std::string& key) {
  std::vector<double> v;
  if (const auto* e = ini.find("Insects", key)) {
    std::istringstream ss(e->value);
    for (double x; ss >> x;) v.push_back(x);
  }
  return v;
}

double scalar(const io::IniFile& ini, const std::string& key) {
  const auto* e = ini.find("Insects", key);
  return e ? std::stod(e->value) : 0.0;
}

/// For a flow case: label -> the time of the state FLUSI wrote under it (see the top).
double state_time(const std::vector<std::vector<double>>& dt_rows, double label) {
  if (label == 0.0) return 0.0;  // the initial row, written before the first step
  for (const auto& r : dt_rows)
    if (r.size() >= 2 && std::abs(r[0] + r[1] - label) < 1e-9) return r[0];
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TEST(FlusiRegression, WingKinematicsMatchFlusisKinematicsT) {
  const fs::path root = test::shared_dir() / "data" / "bumblebee" / "flusi_tests";
  if (!fs::exists(root)) GTEST_SKIP() << "no " << root << ": shared data absent, FLUSI regression skipped";
  const double deg = std::numbers::pi / 180.0;
  int cases = 0;
  double worst = 0.0;
  std::string worst_where = "none";
  for (const auto& dir : fs::directory_iterator(root)) {
    const fs::path reference = dir.path() / "kinematics.t";
    if (!fs::exists(reference) || !fs::exists(dir.path() / "kinematics.ini")) continue;
    const std::string name = dir.path().filename().string();
    // The RK4 flow case (a stepper Wingbeat does not have) last draws at a stage time, so its
    // rows hold yet another time level: left out.
    if (name.find("RK4") != std::string::npos) continue;
    const bool flow = name.rfind("insects_flow", 0) == 0;
    if (!flow && name.rfind("insects_mask", 0) != 0) continue;
    const auto dt_rows = flow ? read_rows(dir.path() / "dt.t") : std::vector<std::vector<double>>{};
    SCOPED_TRACE(dir.path().filename().string());
    ++cases;
    const io::IniFile params = io::IniFile::read((dir.path() / "insect_test.ini").string());
    const auto k = io::read_kinematics_file((dir.path() / "kinematics.ini").string());
    const auto ypr = vector3(params, "yawpitchroll_0");
    const double eta = scalar(params, "eta0") * deg;
    const insect::Mat3 body = rigidbody::global_to_body(rigidbody::YawPitchRoll{ypr[0] * deg, ypr[1] * deg, ypr[2] * deg});
    for (const auto& ref : read_rows(reference)) {
      ASSERT_GE(ref.size(), 26u);
      const double t = flow ? state_time(dt_rows, ref[0]) : ref[0];
      ASSERT_TRUE(std::isfinite(t)) << "no step of dt.t ends at " << ref[0];
      std::vector<double> mine(26, 0.0);
      int c = 8;
      for (int wing = 0; wing < 2; ++wing) {  // FLUSI writes the file's angles for both wings
        const auto a = k.at(t);
        mine[c++] = a.alpha, mine[c++] = a.phi, mine[c++] = a.theta;
      }
      for (auto side : {insect::Side::left, insect::Side::right}) {
        const auto w = insect::wing_angular_velocity(side, k.at(t));
        for (int i = 0; i < 3; ++i) mine[c++] = w[i];
      }
      for (auto side : {insect::Side::left, insect::Side::right}) {
        const auto a = insect::wing_angular_acceleration(side, insect::FourierMotion(k, "from_file"), t, eta, body);
        for (int i = 0; i < 3; ++i) mine[c++] = a[i];
      }
      for (int col = 8; col < 26; ++col) {
        const double diff = std::abs(mine[col] - ref[col]);
        if (std::abs(ref[col]) <= 1e-4 || diff <= 1e-7) continue;
        const double rel = diff / std::abs(ref[col]);
        if (rel > worst) worst_where = "t = " + std::to_string(t) + ", column " + std::to_string(col + 1);
        worst = std::max(worst, rel);
        EXPECT_LE(rel, 1e-4) << "t = " << t << " column " << col + 1 << ": " << mine[col] << " vs " << ref[col];
      }
    }
  }
  EXPECT_GE(cases, 1);
  std::printf("FLUSI kinematics.t: %d case(s), max relative error %.3e at %s (FLUSI's pass rule 1e-4)\n", cases,
              worst, worst_where.c_str());
}
