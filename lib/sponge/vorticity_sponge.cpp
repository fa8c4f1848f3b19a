#include "sponge/vorticity_sponge.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "operators/dealias.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::sponge {

SpongeType parse_sponge_type(const std::string& s) {
  if (s == "xmin_xmax") return SpongeType::xmin_xmax;
  if (s == "outlet_x") return SpongeType::outlet_x;
  throw std::invalid_argument("sponge type '" + s + "' is unknown (allowed: xmin_xmax, outlet_x)");
}

namespace {

/// The x planes of the layer: the outlet's last `thickness`, and for xmin_xmax the first ones too.
std::vector<int> layer_planes(int nx, SpongeType type, int thickness) {
  std::vector<int> x;
  for (int i = 0; i < nx; ++i)
    if (i >= nx - thickness || (type == SpongeType::xmin_xmax && i <= thickness - 1)) x.push_back(i);
  return x;
}

fft::SpectralBox kept_modes(const grid::Grid& g, const fft::Transform& fft) {
  return fft.pruned() ? fft.pruned()->box() : fft::SpectralBox::everything(g);
}

int checked_thickness(const grid::Grid& g, int thickness, double c_sp) {
  if (!(c_sp > 0.0)) throw std::invalid_argument("eps_sponge must be > 0");
  if (thickness < 1 || thickness > g.n(grid::X)) throw std::invalid_argument("sponge thickness out of range");
  return thickness;
}

}  // namespace

VorticitySponge::VorticitySponge(const grid::Grid& g, const fft::Transform& fft, const penal::MaskStore* store,
                                 SpongeType type, int thickness, double c_sp)
    : g_(g), store_(store), type_(type), thickness_(checked_thickness(g, thickness, c_sp)), c_sp_(c_sp),
      band_(g, layer_planes(g.n(grid::X), type, thickness), kept_modes(g, fft), 3) {
  if (fft.pruned()) dealias_ = std::make_unique<ops::DealiasMask>(g);  // the solver checked it is its own
  refresh();
}

std::string VorticitySponge::name() const {
  char b[128];
  std::snprintf(b, sizeof b, "vorticity sponge %s, %d points, C_sp = %g",
                type_ == SpongeType::xmin_xmax ? "xmin_xmax" : "outlet_x", thickness_, c_sp_);
  return b;
}

void VorticitySponge::refresh() {
  const int ny = g_.n(grid::Y), L = band_.band_size();
  chi_.assign(static_cast<std::size_t>(g_.z_count()) * ny * L, 0);
  points_ = 0;
  for (int zl = 0; zl < g_.z_count(); ++zl)
    for (int y = 0; y < ny; ++y)
      for (int b = 0; b < L; ++b) {
        const int x = band_.band_x()[b];
        if (store_ && store_->chi_at(x, y, g_.z_begin() + zl) >= 1e-12) continue;
        chi_[(static_cast<std::size_t>(zl) * ny + y) * L + b] = 1;
        ++points_;
      }
}

void VorticitySponge::observe_vorticity(const fft::VectorField&, const fft::VectorField& omega, double) {
  const double k = -1.0 / c_sp_;
  const int ny = g_.n(grid::Y), L = band_.band_size();
  const std::vector<int>& xs = band_.band_x();
  const std::size_t ahead = 8 * static_cast<std::size_t>(g_.padded_nx());
  band_.gather([&](int c, int zl, int y, fft::Complex* line) {
    const double* o = omega[c].real() + g_.physical_index(zl, y, 0);
    // The layer is a few cache lines at the end of each 1.5 kB row: without prefetching the
    // rows ahead, every line waits for memory (measured: the gather took 12 ms of a 176 ms step).
    for (int b = 0; b < L; b += 8) __builtin_prefetch(o + ahead + xs[b]);
    const unsigned char* chi = chi_.data() + (static_cast<std::size_t>(zl) * ny + y) * L;
    for (int b = 0; b < L; ++b) line[b] = chi[b] ? k * o[xs[b]] : 0.0;
  });
}

void VorticitySponge::add_spectral(const fft::VectorField&, fft::VectorField& nhat, double) {
  // ŵ_c(k) = (1/N) Σ_b G_c(x_b, k_y, k_z) e^{−i k_x x_b} for the box's modes, then
  // N̂ += i k × ŵ/|k|². Outside the box ŵ is not needed: the solver discards those modes.
  const fft::SpectralBox& box = band_.box();
  const auto& kx = g_.k(2);
  const auto& kx2 = g_.k2(2);
  const int K_box = box.kx_count, L = band_.band_size(), nz = g_.n(grid::Z);
  const double* twr = band_.twiddle_re().data();
  const double* twi = band_.twiddle_im().data();
  const double scale = 1.0 / static_cast<double>(g_.points());
  const fft::Complex I{0.0, 1.0};
  fft::Complex *nx = nhat[0].spectral(), *ny = nhat[1].spectral(), *nz_hat = nhat[2].spectral();
  const bool natural = g_.order() == grid::SpectralOrder::natural;
  band_.for_each_row([&](int j, int a) {
    std::vector<double> re(3 * static_cast<std::size_t>(K_box)), im(3 * static_cast<std::size_t>(K_box));
    for (int b_z = 0; b_z < nz; ++b_z) {
      const ops::SpectralRow r = natural ? ops::spectral_row(g_, b_z, a) : ops::spectral_row(g_, a, b_z);
      if (std::abs(r.mz) > box.mz_max) continue;
      // Only the modes inside the 2/3 ellipse reach û: with a truncation box, the row's kx
      // stop where the rule starts removing (a monotone test in kx).
      int K = K_box;
      if (dealias_) {
        const double q_row = dealias_->q(0, r.a) + dealias_->q(1, r.b);
        K = 0;
        while (K < K_box && ops::DealiasMask::keeps(q_row + dealias_->q(2, K))) ++K;
        if (K == 0) continue;
      }
      const fft::Complex* g0 = band_.row(0, j, b_z);
      const fft::Complex* g1 = band_.row(1, j, b_z);
      const fft::Complex* g2 = band_.row(2, j, b_z);
      // Blocks of kx modes held in registers across the band's sum: two twiddle loads feed
      // twelve multiply-adds (three components, real and imaginary).
      constexpr int B = 16;
      for (int i0 = 0; i0 < K; i0 += B) {
        const int n = std::min(B, K - i0);
        double ar[3][B] = {}, ai[3][B] = {};
        for (int b = 0; b < L; ++b) {
          const double* tr = twr + static_cast<std::size_t>(b) * K_box + i0;
          const double* ti = twi + static_cast<std::size_t>(b) * K_box + i0;
          const double r0 = g0[b].real(), i0v = g0[b].imag(), r1 = g1[b].real(), i1 = g1[b].imag(),
                       r2 = g2[b].real(), i2 = g2[b].imag();
          if (n == B) {
#pragma omp simd
            for (int q = 0; q < B; ++q) {
              ar[0][q] += r0 * tr[q] - i0v * ti[q], ai[0][q] += r0 * ti[q] + i0v * tr[q];
              ar[1][q] += r1 * tr[q] - i1 * ti[q], ai[1][q] += r1 * ti[q] + i1 * tr[q];
              ar[2][q] += r2 * tr[q] - i2 * ti[q], ai[2][q] += r2 * ti[q] + i2 * tr[q];
            }
          } else {
            for (int q = 0; q < n; ++q) {
              ar[0][q] += r0 * tr[q] - i0v * ti[q], ai[0][q] += r0 * ti[q] + i0v * tr[q];
              ar[1][q] += r1 * tr[q] - i1 * ti[q], ai[1][q] += r1 * ti[q] + i1 * tr[q];
              ar[2][q] += r2 * tr[q] - i2 * ti[q], ai[2][q] += r2 * ti[q] + i2 * tr[q];
            }
          }
        }
        for (int c = 0; c < 3; ++c)
          for (int q = 0; q < n; ++q) re[c * K + i0 + q] = ar[c][q], im[c * K + i0 + q] = ai[c][q];
      }
      for (int i = 0; i < K; ++i) {
        const double kk = kx2[i] + r.ky2 + r.kz2;
        if (kk == 0.0) continue;
        const double f = scale / kk;
        const std::size_t m = r.offset + i;
        const fft::Complex px{f * re[i], f * im[i]}, py{f * re[K + i], f * im[K + i]},
            pz{f * re[2 * K + i], f * im[2 * K + i]};  // ψ̂ = ŵ/|k|²
        nx[m] += I * (r.ky * pz - r.kz * py);
        ny[m] += I * (r.kz * px - kx[i] * pz);
        nz_hat[m] += I * (kx[i] * py - r.ky * px);
      }
    }
  });
}

}  // namespace wingbeat::sponge
