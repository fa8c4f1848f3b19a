#include "sponge/vorticity_sponge.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <stdexcept>
#include <utility>
#include <vector>

#include "operators/dealias.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::sponge {

SpongeType parse_sponge_type(const std::string& s) {
  if (s == "xmin_xmax") return SpongeType::xmin_xmax;
  if (s == "outlet_x") return SpongeType::outlet_x;
  if (s == "cavity") return SpongeType::cavity;
  throw std::invalid_argument("sponge type '" + s + "' is unknown (allowed: xmin_xmax, outlet_x, cavity)");
}

const char* sponge_type_name(SpongeType type) {
  switch (type) {
    case SpongeType::xmin_xmax: return "xmin_xmax";
    case SpongeType::outlet_x: return "outlet_x";
    case SpongeType::cavity: return "cavity";
  }
  return "?";
}

namespace {

constexpr double kSolid = 1e-12;  // FLUSI: no sponge where mask >= 1e-12

/// The x indices of the x layers: the outlet's last `thickness`, for xmin_xmax and the cavity
/// the first ones too; none for a cavity with nx <= 4 (FLUSI: "skip this direction for 2D runs").
std::vector<int> x_layer(int nx, SpongeType type, int thickness) {
  std::vector<int> x;
  if (type == SpongeType::cavity && nx <= 4) return x;
  for (int i = 0; i < nx; ++i)
    if (i >= nx - thickness || (type != SpongeType::outlet_x && i <= thickness - 1)) x.push_back(i);
  return x;
}

/// FLUSI's frame rule along y or z: index <= t − 1 or >= n − t.
std::vector<unsigned char> face_layers(int n, int thickness) {
  std::vector<unsigned char> in(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) in[i] = i <= thickness - 1 || i >= n - thickness;
  return in;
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

/// Whether any index of [start, start + extent) (periodic on n points) is flagged.
template <class Flagged>
bool any_in(int start, int extent, int n, Flagged&& flagged) {
  for (int d = 0; d < extent; ++d)
    if (flagged(((start + d) % n + n) % n)) return true;
  return false;
}

}  // namespace

VorticitySponge::VorticitySponge(const grid::Grid& g, const fft::Transform& fft, const penal::MaskStore* store,
                                 SpongeType type, int thickness, double c_sp)
    : g_(g), fft_(fft), store_(store), type_(type), thickness_(checked_thickness(g, thickness, c_sp)), c_sp_(c_sp) {
  const int nx = g.n(grid::X), ny = g.n(grid::Y);
  const std::vector<int> xs = x_layer(nx, type, thickness);
  x_slot_.assign(static_cast<std::size_t>(nx), -1);
  for (std::size_t b = 0; b < xs.size(); ++b) x_slot_[xs[b]] = static_cast<int>(b);
  if (type == SpongeType::cavity) {
    y_in_ = face_layers(ny, thickness);
    z_in_ = face_layers(g.n(grid::Z), thickness);
    w_ = fft::make_vector_field(g);
    rows_ = ops::box_rows(g, fft.pruned() ? &fft.pruned()->box() : nullptr);
  } else {
    band_ = std::make_unique<fft::BandTransform>(g, xs, kept_modes(g, fft), 3, kept_kx(g, fft));
  }
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int y = 0; y < ny; ++y) {
      const bool whole_row = type == SpongeType::cavity && (z_in_[g.z_begin() + zl] || y_in_[y]);
      layer_points_ += whole_row ? static_cast<std::size_t>(nx) : xs.size();
    }
  refresh();
}

std::string VorticitySponge::name() const {
  char b[128];
  std::snprintf(b, sizeof b, "vorticity sponge %s, %d points, C_sp = %g", sponge_type_name(type_), thickness_, c_sp_);
  return b;
}

bool VorticitySponge::region_meets_layer(const penal::MaskRegion& r) const {
  const auto& s = r.start();
  const auto& e = r.extent();
  if (any_in(s[0], e[0], g_.n(grid::X), [&](int i) { return x_slot_[i] >= 0; })) return true;
  if (type_ != SpongeType::cavity) return false;
  return any_in(s[1], e[1], g_.n(grid::Y), [&](int j) { return y_in_[j] != 0; }) ||
         any_in(s[2], e[2], g_.n(grid::Z), [&](int k) { return z_in_[k] != 0; });
}

void VorticitySponge::refresh() {
  // The solid points of the layer, as (local row, x slot or x): usually none, or the few where a
  // solid (the inlet, an insect) reaches into the layer.
  const int ny = g_.n(grid::Y), z0 = g_.z_begin();
  const bool cavity = type_ == SpongeType::cavity;
  std::vector<std::pair<std::size_t, int>> solid;
  if (store_)
    for (const penal::MaskRegion& r : store_->regions()) {
      if (!region_meets_layer(r)) continue;
      r.for_each_solid_point([&](std::size_t k, std::size_t, int i, int j, int kz) {
        if (r.chi(k) < kSolid) return;
        const bool in = x_slot_[i] >= 0 || (cavity && (y_in_[j] || z_in_[kz]));
        if (in) solid.emplace_back(static_cast<std::size_t>(kz - z0) * ny + j, cavity ? i : x_slot_[i]);
      });
    }
  // Regions may share points (FLUSI's max rule): a point is solid once.
  std::sort(solid.begin(), solid.end());
  solid.erase(std::unique(solid.begin(), solid.end()), solid.end());
  const std::size_t rows = static_cast<std::size_t>(g_.z_count()) * ny;
  skip_begin_.assign(rows + 1, 0);
  skip_.resize(solid.size());
  for (std::size_t n = 0; n < solid.size(); ++n) {
    ++skip_begin_[solid[n].first + 1];
    skip_[n] = solid[n].second;
  }
  for (std::size_t r = 0; r < rows; ++r) skip_begin_[r + 1] += skip_begin_[r];
  points_ = layer_points_ - solid.size();
}

void VorticitySponge::fill_band_line(int zl, int y, const double* row, fft::Complex* line) const {
  const int L = band_->band_size();
  const std::vector<int>& xs = band_->band_x();
  const double k = -1.0 / c_sp_;
  for (int b = 0; b < L; ++b) line[b] = k * row[xs[b]];
  const std::size_t r = static_cast<std::size_t>(zl) * g_.n(grid::Y) + y;
  for (std::size_t s = skip_begin_[r]; s < skip_begin_[r + 1]; ++s) line[skip_[s]] = 0.0;
}

void VorticitySponge::fill_full_plane(int c, int zl, const double* plane) {
  const int nx = g_.n(grid::X), ny = g_.n(grid::Y);
  const std::size_t P = static_cast<std::size_t>(g_.padded_nx());
  // The x layers are the row's two ends: [0, lo) and [hi, nx).
  const bool x_layers = x_slot_[0] >= 0;
  const int lo = x_layers ? std::min(thickness_, nx) : 0, hi = x_layers ? std::max(nx - thickness_, lo) : nx;
  const double k = -1.0 / c_sp_;
  const bool z_face = z_in_[g_.z_begin() + zl] != 0;
  double* out = w_[c].real() + g_.physical_index(zl, 0, 0);
  for (int y = 0; y < ny; ++y) {
    const double* __restrict src = plane + y * P;
    double* __restrict dst = out + y * P;
    if (z_face || y_in_[y]) {
      for (int x = 0; x < nx; ++x) dst[x] = k * src[x];
    } else {
      for (int x = 0; x < lo; ++x) dst[x] = k * src[x];
      for (int x = lo; x < hi; ++x) dst[x] = 0.0;
      for (int x = hi; x < nx; ++x) dst[x] = k * src[x];
    }
    const std::size_t r = static_cast<std::size_t>(zl) * ny + y;
    for (std::size_t s = skip_begin_[r]; s < skip_begin_[r + 1]; ++s) dst[skip_[s]] = 0.0;
  }
}

void VorticitySponge::observe_vorticity_plane(int c, int zl, const double* plane) {
  // The plane is in cache: the layer's points cost no memory traffic here.
  if (band_) {
    const std::size_t row = static_cast<std::size_t>(g_.padded_nx());
    band_->gather_plane(c, zl, [&](int, int z, int y, fft::Complex* line) { fill_band_line(z, y, plane + y * row, line); });
  } else {
    fill_full_plane(c, zl, plane);
  }
  planes_seen_.fetch_add(1, std::memory_order_relaxed);
}

void VorticitySponge::observe_vorticity(const fft::VectorField&, const fft::VectorField& omega, double) {
  const int seen = planes_seen_.exchange(0), all = 3 * g_.z_count();
  if (seen == all) {
    if (band_) band_->send();
    return;
  }
  if (seen != 0)
    throw std::logic_error("vorticity sponge: " + std::to_string(seen) + " of " + std::to_string(all) +
                           " vorticity planes were shown to it");
  // No planes shown (a caller that transforms ω itself): read them from ω.
  if (!band_) {
    for (int c = 0; c < 3; ++c)
      for (int zl = 0; zl < g_.z_count(); ++zl) fill_full_plane(c, zl, omega[c].real() + g_.physical_index(zl, 0, 0));
    return;
  }
  const std::size_t ahead = 8 * static_cast<std::size_t>(g_.padded_nx());
  const int L = band_->band_size();
  const std::vector<int>& xs = band_->band_x();
  band_->gather([&](int c, int zl, int y, fft::Complex* line) {
    const double* o = omega[c].real() + g_.physical_index(zl, y, 0);
    // The layer is a few cache lines at the end of each 1.5 kB row: without prefetching the
    // rows ahead, every line waits for memory (measured: the gather took 12 ms of a 176 ms step).
    for (int b = 0; b < L; b += 8) __builtin_prefetch(o + ahead + xs[b]);
    fill_band_line(zl, y, o, line);
  });
}

namespace {

/// N̂ += i k × ψ̂ with ψ̂ = scale ŵ/|k|² along one row of modes i in [first, K): component c of
/// ŵ at mode i is re[c][Stride i] + i im[c][Stride i]. In real arithmetic (std::complex's
/// products check for NaN and do not vectorize), with i (a + ib) = −b + ia.
template <int Stride>
void add_curl_row(const ops::SpectralRow& r, double* const n[3], const double* kx, const double* kx2, int K,
                  double scale, const double* const re[3], const double* const im[3]) {
  const double ky = r.ky, kz = r.kz, k2_row = r.ky2 + r.kz2;
  double* __restrict nx = n[0] + 2 * r.offset;
  double* __restrict ny = n[1] + 2 * r.offset;
  double* __restrict nz = n[2] + 2 * r.offset;
  const int first = k2_row == 0.0 && kx2[0] == 0.0 ? 1 : 0;  // the mean mode has no ψ̂
#pragma omp simd
  for (int i = first; i < K; ++i) {
    const double f = scale / (kx2[i] + k2_row);
    const std::size_t j = static_cast<std::size_t>(Stride) * i;
    const double xr = f * re[0][j], xi = f * im[0][j], yr = f * re[1][j], yi = f * im[1][j], zr = f * re[2][j],
                 zi = f * im[2][j];
    nx[2 * i] -= ky * zi - kz * yi, nx[2 * i + 1] += ky * zr - kz * yr;
    ny[2 * i] -= kz * xi - kx[i] * zi, ny[2 * i + 1] += kz * xr - kx[i] * zr;
    nz[2 * i] -= kx[i] * yi - ky * xi, nz[2 * i + 1] += kx[i] * yr - ky * xr;
  }
}

}  // namespace

void VorticitySponge::add_spectral(const fft::VectorField&, fft::VectorField& nhat, double) {
  if (band_)
    add_band_curl(nhat);
  else
    add_full_curl(nhat);
}

void VorticitySponge::add_band_curl(fft::VectorField& nhat) {
  // ŵ_c(k) = (1/N) Σ_x w_c e^{−i k·x} for the modes the solver keeps (the band transform's),
  // then N̂ += i k × ŵ/|k|². Outside them ŵ is not needed: the solver discards those modes.
  const double* kx = g_.k(2).data();
  const double* kx2 = g_.k2(2).data();
  const double scale = 1.0 / static_cast<double>(g_.points());
  double* const n[3] = {reinterpret_cast<double*>(nhat[0].spectral()), reinterpret_cast<double*>(nhat[1].spectral()),
                        reinterpret_cast<double*>(nhat[2].spectral())};
  const bool natural = g_.order() == grid::SpectralOrder::natural;
  band_->transform([&](int y_local, int z, int K, const double* re, const double* im) {
    const ops::SpectralRow r = natural ? ops::spectral_row(g_, z, y_local) : ops::spectral_row(g_, y_local, z);
    const double* const res[3] = {re, re + K, re + 2 * K};
    const double* const ims[3] = {im, im + K, im + 2 * K};
    add_curl_row<1>(r, n, kx, kx2, K, scale, res, ims);
  });
}

void VorticitySponge::add_full_curl(fft::VectorField& nhat) {
  // FLUSI's way: ŵ is the (normalized) forward transform of w, on the modes the solver keeps.
  fft_.forward_truncated(w_);
  const double* kx = g_.k(2).data();
  const double* kx2 = g_.k2(2).data();
  double* const n[3] = {reinterpret_cast<double*>(nhat[0].spectral()), reinterpret_cast<double*>(nhat[1].spectral()),
                        reinterpret_cast<double*>(nhat[2].spectral())};
  const double* w[3] = {reinterpret_cast<const double*>(w_[0].spectral()),
                        reinterpret_cast<const double*>(w_[1].spectral()),
                        reinterpret_cast<const double*>(w_[2].spectral())};
  ops::for_each_row(g_, rows_, [&](const ops::SpectralRow& r) {
    const double* const re[3] = {w[0] + 2 * r.offset, w[1] + 2 * r.offset, w[2] + 2 * r.offset};
    const double* const im[3] = {re[0] + 1, re[1] + 1, re[2] + 1};
    add_curl_row<2>(r, n, kx, kx2, rows_.nk, 1.0, re, im);
  });
}

}  // namespace wingbeat::sponge
