#include "insect/drosophila.hpp"

#include <cmath>
#include <numbers>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

namespace {

using penal::smooth_step;

// FLUSI writes the fruit fly's wing coefficients as single-precision literals (no d0): keep
// their rounding, as FLUSI's double variables hold them.
constexpr double f(float v) { return static_cast<double>(v); }

}  // namespace

double drosophila_maeda_trunk(const Vec3& p, double h, double safety) {
  const double x = p[0], y = p[1], z = p[2];
  const double rbc = 0.9464435146443515, th1 = 112.0 * std::numbers::pi / 180.0, th2 = 53.0 * std::numbers::pi / 180.0;
  const double x0 = -0.24476987447698745, z0 = -0.9301255230125524;
  const double s = (std::atan2(z - z0, -(x - x0)) - th1) / (th2 - th1);
  if (s < -safety || s > 1.075 + safety) return 0.0;
  const double d = std::sqrt((x - x0) * (x - x0) + (z - z0) * (z - z0));
  const double xcs = x0 + (x - x0) * rbc / d, zcs = z0 + (z - z0) * rbc / d;
  double s1 = 1.0 - (s + 0.08 * std::tanh(30.0 * s)) / (1.0 + 0.08 * std::tanh(30.0));
  s1 = (s1 + 0.04 * std::tanh(60.0 * s1)) / (1.0 + 0.04 * std::tanh(60.0));
  s1 = std::sin(1.2 * s1) / std::sin(1.2);
  s1 = std::copysign(std::pow(std::abs(s1), 1.25), s1);
  const double x1 = 1.075 * s1;
  double R0 = 0.0;
  if (x1 < 0.6333) R0 = std::max(-1.2990 * x1 * x1 + 0.9490 * x1 + 0.0267, 0.0);         // abdomen
  else if (x1 <= 1.075) R0 = std::max(-2.1667 * x1 * x1 + 3.4661 * x1 - 1.2194, 0.0);  // thorax
  R0 = 0.8158996 * (1.0 + 0.6 * (1.0 - s) * (1.0 - s)) * R0;
  const double R = std::sqrt((x - xcs) * (x - xcs) + y * y + (z - zcs) * (z - zcs));
  return (R < R0 + safety && R0 > 0.0) ? smooth_step(R, R0, h) : 0.0;
}

double drosophila_maeda_head(const Vec3& p, double h, double safety) {
  const double xh = 0.17, zh = -0.1, dxh = 0.5 * 0.185, dzh = 0.5 * 0.27;
  if (std::abs(p[1]) > dzh + safety || std::abs(p[2] - zh) > dzh + safety || std::abs(p[0] - xh) >= dxh + safety)
    return 0.0;
  const double q = (p[0] - xh) / dxh;
  if (q * q > 1.0) return 0.0;
  const double R = std::sqrt(p[1] * p[1] + (p[2] - zh) * (p[2] - zh)), R0 = dzh * std::sqrt(1.0 - q * q);
  return R < R0 + safety ? smooth_step(R, R0, h) : 0.0;
}

namespace {

class MaedaBody : public BodyShape {
 public:
  std::string name() const override { return "drosophila_maeda"; }
  double chi(const Vec3& x, const DrawScale& s) const override { return drosophila_maeda_body(x, s.h, s.safety); }
  // R0 + the arc's distance from x_c peaks at 0.862 R near the tail (s = 0.977; sampled at
  // 1e-5 in s); χ > 0 within that + h (test_insect_shapes checks it), the margins the insect adds.
  double extent(const DrawScale&) const override { return 0.87; }
};

}  // namespace

double drosophila_maeda_body(const Vec3& x, double h, double safety) {
  return std::max(drosophila_maeda_trunk(x, h, safety), drosophila_maeda_head(x, h, safety));
}

BodyShapePtr make_drosophila_maeda_body() { return std::make_shared<MaedaBody>(); }

const FourierWing& drosophila_wing() {
  static const FourierWing w = [] {
    FourierOutline o;
    o.a0 = f(0.5140278f);
    o.a = {f(0.1276258f),  f(-0.1189758f), f(-0.0389458f), f(0.0525938f),  f(0.0151538f),  f(-0.0247938f),
           f(-0.0039188f), f(0.0104848f),  f(-0.0030638f), f(-0.0064578f), f(0.0042208f),  f(0.0043248f),
           f(-0.0026878f), f(-0.0021458f), f(0.0017688f),  f(0.0006398f),  f(-0.0013538f), f(-0.0002038f),
           f(0.0009738f),  f(0.0002508f),  f(-0.0003548f), f(-0.0003668f), f(-0.0002798f), f(0.0000568f),
           f(0.0003358f),  f(0.0001408f),  f(-0.0002208f), f(0.0000028f),  f(0.0004348f),  f(0.0001218f),
           f(-0.0006458f), f(-0.0003498f), f(0.0007168f),  f(0.0003288f),  f(-0.0007078f), f(-0.0001368f),
           f(0.0007828f),  f(0.0001458f),  f(-0.0007078f), f(-0.0001358f)};
    o.b = {f(-0.1072518f), f(-0.0449318f), f(0.0296558f),  f(0.0265668f),  f(-0.0043988f), f(-0.0113218f),
           f(-0.0003278f), f(0.0075028f),  f(0.0013598f),  f(-0.0057338f), f(-0.0021228f), f(0.0036178f),
           f(0.0013328f),  f(-0.0024128f), f(-0.0007688f), f(0.0011478f),  f(0.0003158f),  f(-0.0005528f),
           f(0.0000458f),  f(0.0003768f),  f(0.0002558f),  f(0.0000168f),  f(-0.0006018f), f(-0.0006338f),
           f(0.0001718f),  f(0.0007758f),  f(0.0001328f),  f(-0.0005888f), f(-0.0001088f), f(0.0006298f),
           f(0.0000318f),  f(-0.0008668f), f(-0.0000478f), f(0.0009048f),  f(0.0001198f),  f(-0.0008248f),
           f(-0.0000788f), f(0.0007028f),  f(-0.0000118f), f(-0.0006608f)};
    const double xroot = f(0.1122f), yroot = f(-0.0157f);  // the wing's root point
    o.xc = f(-0.1206f) + xroot, o.yc = f(0.3619f) + yroot;  // centre of the polar outline
    return FourierWing("drosophila", o);
  }();
  return w;
}

const FourierWing& drosophila_maeda_wing() {
  static const FourierWing w = [] {
    FourierOutline o;
    o.a0 = f(0.585432698694358f);
    o.a = {f(0.113400475583443f),    f(-0.0862823485047213f),  f(-0.0346234482214816f), f(0.0237625254732323f),
           f(0.00902498439287132f),  f(-0.0158926757445186f),  f(-0.00549384372979449f), f(0.0114928668063701f),
           f(0.00431222381497978f),  f(-0.00951270119733201f), f(-0.00484045133879639f), f(0.00706223174320460f),
           f(0.00473736389439926f),  f(-0.00449539769983697f), f(-0.00418487169011745f), f(0.00320520052884641f),
           f(0.00355631891057573f),  f(-0.00183155403463614f), f(-0.00191680264797099f), f(0.00144768631289857f),
           f(0.00135580122365068f),  f(-0.000579638217642394f), f(-0.000818378434108882f), f(0.000132570375969864f),
           f(0.000683325977327827f)};
    o.b = {f(0.0939265226506824f),   f(0.0486063180327962f),   f(-0.0206591129298861f),  f(-0.0136085709392758f),
           f(0.0118575265347540f),   f(0.00604510770670991f),  f(-0.0110263907282936f),  f(-0.00636979352727611f),
           f(0.00786779216718321f),  f(0.00390493804324433f),  f(-0.00797763174406198f), f(-0.00450123591642554f),
           f(0.00445099872769504f),  f(0.00387237248613979f),  f(-0.00305464314668877f), f(-0.00398381251524846f),
           f(0.00144450353105449f),  f(0.00257445316700965f),  f(-0.00104247508055041f), f(-0.00167946127380679f),
           f(0.000577428923826108f), f(0.00114016779684690f),  f(-2.63209684213992e-05f), f(-0.000753899380930065f),
           f(-0.000294894042986087f)};
    o.xc = f(0.0473f);  // FLUSI: shifted towards the trailing edge to 1/4 of the root chord
    o.yc = f(0.702f);
    return FourierWing("drosophila_maeda", o);
  }();
  return w;
}

WingShapePtr make_drosophila_wing() { return std::shared_ptr<const WingShape>(&drosophila_wing(), [](const WingShape*) {}); }
WingShapePtr make_drosophila_maeda_wing() {
  return std::shared_ptr<const WingShape>(&drosophila_maeda_wing(), [](const WingShape*) {});
}

}  // namespace wingbeat::insect
