#include "insect/flapper_dickinson.hpp"

#include <cmath>
#include <numbers>

namespace wingbeat::insect {

const std::array<double, 29>& flapper_dickinson_alpha_sine() {
  static const std::array<double, 29> b = {
      48.23094285611071,     0.0, 10.224154661301371,    0.0, 2.1623763046726396,  0.0, 0.05049394424178093,
      0.0, -0.17550942623071494, 0.0, -0.06634193748204852, 0.0, -0.008925020495896451, 0.0,
      0.0011292567942149407, 0.0, 6.471071566666472e-4,  0.0, 1.0018757795834964e-4, 0.0, 3.0105550216312524e-6,
      0.0, -1.237567150768195e-6, 0.0, -1.988004402010933e-7, 0.0, -1.10165545174181e-8, 0.0, 2.4135650975460306e-10};
  return b;
}

const std::array<double, 31>& flapper_dickinson_phi_cosine() {
  static const std::array<double, 31> a = {
      63.24528806534019,     0.0, 5.753991800610726,     0.0, 1.3887974015525626,   0.0, 0.3889856512386744,
      0.0, 0.10577402496901325, 0.0, 0.026061339604144987, 0.0, 0.005623376646981709,  0.0,
      0.001042285996467963,  0.0, 1.639611509380189e-4,  0.0, 2.1716252827442023e-5, 0.0, 2.408190194815521e-6,
      0.0, 2.2268710288534648e-7, 0.0, 1.7118916093759426e-8, 0.0, 1.0914870312823793e-9, 0.0,
      5.76135101855556e-11,  0.0, 2.513944479978149e-12};
  return a;
}

namespace {

constexpr double kPi = std::numbers::pi;
double deg2rad(double deg) { return deg * kPi / 180.0; }  // FLUSI's order

class FlapperDickinson : public WingMotion {
 public:
  std::string name() const override { return "flapper_dickinson"; }
  WingAngles at(double t) const override {
    const double f = 2.0 * kPi;
    WingAngles w;
    // Sums in FLUSI's order, so the angles match its to the last digits.
    const auto& b = flapper_dickinson_alpha_sine();
    double alpha = 0.0, alpha_dt = 0.0;
    for (int i = 1; i <= 29; ++i) {
      const double arg = f * i * (t + kFlapperDickinsonAdvance);
      alpha += b[i - 1] * std::sin(arg);
      alpha_dt += f * i * b[i - 1] * std::cos(arg);
    }
    const double alpha_scale = (90.0 - 40.0) / 40.0;  // FLUSI's alphacdeg/40: 90° − α_Science
    w.alpha = deg2rad(alpha_scale * alpha), w.dalpha = deg2rad(alpha_scale * alpha_dt);
    const auto& a = flapper_dickinson_phi_cosine();
    double phi = 0.0, phi_dt = 0.0;
    for (int i = 1; i <= 31; ++i) {
      const double arg = f * i * t;
      phi += a[i - 1] * std::cos(arg);
      phi_dt += f * i * (-a[i - 1] * std::sin(arg));
    }
    const double phi_scale = 180.0 / 180.0;  // FLUSI's phicdeg/180
    w.phi = deg2rad(phi_scale * phi), w.dphi = deg2rad(phi_scale * phi_dt);
    return w;  // θ = 0
  }
};

}  // namespace

WingMotionPtr make_flapper_dickinson() { return std::make_shared<FlapperDickinson>(); }

}  // namespace wingbeat::insect
