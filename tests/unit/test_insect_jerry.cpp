/// \file test_insect_jerry.cpp
/// FLUSI's jerry body and its two closed-form wing motions (flapper_dickinson,
/// Drosophila_hovering_fry), each against values of its own formula.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <numbers>
#include <vector>

#include "insect/drosophila_hovering_fry.hpp"
#include "insect/flapper_dickinson.hpp"
#include "insect/jerry.hpp"
#include "insect/registry.hpp"
#include "io/ini_file.hpp"
#include "io/insect_config.hpp"

using namespace wingbeat::insect;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// FLUSI's cosine step at distance d past a surface, half-width h.
double step_past(double d, double h) { return 0.5 * (1.0 + std::cos((d + h) * kPi / (2.0 * h))); }

/// A Fourier angle u(t) = Σ c_i trig(2π i t) in degrees: M0 = Σ|c_i| bounds |u|, M3 = Σ|c_i| (2πi)³
/// bounds |u'''|. The centred difference (u(t+d) − u(t−d))/2d then differs from u'(t) by at most
/// M3 d²/6 (truncation) + a few ε M0 / d (the rounding of u's sum), both in radians.
struct Bounds {
  double m0 = 0, m3 = 0;
  void add(double c, int i) { m0 += std::abs(c), m3 += std::abs(c) * std::pow(2 * kPi * i, 3); }
  double tolerance(double d) const { return kDeg * (m3 * d * d / 6.0 + 8.0 * kEps * m0 / d); }
  /// The step that balances the two: d³ = 24 ε M0 / M3.
  double best_step() const { return std::cbrt(24.0 * kEps * m0 / m3); }
};

void expect_derivative_is_the_difference(const WingMotion& m, double WingAngles::*value, double WingAngles::*rate,
                                         const Bounds& b, const char* what) {
  const double d = b.best_step();
  for (double t : {0.0, 0.13, 0.25, 0.61, 0.9}) {
    const double centred = (m.at(t + d).*value - m.at(t - d).*value) / (2 * d);
    EXPECT_NEAR(m.at(t).*rate, centred, b.tolerance(d)) << what << " at t = " << t;
  }
}

}  // namespace

TEST(Jerry, SurfacePointsSitOnTheStepsMiddle) {
  const JerryGeometry& g = jerry_geometry();
  const double h = 0.01, safety = 3.5 * h;
  // The ellipsoid's equator (radius 0.1 at x = 0), its flank at x = 0.3 (R0 = 0.1 √(1 − 0.36) = 0.08).
  EXPECT_DOUBLE_EQ(jerry_trunk({0.0, 0.0, 0.1}, h, safety), 0.5);
  EXPECT_NEAR(jerry_trunk({0.3, 0.08, 0.0}, h, safety), 0.5, 1e-14);
  EXPECT_NEAR(jerry_trunk({0.0, 0.0, 0.1 + 0.5 * h}, h, safety), step_past(0.5 * h, h), 1e-15);
  EXPECT_EQ(jerry_trunk({0.0, 0.0, 0.1 + h}, h, safety), 0.0);
  EXPECT_EQ(jerry_trunk({0.0, 0.0, 0.0}, h, safety), 1.0);
  // Head: radius 0.125 about (0.5, 0, 0); its top (0.5, 0, 0.125) lies outside both eyes.
  EXPECT_NEAR(jerry_body({0.5, 0.0, 0.125}, h, safety), 0.5, 1e-15);
  EXPECT_NEAR(jerry_body({0.5, 0.0, -0.125 - 0.25 * h}, h, safety), step_past(0.25 * h, h), 1e-15);
  // Eyes: at head + 0.8 R_head sin 45° (1, ±1, 1), radius 0.0625; the point farthest out.
  const double r = 0.8 * 0.125 * std::sqrt(0.5);
  for (const double side : {1.0, -1.0}) {
    const Vec3 eye{0.5 + r, side * r, r};
    EXPECT_NEAR((side > 0 ? g.eye_left : g.eye_right).norm(), eye.norm(), 1e-15);
    const Vec3 outer = eye * (1.0 + 0.0625 / eye.norm());
    EXPECT_NEAR(jerry_body(outer, h, safety), 0.5, 1e-13);
  }
  // The hinges FLUSI hard-codes.
  const auto hinges = make_jerry_body()->fixed_hinges();
  ASSERT_TRUE(hinges.has_value());
  EXPECT_EQ(hinges->left, Vec3(0.05, 0.2165, 0.0));
  EXPECT_EQ(hinges->right, Vec3(0.05, -0.2165, 0.0));
}

TEST(Jerry, VolumeIsTheEllipsoidsAndExtentHolds) {
  // Ellipsoid of semi-axes 0.5, 0.1, 0.1: 4/3 π 0.5 0.01. The cosine step is odd about the
  // surface, so the smoothed volume errs only by O(h²) and by the cut at the tips (|x| <= 0.5).
  const double exact = 4.0 / 3.0 * kPi * 0.5 * 0.1 * 0.1;
  const double d = 0.002, hd = d;
  double volume = 0.0, far = 0.0;
  const auto body = make_jerry_body();
  for (double x = -0.6 + 0.5 * d; x < 0.8; x += d)
    for (double y = -0.2 + 0.5 * d; y < 0.2; y += d)
      for (double z = -0.2 + 0.5 * d; z < 0.2; z += d) {
        volume += jerry_trunk({x, y, z}, hd, 3.5 * hd) * d * d * d;
        if (body->chi({x, y, z}, {hd, 3.5 * hd, 0.0}) > 0.0) far = std::max(far, std::sqrt(x * x + y * y + z * z));
      }
  std::printf("jerry: ellipsoid %.6f, drawn %.6f (relative %.2e), farthest point %.4f, extent %.4f\n", exact, volume,
              volume / exact - 1.0, far, body->extent({}));
  EXPECT_NEAR(volume / exact, 1.0, 3e-4);  // measured 1.1e-4 (d = h = 0.002)
  EXPECT_LT(far, body->extent({}) + hd);
  EXPECT_GT(far, body->extent({}));  // the eye's smoothing reaches past its surface
  EXPECT_NEAR(body->extent({}), std::sqrt(std::pow(0.5 + 0.1 * std::sqrt(0.5), 2) + 2 * 0.005) + 0.0625, 1e-15);
}

TEST(FlapperDickinson, AnglesAtZeroAndQuarterAreTheSeriesSums) {
  const auto m = make_flapper_dickinson();
  const auto& a = flapper_dickinson_phi_cosine();
  const auto& b = flapper_dickinson_alpha_sine();
  const double tadv = static_cast<double>(0.08f);
  // φ(0) = Σ a_i; φ(1/4) = Σ a_i cos(iπ/2) = 0 (only odd harmonics); φ'(0) = 0.
  double sum_a = 0.0, phi_dot_quarter = 0.0;
  for (int i = 1; i <= 31; ++i) {
    sum_a += a[i - 1];
    phi_dot_quarter -= 2 * kPi * i * a[i - 1] * std::sin(i * kPi / 2);
  }
  const WingAngles w0 = m->at(0.0), wq = m->at(0.25);
  EXPECT_NEAR(w0.phi, sum_a * kDeg, 1e-15);
  EXPECT_NEAR(wq.phi, 0.0, 1e-14);
  EXPECT_NEAR(w0.dphi, 0.0, 1e-13);
  EXPECT_NEAR(wq.dphi, phi_dot_quarter * kDeg, 1e-12);
  // α(t) = 1.25 Σ b_i sin(2πi (t + t_adv)): zero at t = −t_adv, at t = 1/4 − t_adv it is
  // 1.25 Σ b_i sin(iπ/2), and α'(−t_adv) = 1.25 Σ 2πi b_i.
  double alt = 0.0, slope = 0.0, at0 = 0.0, at_quarter = 0.0;
  for (int i = 1; i <= 29; ++i) {
    alt += b[i - 1] * std::sin(i * kPi / 2);
    slope += 2 * kPi * i * b[i - 1];
    at0 += b[i - 1] * std::sin(2 * kPi * i * tadv);
    at_quarter += b[i - 1] * std::sin(2 * kPi * i * (0.25 + tadv));
  }
  EXPECT_NEAR(m->at(-tadv).alpha, 0.0, 1e-14);
  EXPECT_NEAR(m->at(0.25 - tadv).alpha, 1.25 * alt * kDeg, 1e-14);
  EXPECT_NEAR(m->at(-tadv).dalpha, 1.25 * slope * kDeg, 1e-12);
  EXPECT_NEAR(w0.alpha, 1.25 * at0 * kDeg, 1e-14);
  EXPECT_NEAR(wq.alpha, 1.25 * at_quarter * kDeg, 1e-14);
  EXPECT_EQ(w0.theta, 0.0);
  EXPECT_EQ(wq.dtheta, 0.0);
}

TEST(FlapperDickinson, RatesAreTheCentredDifferences) {
  const auto m = make_flapper_dickinson();
  Bounds bp, ba;
  for (int i = 1; i <= 31; ++i) bp.add(flapper_dickinson_phi_cosine()[i - 1], i);
  for (int i = 1; i <= 29; ++i) ba.add(1.25 * flapper_dickinson_alpha_sine()[i - 1], i);
  expect_derivative_is_the_difference(*m, &WingAngles::phi, &WingAngles::dphi, bp, "phi");
  expect_derivative_is_the_difference(*m, &WingAngles::alpha, &WingAngles::dalpha, ba, "alpha");
}

TEST(DrosophilaHoveringFry, AnglesAtZeroAndQuarterAreTheSeriesSums) {
  const auto m = make_drosophila_hovering_fry();
  // u(0) = a0/2 + Σ a_i; u(1/4) = a0/2 + Σ a_i cos(iπ/2) + b_i sin(iπ/2) = a0/2 − a2 + a4 − a6 + a8
  // − a10 + b1 − b3 + b5 − b7 + b9; u'(0) = Σ 2πi b_i.
  auto check = [&](const FrySeries& s, double WingAngles::*angle, double WingAngles::*rate, const char* what) {
    double zero = 0.5 * s.a0, quarter = 0.5 * s.a0, slope = 0.0;
    const double sign[4] = {1, 0, -1, 0};  // cos(iπ/2) for i mod 4 = 0, 1, 2, 3
    for (int i = 1; i <= 10; ++i) {
      zero += s.a[i - 1];
      quarter += sign[i % 4] * s.a[i - 1] + sign[(i + 3) % 4] * s.b[i - 1];
      slope += 2 * kPi * i * s.b[i - 1];
    }
    EXPECT_NEAR(m->at(0.0).*angle, zero * kDeg, 1e-14) << what;
    EXPECT_NEAR(m->at(0.25).*angle, quarter * kDeg, 1e-14) << what;
    EXPECT_NEAR(m->at(0.0).*rate, slope * kDeg, 1e-12) << what;
  };
  check(fry_phi(), &WingAngles::phi, &WingAngles::dphi, "phi");
  check(fry_alpha(), &WingAngles::alpha, &WingAngles::dalpha, "alpha");
  check(fry_theta(), &WingAngles::theta, &WingAngles::dtheta, "theta");
  // FLUSI's literals, in single precision: the stroke's mean a0/2 = 12.73°.
  EXPECT_EQ(fry_phi().a0, static_cast<double>(25.4649398f));
  EXPECT_NEAR(fry_phi().a0, 25.4649398, 1e-6);
}

TEST(DrosophilaHoveringFry, RatesAreTheCentredDifferences) {
  const auto m = make_drosophila_hovering_fry();
  auto bounds = [](const FrySeries& s) {
    Bounds b;
    for (int i = 1; i <= 10; ++i) b.add(s.a[i - 1], i), b.add(s.b[i - 1], i);
    b.m0 += 0.5 * std::abs(s.a0);
    return b;
  };
  expect_derivative_is_the_difference(*m, &WingAngles::phi, &WingAngles::dphi, bounds(fry_phi()), "phi");
  expect_derivative_is_the_difference(*m, &WingAngles::alpha, &WingAngles::dalpha, bounds(fry_alpha()), "alpha");
  expect_derivative_is_the_difference(*m, &WingAngles::theta, &WingAngles::dtheta, bounds(fry_theta()), "theta");
}

TEST(Registry, TheNewPartsAreRegistered) {
  ASSERT_NE(find_body_shape("jerry"), nullptr);
  ASSERT_NE(find_wing_motion("flapper_dickinson"), nullptr);
  ASSERT_NE(find_wing_motion("Drosophila_hovering_fry"), nullptr);
  EXPECT_FALSE(find_wing_motion("flapper_dickinson")->reads_file);
  EXPECT_EQ(find_wing_motion("Drosophila_hovering_fry")->make({})->name(), "Drosophila_hovering_fry");
}

TEST(Jerry, TheFileMayRepeatItsHingesButNotMoveThem) {
  // FLUSI's jerry overwrites x_pivot_l/r when it first draws the body, after the first step's
  // wings took the file's: a file that gives other hinges is refused, one that gives none or
  // jerry's own runs with jerry's.
  auto read = [](const std::string& insects) {
    const std::string text = "[Resolution]\nnx=32;\nny=16;\nnz=16;\n[Time]\nTmax=1;\n[ReynoldsNumber]\nnu=1e-2;\n"
                             "[Penalization]\niPenalization=1;\niMask=Insect;\n[Insects]\nBodyType=jerry;\n"
                             "WingShape=TwoEllipses;\nb_top=0.1;\nb_bot=0.3;\nL_span=1;\n" + insects;
    const auto p = wingbeat::io::Parameters::from_ini(wingbeat::io::IniFile::parse(text, "jerry.ini"));
    return wingbeat::io::read_insect(p, 0, {{32, 16, 16}, {2.0, 1.0, 1.0}}).parameters;
  };
  const auto none = read("");
  {  // params_used.ini names jerry's hinges, and reads back
    const std::string text = "[Resolution]\nnx=32;\nny=16;\nnz=16;\n[Time]\nTmax=1;\n[ReynoldsNumber]\nnu=1e-2;\n"
                             "[Penalization]\niPenalization=1;\niMask=Insect;\n[Insects]\nBodyType=jerry;\n";
    const auto p = wingbeat::io::Parameters::from_ini(wingbeat::io::IniFile::parse(text, "jerry.ini"));
    const std::string used = p.effective_ini();
    EXPECT_NE(used.find("x_pivot_l=0.05 0.2165 0;"), std::string::npos) << used;
    const auto again = wingbeat::io::Parameters::from_ini(wingbeat::io::IniFile::parse(used, "params_used.ini"));
    EXPECT_EQ(again.vector3("Insects", "x_pivot_r"), (std::array<double, 3>{0.05, -0.2165, 0.0}));
  }
  EXPECT_EQ(none.pivot_left, Vec3(0.05, 0.2165, 0.0));
  EXPECT_EQ(none.pivot_right, Vec3(0.05, -0.2165, 0.0));
  EXPECT_EQ(read("x_pivot_r=0.05 -0.2165 0.0;\n").pivot_right, Vec3(0.05, -0.2165, 0.0));
  try {
    read("x_pivot_l=0.05 0.3 0;\n");
    FAIL() << "other hinges were accepted";
  } catch (const wingbeat::io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x_pivot_l"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("BodyType=jerry fixes this hinge"), std::string::npos) << e.what();
  }
}
