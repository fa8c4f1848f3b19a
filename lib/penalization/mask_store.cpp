#include "penalization/mask_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wingbeat::penal {

namespace {
int wrap(int i, int n) { return ((i % n) + n) % n; }
/// Offset of global index i from a wrapped start s, in [0, n).
int offset(int i, int s, int n) { return wrap(i - s, n); }
}  // namespace

MaskRegion::MaskRegion(const grid::Grid& g, std::string name, std::array<int, 3> start, std::array<int, 3> extent)
    : g_(g), name_(std::move(name)), start_(start), extent_(extent) {
  for (int a = 0; a < 3; ++a) extent_[a] = std::clamp(extent_[a], 0, g.n(grid::Axis(a)));
  locate(start);
}

void MaskRegion::move_to(std::array<int, 3> start) {
  std::array<int, 3> wrapped{};
  for (int a = 0; a < 3; ++a) wrapped[a] = wrap(start[a], g_.n(grid::Axis(a)));
  if (wrapped != start_) locate(start);
}

void MaskRegion::locate(std::array<int, 3> start) {
  for (int a = 0; a < 3; ++a) start_[a] = wrap(start[a], g_.n(grid::Axis(a)));
  const int nx = g_.n(grid::X), ny = g_.n(grid::Y), nz = g_.n(grid::Z);
  plane_of_z_.assign(g_.z_count(), -1);
  index_.clear(), ijk_.clear();
  int planes = 0;
  for (int zl = 0; zl < g_.z_count(); ++zl) {
    const int k = g_.z_begin() + zl;
    if (offset(k, start_[2], nz) >= extent_[2]) continue;
    plane_of_z_[zl] = planes++;
    for (int dy = 0; dy < extent_[1]; ++dy) {
      const int j = wrap(start_[1] + dy, ny);
      for (int dx = 0; dx < extent_[0]; ++dx) {
        const int i = wrap(start_[0] + dx, nx);
        index_.push_back(g_.physical_index(zl, j, i));
        ijk_.push_back({i, j, k});
      }
    }
  }
  chi_.assign(index_.size(), 0.0);
  for (auto& u : us_) u.assign(index_.size(), 0.0);
  colour_.assign(index_.size(), 0);
  partner_.assign(index_.size(), 0);
}

std::array<int, 3> MaskRegion::grid_index(std::size_t k) const { return ijk_[k]; }

bool MaskRegion::covers(int i, int j, int k) const {
  return offset(i, start_[0], g_.n(grid::X)) < extent_[0] && offset(j, start_[1], g_.n(grid::Y)) < extent_[1] &&
         offset(k, start_[2], g_.n(grid::Z)) < extent_[2];
}

long MaskRegion::local_point(int i, int j, int k) const {
  const int zl = k - g_.z_begin();
  if (zl < 0 || zl >= g_.z_count() || plane_of_z_[zl] < 0 || !covers(i, j, k)) return -1;
  const long dy = offset(j, start_[1], g_.n(grid::Y)), dx = offset(i, start_[0], g_.n(grid::X));
  return (static_cast<long>(plane_of_z_[zl]) * extent_[1] + dy) * extent_[0] + dx;
}

void MaskRegion::clear() {
  std::fill(chi_.begin(), chi_.end(), 0.0);
  for (auto& u : us_) std::fill(u.begin(), u.end(), 0.0);
  std::fill(colour_.begin(), colour_.end(), 0);
  std::fill(partner_.begin(), partner_.end(), 0);
}

void MaskRegion::erase_colours_from(int first_colour) {
  for (std::size_t p = 0; p < chi_.size(); ++p)
    if (colour_[p] >= first_colour) {
      chi_[p] = 0.0, colour_[p] = 0, partner_[p] = 0;
      for (auto& u : us_) u[p] = 0.0;
    }
}

void MaskRegion::draw_point(std::size_t p, const Drawer& drawer, bool ties_win) {
  const auto& [i, j, k] = ijk_[p];
  const SolidPoint s = drawer(i * g_.spacing(grid::X), j * g_.spacing(grid::Y), k * g_.spacing(grid::Z));
  const bool tie = ties_win && s.chi > 0.0 && s.chi == chi_[p];
  // Two wings tie (their smoothing layers meet, e.g. on the mirror plane of a symmetric insect;
  // mirrored rotations make the two χ equal only to round-off, which near χ = 0 is large
  // relative to χ, hence an absolute tolerance): they share the point, u_s the
  // mean of theirs, so that a symmetric insect stays symmetric. FLUSI gives the point to the
  // later wing whole, which breaks the symmetry by the difference of the two wings' u_s.
  constexpr double kTie = 1e-10;
  if (ties_win && s.chi > 0.0 && is_wing_colour(colour_[p]) && colour_[p] != s.colour &&
      std::abs(s.chi - chi_[p]) <= kTie) {
    chi_[p] = std::max(chi_[p], s.chi);
    for (int c = 0; c < 3; ++c) us_[c][p] = 0.5 * (us_[c][p] + s.us[c]);
    partner_[p] = colour_[p];
    colour_[p] = static_cast<std::int8_t>(s.colour);
  } else if (s.chi > chi_[p] || tie) {
    chi_[p] = s.chi;
    for (int c = 0; c < 3; ++c) us_[c][p] = s.us[c];
    colour_[p] = static_cast<std::int8_t>(s.colour);
    partner_[p] = 0;
  }
}

void MaskRegion::draw(const Drawer& drawer, bool ties_win) {
  for (std::size_t p = 0; p < index_.size(); ++p) draw_point(p, drawer, ties_win);
}

void MaskRegion::draw(const Drawer& drawer, bool ties_win, std::array<double, 3> lo, std::array<double, 3> hi) {
  // Per axis, the region's offsets whose grid coordinate (or a periodic image of it) is in [lo, hi].
  std::array<std::vector<char>, 3> inside;
  for (int a = 0; a < 3; ++a) {
    const int n = g_.n(grid::Axis(a));
    const double d = g_.spacing(grid::Axis(a)), L = g_.length(grid::Axis(a));
    inside[a].assign(extent_[a], 0);
    for (int o = 0; o < extent_[a]; ++o) {
      const double x = wrap(start_[a] + o, n) * d;
      for (double image : {x - L, x, x + L})
        if (image >= lo[a] && image <= hi[a]) inside[a][o] = 1;
    }
  }
  const int nz = g_.n(grid::Z);
  for (int zl = 0; zl < g_.z_count(); ++zl) {
    const int plane = plane_of_z_[zl];
    if (plane < 0 || !inside[2][offset(g_.z_begin() + zl, start_[2], nz)]) continue;
    for (int dy = 0; dy < extent_[1]; ++dy) {
      if (!inside[1][dy]) continue;
      const std::size_t row = (static_cast<std::size_t>(plane) * extent_[1] + dy) * extent_[0];
      for (int dx = 0; dx < extent_[0]; ++dx)
        if (inside[0][dx]) draw_point(row + dx, drawer, ties_win);
    }
  }
}

bool periodic_boxes_overlap(std::array<int, 3> start_a, std::array<int, 3> extent_a, std::array<int, 3> start_b,
                            std::array<int, 3> extent_b, std::array<int, 3> n) {
  for (int axis = 0; axis < 3; ++axis) {
    const int a = wrap(start_a[axis], n[axis]), b = wrap(start_b[axis], n[axis]);
    const int d1 = offset(b, a, n[axis]), d2 = offset(a, b, n[axis]);
    if (!(d1 < std::min(extent_a[axis], n[axis]) || d2 < std::min(extent_b[axis], n[axis]))) return false;
  }
  return true;
}

namespace {
bool boxes_overlap(const MaskRegion& a, const MaskRegion& b, const grid::Grid& g) {
  return periodic_boxes_overlap(a.start(), a.extent(), b.start(), b.extent(), {g.n(grid::X), g.n(grid::Y), g.n(grid::Z)});
}
}  // namespace

MaskRegion& MaskStore::add_region(const std::string& name, std::array<int, 3> start, std::array<int, 3> extent) {
  MaskRegion r(g_, name, start, extent);
  for (const auto& other : regions_)
    if (boxes_overlap(r, other, g_))
      throw std::invalid_argument("mask region '" + name + "' overlaps region '" + other.name() +
                                  "': objects that touch must be drawn into one region");
  regions_.push_back(std::move(r));
  return regions_.back();
}

std::string MaskStore::overlapping(const MaskRegion& r) const {
  for (const auto& other : regions_)
    if (&other != &r && boxes_overlap(r, other, g_)) return other.name();
  return "";
}

double MaskStore::chi_at(int i, int j, int k) const {
  for (const auto& r : regions_) {
    const long p = r.local_point(i, j, k);
    if (p >= 0) return r.chi(static_cast<std::size_t>(p));
  }
  return 0.0;
}

void MaskStore::fill_mask(fft::Field& chi) const {
  chi.fill_zero();
  for (const auto& r : regions_)
    for (std::size_t p = 0; p < r.size(); ++p) chi.real()[r.physical_index(p)] = r.chi(p);
}

void MaskStore::fill_solid_velocity(fft::VectorField& us) const {
  for (auto& f : us) f.fill_zero();
  for (const auto& r : regions_)
    for (std::size_t p = 0; p < r.size(); ++p)
      for (int c = 0; c < 3; ++c) us[c].real()[r.physical_index(p)] = r.us(c, p);
}

void MaskStore::fill_solid_velocity(int c, fft::Field& us) const {
  us.fill_zero();
  for (const auto& r : regions_)
    for (std::size_t p = 0; p < r.size(); ++p) us.real()[r.physical_index(p)] = r.us(c, p);
}

std::size_t MaskStore::bytes() const {
  std::size_t b = 0;
  for (const auto& r : regions_) b += r.size() * (sizeof(std::size_t) + 3 * sizeof(int) + 4 * sizeof(double) + 2);
  return b;
}

}  // namespace wingbeat::penal
