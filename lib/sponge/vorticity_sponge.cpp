#include "sponge/vorticity_sponge.hpp"

#include <cstdio>
#include <stdexcept>

#include "operators/spectral_loop.hpp"

namespace wingbeat::sponge {

SpongeType parse_sponge_type(const std::string& s) {
  if (s == "xmin_xmax") return SpongeType::xmin_xmax;
  if (s == "outlet_x") return SpongeType::outlet_x;
  throw std::invalid_argument("sponge type '" + s + "' is unknown (allowed: xmin_xmax, outlet_x)");
}

VorticitySponge::VorticitySponge(const grid::Grid& g, const fft::Transform& fft, const penal::MaskStore* store,
                                 SpongeType type, int thickness, double c_sp)
    : g_(g), fft_(fft), store_(store), type_(type), thickness_(thickness), c_sp_(c_sp),
      w_(fft::make_vector_field(g)) {
  if (!(c_sp > 0.0)) throw std::invalid_argument("eps_sponge must be > 0");
  if (thickness < 1 || thickness > g.n(grid::X)) throw std::invalid_argument("sponge thickness out of range");
  refresh();
}

std::string VorticitySponge::name() const {
  char b[128];
  std::snprintf(b, sizeof b, "vorticity sponge %s, %d points, C_sp = %g",
                type_ == SpongeType::xmin_xmax ? "xmin_xmax" : "outlet_x", thickness_, c_sp_);
  return b;
}

void VorticitySponge::refresh() {
  points_.clear();
  const int nx = g_.n(grid::X);
  for (int zl = 0; zl < g_.z_count(); ++zl)
    for (int y = 0; y < g_.n(grid::Y); ++y)
      for (int x = 0; x < nx; ++x) {
        const bool outlet = x >= nx - thickness_;
        const bool inlet = type_ == SpongeType::xmin_xmax && x <= thickness_ - 1;
        if (!outlet && !inlet) continue;
        if (store_ && store_->chi_at(x, y, g_.z_begin() + zl) >= 1e-12) continue;
        points_.push_back(g_.physical_index(zl, y, x));
      }
}

void VorticitySponge::observe_vorticity(const fft::VectorField&, const fft::VectorField& omega, double) {
  const double k = -1.0 / c_sp_;
  for (int c = 0; c < 3; ++c) {
    w_[c].fill_zero();
    double* w = w_[c].real();
    const double* o = omega[c].real();
    for (std::size_t p : points_) w[p] = k * o[p];
  }
  fft_.forward(w_);
}

void VorticitySponge::add_spectral(const fft::VectorField&, fft::VectorField& nhat, double) {
  const auto& kx = g_.k(2);
  const auto& kx2 = g_.k2(2);
  const int nk = g_.nkx();
  const fft::Complex I{0.0, 1.0};
  const fft::Complex *wx = w_[0].spectral(), *wy = w_[1].spectral(), *wz = w_[2].spectral();
  fft::Complex *nx = nhat[0].spectral(), *ny = nhat[1].spectral(), *nz = nhat[2].spectral();
  ops::for_each_row(g_, [&](const ops::SpectralRow& r) {
    for (int i = 0; i < nk; ++i) {
      const double kk = kx2[i] + r.ky2 + r.kz2;
      if (kk == 0.0) continue;
      const std::size_t j = r.offset + i;
      const fft::Complex px = wx[j] / kk, py = wy[j] / kk, pz = wz[j] / kk;  // ψ̂ = ŵ/|k|²
      nx[j] += I * (r.ky * pz - r.kz * py);
      ny[j] += I * (r.kz * px - kx[i] * pz);
      nz[j] += I * (kx[i] * py - r.ky * px);
    }
  });
}

}  // namespace wingbeat::sponge
