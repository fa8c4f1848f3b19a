#include "operators/differential.hpp"

#include "operators/spectral_loop.hpp"

namespace wingbeat::ops {

namespace {
constexpr fft::Complex I{0.0, 1.0};
}

void curl(const grid::Grid& g, const VectorField& u, VectorField& out) {
  const auto& kx = g.k(2);
  const int nk = g.nkx();
  const fft::Complex *ux = u[0].spectral(), *uy = u[1].spectral(), *uz = u[2].spectral();
  fft::Complex *ox = out[0].spectral(), *oy = out[1].spectral(), *oz = out[2].spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const std::size_t j = r.offset + i;
      ox[j] = I * (r.ky * uz[j] - r.kz * uy[j]);
      oy[j] = I * (r.kz * ux[j] - kx[i] * uz[j]);
      oz[j] = I * (kx[i] * uy[j] - r.ky * ux[j]);
    }
  });
}

void curl_component(const grid::Grid& g, const VectorField& u, int c, Field& out) {
  const auto& kx = g.k(2);
  const int nk = g.nkx();
  const fft::Complex *ux = u[0].spectral(), *uy = u[1].spectral(), *uz = u[2].spectral();
  fft::Complex* o = out.spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const std::size_t j = r.offset + i;
      o[j] = c == 0 ? I * (r.ky * uz[j] - r.kz * uy[j]) : c == 1 ? I * (r.kz * ux[j] - kx[i] * uz[j])
                                                               : I * (kx[i] * uy[j] - r.ky * ux[j]);
    }
  });
}

void divergence(const grid::Grid& g, const VectorField& u, Field& out) {
  const auto& kx = g.k(2);
  const int nk = g.nkx();
  const fft::Complex *ux = u[0].spectral(), *uy = u[1].spectral(), *uz = u[2].spectral();
  fft::Complex* d = out.spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const std::size_t j = r.offset + i;
      d[j] = I * (kx[i] * ux[j] + r.ky * uy[j] + r.kz * uz[j]);
    }
  });
}

void derivative(const grid::Grid& g, const Field& f, int axis, Field& out) {
  const auto& kx = g.k(2);
  const int nk = g.nkx();
  const fft::Complex* s = f.spectral();
  fft::Complex* d = out.spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const double k = axis == 0 ? kx[i] : axis == 1 ? r.ky : r.kz;
      d[r.offset + i] = I * k * s[r.offset + i];
    }
  });
}

void gradient(const grid::Grid& g, const Field& f, VectorField& out) {
  const auto& kx = g.k(2);
  const int nk = g.nkx();
  const fft::Complex* s = f.spectral();
  fft::Complex *gx = out[0].spectral(), *gy = out[1].spectral(), *gz = out[2].spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const std::size_t j = r.offset + i;
      gx[j] = I * kx[i] * s[j];
      gy[j] = I * r.ky * s[j];
      gz[j] = I * r.kz * s[j];
    }
  });
}

void project_divergence_free(const grid::Grid& g, VectorField& u) {
  const auto& kx = g.k(2);
  const int nk = g.nkx();
  fft::Complex *ux = u[0].spectral(), *uy = u[1].spectral(), *uz = u[2].spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const double kk = kx[i] * kx[i] + r.ky * r.ky + r.kz * r.kz;
      if (kk == 0.0) continue;
      const std::size_t j = r.offset + i;
      const fft::Complex kdotu = (kx[i] * ux[j] + r.ky * uy[j] + r.kz * uz[j]) / kk;
      ux[j] -= kx[i] * kdotu;
      uy[j] -= r.ky * kdotu;
      uz[j] -= r.kz * kdotu;
    }
  });
}

void inverse_laplacian(const grid::Grid& g, Field& f) {
  const auto& kx2 = g.k2(2);
  const int nk = g.nkx();
  fft::Complex* s = f.spectral();
  for_each_row(g, [&](const SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const double kk = kx2[i] + r.ky2 + r.kz2;
      s[r.offset + i] = kk == 0.0 ? fft::Complex{0.0, 0.0} : -s[r.offset + i] / kk;
    }
  });
}

}  // namespace wingbeat::ops
