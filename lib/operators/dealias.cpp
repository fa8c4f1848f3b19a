#include "operators/dealias.hpp"

#include "operators/spectral_loop.hpp"

namespace wingbeat::ops {

DealiasMask::DealiasMask(const grid::Grid& g, bool enabled) : g_(g), enabled_(enabled) {
  for (int d = 0; d < 3; ++d) {
    const int n = g.n(g.spectral_axis(d));
    const double t = (2.0 / 3.0) * (n / 2 - 1);
    const auto& m = g.m(d);
    q_[d].resize(m.size());
    for (std::size_t j = 0; j < m.size(); ++j) q_[d][j] = enabled ? (m[j] / t) * (m[j] / t) : 0.0;
  }
}

void DealiasMask::apply(fft::Field& f) const {
  if (!enabled_) return;
  const int nk = g_.nkx();
  const auto& qx = q_[2];
  fft::Complex* s = f.spectral();
  for_each_row(g_, [&](const SpectralRow& r) {
    const double qrow = q_[0][r.a] + q_[1][r.b];
    for (int i = 0; i < nk; ++i)
      if (!keeps(qrow + qx[i])) s[r.offset + i] = 0.0;
  });
}

void DealiasMask::apply(fft::VectorField& v) const {
  for (auto& f : v) apply(f);
}

}  // namespace wingbeat::ops
