#include "operators/dealias.hpp"

#include "operators/spectral_loop.hpp"

namespace wingbeat::ops {

namespace {
/// (m/t)² along axis a, as the mask computes it, so that box and mask agree exactly.
double q_of(const grid::Grid& g, grid::Axis a, int m) {
  const double t = (2.0 / 3.0) * (g.n(a) / 2 - 1);
  return (m / t) * (m / t);
}
/// Largest |m| <= n/2 the 2/3 rule keeps along axis a.
int largest_kept(const grid::Grid& g, grid::Axis a) {
  int m = 0;
  while (m + 1 <= g.n(a) / 2 && DealiasMask::keeps(q_of(g, a, m + 1))) ++m;
  return m;
}
}  // namespace

std::optional<fft::SpectralBox> dealias_box(const grid::Grid& g, bool enabled) {
  if (!enabled) return std::nullopt;
  return fft::SpectralBox{largest_kept(g, grid::X) + 1, largest_kept(g, grid::Y), largest_kept(g, grid::Z)};
}

double DealiasMask::q_mode(grid::Axis a, int m) const { return enabled_ ? q_of(g_, a, m) : 0.0; }

std::optional<fft::SpectralBox> DealiasMask::box() const { return dealias_box(g_, enabled_); }

DealiasMask::DealiasMask(const grid::Grid& g, bool enabled) : g_(g), enabled_(enabled) {
  for (int d = 0; d < 3; ++d) {
    const auto& m = g.m(d);
    q_[d].resize(m.size());
    for (std::size_t j = 0; j < m.size(); ++j) q_[d][j] = enabled ? q_of(g, g.spectral_axis(d), m[j]) : 0.0;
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
