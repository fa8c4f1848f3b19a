#include "turbulence/precursor_plan.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace wingbeat::turbulence {

namespace {

constexpr double kIntegralTimesKf = 1.38;  // Λ k_f in the 2π box: the project's 64³ kaneda run
constexpr double kDsyA = 0.2, kDsyB = 92.0;  // Donzis, Sreenivasan & Yeung (2005)

/// Rounds up to two significant digits (a readable save interval that is at least what was asked).
double round_up_2(double v) {
  const double scale = std::pow(10.0, std::floor(std::log10(v)) - 1.0);
  return std::ceil(v / scale) * scale;
}

}  // namespace

double dissipation_coefficient(double re_lambda) {
  return kDsyA * (1.0 + std::sqrt(1.0 + (kDsyB / re_lambda) * (kDsyB / re_lambda)));
}

HitStatistics statistics_from_moments(double energy, double dissipation, double integral, double nu, int n, double box) {
  HitStatistics s;
  s.energy = energy;
  s.dissipation = dissipation;
  s.u_rms = std::sqrt(2.0 * energy / 3.0);
  s.integral = integral;
  s.taylor = std::sqrt(15.0 * nu * s.u_rms * s.u_rms / dissipation);
  s.kolmogorov = std::pow(nu * nu * nu / dissipation, 0.25);
  s.turnover = integral / s.u_rms;
  s.re_lambda = s.u_rms * s.taylor / nu;
  s.kmax_eta = (2.0 / 3.0) * (n / 2 - 1) * (2.0 * std::numbers::pi / box) * s.kolmogorov;
  return s;
}

PrecursorPlan plan_precursor(const InflowTarget& t) {
  if (!(t.intensity > 0) || !(t.integral > 0) || !(t.u_inf > 0) || !(t.nu > 0) || !(t.box > 0))
    throw std::invalid_argument("I, Lambda, u-inf, nu and L must be > 0");
  if (t.n < 16 || t.n % 2 != 0) throw std::invalid_argument("n must be even and >= 16");
  PrecursorPlan p;
  const double two_pi = 2.0 * std::numbers::pi;
  p.length_scale = t.box / two_pi;
  const double u_t = t.intensity * t.u_inf;  // u_rms in insect units
  p.rescale = u_t;                            // precursor u_rms = 1
  double lambda_hit = t.integral / p.length_scale;
  if (lambda_hit > kIntegralTimesKf) lambda_hit = kIntegralTimesKf, p.integral_capped = true;
  p.kf = kIntegralTimesKf / lambda_hit;
  // Dynamic similarity: Re_λ = u λ/ν is the same in both unit systems when ν_hit = ν L_hit U_hit / (L U).
  p.nu = t.nu / (p.length_scale * p.rescale);
  const double u_hit = 1.0;
  double re = 100.0;
  for (int it = 0; it < 200; ++it) re = std::sqrt(15.0 * u_hit * lambda_hit / (dissipation_coefficient(re) * p.nu));
  p.c_epsilon = dissipation_coefficient(re);
  const double eps_hit = p.c_epsilon * u_hit * u_hit * u_hit / lambda_hit;
  p.precursor = statistics_from_moments(p.energy, eps_hit, lambda_hit, p.nu, t.n, two_pi);
  // Insect units: lengths × ℓ, velocities × S, so ε × S³/ℓ, ν × S ℓ (= the tunnel's ν).
  const double S = p.rescale, l = p.length_scale;
  p.insect = statistics_from_moments(p.energy * S * S, eps_hit * S * S * S / l, lambda_hit * l, t.nu, t.n, t.box);
  return p;
}

std::string precursor_parameter_file(const InflowTarget& t, const PrecursorPlan& p, int saves, double saves_apart) {
  const double t0 = p.precursor.turnover;
  const double tsave = round_up_2(saves_apart * t0);
  const double tmax = tsave * (saves + 1);  // the first save is the end of the spin-up
  char text[4096];
  std::snprintf(text, sizeof text,
                "; HIT precursor planned by `wingbeat post hit-plan --I %g --Lambda %g --u-inf %g --nu %g --n %d --L %g`\n"
                "; for the inflow I = %g, Lambda = %g R at the tunnel's nu = %g (docs/guide/hit_precursor.md).\n"
                "; Model expectation in these units: T0 = %.4g, Re_lambda = %.4g, kmax*eta = %.3g; rescaled by\n"
                "; [TurbulentInlet] rescale=%.6g into a %g R box. Fields every %g (>= %g T0) after a spin-up of as\n"
                "; long; measure them with `wingbeat post turbulence`.\n"
                "[Resolution]\nnx=%d;\nny=%d;\nnz=%d;\n\n"
                "[Geometry]\nxl=6.283185307179586;\nyl=6.283185307179586;\nzl=6.283185307179586;\n\n"
                "[Time]\nTmax=%g;\nCFL=0.3;\nintelligent_dt=yes;\n\n"
                "[ReynoldsNumber]\nnu=%.6g;\n\n"
                "[InitialCondition]\ninicond=turbulence_rogallo;\nomega1=%g;\nseed=2019;\n\n"
                "[Forcing]\nforcing_type=kaneda;\nkf=%.4g;\nkf_upper=1.5;\n\n"
                "[Saving]\ntsave=%g;\ntintegral=%g;\niSaveVelocity=1;\nfield_precision=double;\nit_log=500;\n",
                t.intensity, t.integral, t.u_inf, t.nu, t.n, t.box, t.intensity, t.integral, t.nu, t0,
                p.precursor.re_lambda, p.precursor.kmax_eta, p.rescale, t.box, tsave, saves_apart, t.n, t.n, t.n,
                tmax, p.nu, p.energy, p.kf, tsave, round_up_2(t0 / 20.0));
  return text;
}

}  // namespace wingbeat::turbulence
