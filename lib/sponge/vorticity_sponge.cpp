#include "sponge/vorticity_sponge.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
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

/// With a truncated transform only the modes inside the 2/3 ellipse reach û: each row's kx
/// stop where the rule starts removing (a monotone test in kx). Null: every kx of the box.
fft::BandTransform::KxCount kept_kx(const grid::Grid& g, const fft::Transform& fft) {
  if (!fft.pruned()) return nullptr;
  auto mask = std::make_shared<ops::DealiasMask>(g);  // the solver checked it is its own
  const int K_box = fft.pruned()->box().kx_count, ny = g.n(grid::Y), nz = g.n(grid::Z);
  return [mask, K_box, ny, nz](int y, int z) {
    const double q_row = mask->q_mode(grid::Y, grid::Grid::mode_number(y, ny)) +
                         mask->q_mode(grid::Z, grid::Grid::mode_number(z, nz));
    int K = 0;
    while (K < K_box && ops::DealiasMask::keeps(q_row + mask->q_mode(grid::X, K))) ++K;
    return K;
  };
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
      band_(g, layer_planes(g.n(grid::X), type, thickness), kept_modes(g, fft), 3, kept_kx(g, fft)) {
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

void VorticitySponge::fill_line(int zl, int y, const double* row, fft::Complex* line) const {
  const int L = band_.band_size();
  const std::vector<int>& xs = band_.band_x();
  const double k = -1.0 / c_sp_;
  const unsigned char* chi = chi_.data() + (static_cast<std::size_t>(zl) * g_.n(grid::Y) + y) * L;
  for (int b = 0; b < L; ++b) line[b] = chi[b] ? k * row[xs[b]] : 0.0;
}

void VorticitySponge::observe_vorticity_plane(int c, int zl, const double* plane) {
  // The plane is in cache: the layer's points cost no memory traffic here.
  const std::size_t row = static_cast<std::size_t>(g_.padded_nx());
  band_.gather_plane(c, zl, [&](int, int z, int y, fft::Complex* line) { fill_line(z, y, plane + y * row, line); });
  planes_seen_.fetch_add(1, std::memory_order_relaxed);
}

void VorticitySponge::observe_vorticity(const fft::VectorField&, const fft::VectorField& omega, double) {
  const int seen = planes_seen_.exchange(0), all = 3 * g_.z_count();
  if (seen == all) {
    band_.send();
    return;
  }
  if (seen != 0)
    throw std::logic_error("vorticity sponge: " + std::to_string(seen) + " of " + std::to_string(all) +
                           " vorticity planes were shown to it");
  // No planes shown (a caller that transforms ω itself): read them from ω.
  const std::size_t ahead = 8 * static_cast<std::size_t>(g_.padded_nx());
  const int L = band_.band_size();
  const std::vector<int>& xs = band_.band_x();
  band_.gather([&](int c, int zl, int y, fft::Complex* line) {
    const double* o = omega[c].real() + g_.physical_index(zl, y, 0);
    // The layer is a few cache lines at the end of each 1.5 kB row: without prefetching the
    // rows ahead, every line waits for memory (measured: the gather took 12 ms of a 176 ms step).
    for (int b = 0; b < L; b += 8) __builtin_prefetch(o + ahead + xs[b]);
    fill_line(zl, y, o, line);
  });
}

void VorticitySponge::add_spectral(const fft::VectorField&, fft::VectorField& nhat, double) {
  // ŵ_c(k) = (1/N) Σ_x w_c e^{−i k·x} for the modes the solver keeps (the band transform's),
  // then N̂ += i k × ŵ/|k|². Outside them ŵ is not needed: the solver discards those modes.
  const double* kx = g_.k(2).data();
  const double* kx2 = g_.k2(2).data();
  const double scale = 1.0 / static_cast<double>(g_.points());
  double* n[3] = {reinterpret_cast<double*>(nhat[0].spectral()), reinterpret_cast<double*>(nhat[1].spectral()),
                  reinterpret_cast<double*>(nhat[2].spectral())};
  const bool natural = g_.order() == grid::SpectralOrder::natural;
  band_.transform([&](int y_local, int z, int K, const double* re, const double* im) {
    const ops::SpectralRow r = natural ? ops::spectral_row(g_, z, y_local) : ops::spectral_row(g_, y_local, z);
    const double ky = r.ky, kz = r.kz, k2_row = r.ky2 + r.kz2;
    double* __restrict nx = n[0] + 2 * r.offset;
    double* __restrict ny = n[1] + 2 * r.offset;
    double* __restrict nz = n[2] + 2 * r.offset;
    const int first = k2_row == 0.0 && kx2[0] == 0.0 ? 1 : 0;  // the mean mode has no ψ̂
    // In real arithmetic (std::complex's products check for NaN and do not vectorize):
    // ψ̂ = scale ŵ/|k|², N̂ += i k × ψ̂, and i (a + ib) = −b + ia.
#pragma omp simd
    for (int i = first; i < K; ++i) {
      const double f = scale / (kx2[i] + k2_row);
      const double xr = f * re[i], xi = f * im[i], yr = f * re[K + i], yi = f * im[K + i], zr = f * re[2 * K + i],
                   zi = f * im[2 * K + i];
      nx[2 * i] -= ky * zi - kz * yi, nx[2 * i + 1] += ky * zr - kz * yr;
      ny[2 * i] -= kz * xi - kx[i] * zi, ny[2 * i + 1] += kz * xr - kx[i] * zr;
      nz[2 * i] -= kx[i] * yi - ky * xi, nz[2 * i + 1] += kx[i] * yr - ky * xr;
    }
  });
}

}  // namespace wingbeat::sponge
