#include "turbulence/forcing.hpp"

#include <cstdio>

#include "operators/diagnostics.hpp"
#include "operators/spectral_loop.hpp"
#include "turbulence/spectrum.hpp"

namespace wingbeat::turbulence {

HitForcing::HitForcing(const grid::Grid& g, ForcingParameters p) : g_(g), p_(p) {}

std::string HitForcing::name() const {
  char b[200];
  if (p_.type == ForcingType::kaneda)
    std::snprintf(b, sizeof b, "forcing kaneda (HIT, energy held: injection = current dissipation), %.4g <= |k| <= %.4g",
                  p_.kf - 0.5, p_.kf + p_.upper);
  else
    std::snprintf(b, sizeof b, "forcing machiels (HIT, injection eps = %.6g), %.4g <= |k| <= %.4g", p_.eps,
                  p_.kf - 0.5, p_.kf + p_.upper);
  return b;
}

void HitForcing::add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double) {
  const double lo = p_.kf - 0.5, hi = p_.kf + p_.upper;
  const double band = band_energy(g_, uhat, lo, hi);
  const double eps = p_.type == ForcingType::kaneda ? ops::dissipation(g_, uhat, p_.nu) : p_.eps;
  // An empty band (a field without energy there) cannot be forced: c = 0 rather than inf.
  factor_ = band > 0.0 ? eps / (2.0 * band) : 0.0;
  power_ = 2.0 * factor_ * band;
  if (factor_ == 0.0) return;
  const double lo2 = lo * lo, hi2 = hi * hi;
  const auto& kx2 = g_.k2(2);
  const int nk = g_.nkx();
  ops::for_each_row(g_, [&](const ops::SpectralRow& r) {
    for (int c = 0; c < 3; ++c) {
      const fft::Complex* u = uhat[c].spectral();
      fft::Complex* n = nhat[c].spectral();
      for (int i = 0; i < nk; ++i) {
        const double kk = kx2[i] + r.ky2 + r.kz2;
        if (kk >= lo2 && kk <= hi2 && kk > 0.0) n[r.offset + i] += factor_ * u[r.offset + i];
      }
    }
  });
}

}  // namespace wingbeat::turbulence
