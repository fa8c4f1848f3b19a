#include "penalization/mask_store.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace wingbeat::penal {

namespace {
int wrap(int i, int n) { return ((i % n) + n) % n; }
/// Offset of global index i from a wrapped start s, in [0, n).
int offset(int i, int s, int n) { return wrap(i - s, n); }
}  // namespace

MaskRegion::MaskRegion(const grid::Grid& g, std::string name, std::array<int, 3> start, std::array<int, 3> extent,
                       const RegionBall* ball)
    : g_(g), name_(std::move(name)), start_(start), extent_(extent) {
  bool clamped = false;
  for (int a = 0; a < 3; ++a) {
    extent_[a] = std::clamp(extent_[a], 0, g.n(grid::Axis(a)));
    clamped = clamped || extent_[a] != extent[a];
  }
  // The row spans, box-relative and so the same wherever the box moves. With a ball: per axis
  // e, the distance in cells from an offset to the nearest allowed centre (0 inside the centre
  // cell); a row keeps the x offsets whose e_x / r_x fits in what e_y / r_y and e_z / r_z leave.
  ball_ = ball != nullptr && !clamped;
  spans_.assign(static_cast<std::size_t>(extent_[2]) * extent_[1], Span{0, extent_[0]});
  if (ball_) {
    for (int a = 0; a < 3; ++a)
      if (!(ball->radius[a] > 0.0))
        throw std::invalid_argument("mask region '" + name_ + "': a ball needs positive radii");
    constexpr double kSlack = 1e-9;  // round-off in where the caller put the centre's cell
    auto gap = [&](int a, int d) {
      const double lo = ball->centre_lo[a] - kSlack, hi = ball->centre_lo[a] + 1.0 + kSlack;
      return std::max({0.0, lo - d, d - hi}) / ball->radius[a];
    };
    for (int dz = 0; dz < extent_[2]; ++dz)
      for (int dy = 0; dy < extent_[1]; ++dy) {
        const double left = 1.0 - gap(1, dy) * gap(1, dy) - gap(2, dz) * gap(2, dz);
        Span s{0, 0};
        if (left >= 0.0) {
          const double half = std::sqrt(left) * ball->radius[0];
          const int first = std::max(0, static_cast<int>(std::ceil(ball->centre_lo[0] - kSlack - half)));
          const int last = std::min(extent_[0] - 1, static_cast<int>(std::floor(ball->centre_lo[0] + 1.0 + kSlack + half)));
          if (last >= first) s = {first, last - first + 1};
        }
        spans_[static_cast<std::size_t>(dz) * extent_[1] + dy] = s;
      }
  }
  locate(start);
}

void MaskRegion::move_to(std::array<int, 3> start) {
  std::array<int, 3> wrapped{};
  for (int a = 0; a < 3; ++a) wrapped[a] = wrap(start[a], g_.n(grid::Axis(a)));
  if (wrapped == start_) return;
  locate(start);
  if (store_) store_->find_shared(*this);  // its local points, so the other regions' lists, changed
}

void MaskRegion::locate(std::array<int, 3> start) {
  for (int a = 0; a < 3; ++a) start_[a] = wrap(start[a], g_.n(grid::Axis(a)));
  const int nz = g_.n(grid::Z);
  plane_of_z_.assign(g_.z_count(), -1);
  z_of_plane_.clear();
  for (int zl = 0; zl < g_.z_count(); ++zl) {
    if (offset(g_.z_begin() + zl, start_[2], nz) >= extent_[2]) continue;
    plane_of_z_[zl] = static_cast<int>(z_of_plane_.size());
    z_of_plane_.push_back(zl);
  }
  row_k0_.assign(1, 0);
  for (std::size_t plane = 0; plane < z_of_plane_.size(); ++plane) {
    const Span* spans = spans_.data() + static_cast<std::size_t>(plane_dz(plane)) * extent_[1];
    for (int dy = 0; dy < extent_[1]; ++dy) row_k0_.push_back(row_k0_.back() + static_cast<std::size_t>(spans[dy].count));
  }
  const std::size_t points = row_k0_.back();
  chi_.assign(points, 0.0);
  for (auto& u : us_) u.assign(points, 0.0);
  colour_.assign(points, 0);
  partner_.assign(points, 0);
}

std::array<int, 3> MaskRegion::grid_index(std::size_t k) const {
  // The last row that starts at or before k (empty rows before it start there too).
  const std::size_t row =
      static_cast<std::size_t>(std::upper_bound(row_k0_.begin(), row_k0_.end(), k) - row_k0_.begin()) - 1;
  const int dy = static_cast<int>(row % static_cast<std::size_t>(extent_[1]));
  const std::size_t plane = row / static_cast<std::size_t>(extent_[1]);
  const Span s = spans_[static_cast<std::size_t>(plane_dz(plane)) * extent_[1] + dy];
  const int dx = s.begin + static_cast<int>(k - row_k0_[row]);
  return {wrap(start_[0] + dx, g_.n(grid::X)), wrap(start_[1] + dy, g_.n(grid::Y)), g_.z_begin() + z_of_plane_[plane]};
}

std::size_t MaskRegion::physical_index(std::size_t k) const {
  const auto [i, j, kz] = grid_index(k);
  return g_.physical_index(kz - g_.z_begin(), j, i);
}

bool MaskRegion::covers(int i, int j, int k) const {
  const int dx = offset(i, start_[0], g_.n(grid::X)), dy = offset(j, start_[1], g_.n(grid::Y)),
            dz = offset(k, start_[2], g_.n(grid::Z));
  if (dx >= extent_[0] || dy >= extent_[1] || dz >= extent_[2]) return false;
  const Span s = spans_[static_cast<std::size_t>(dz) * extent_[1] + dy];
  return dx >= s.begin && dx < s.begin + s.count;
}

long MaskRegion::local_point(int i, int j, int k) const {
  const int zl = k - g_.z_begin();
  if (zl < 0 || zl >= g_.z_count() || plane_of_z_[zl] < 0 || !covers(i, j, k)) return -1;
  const int dy = offset(j, start_[1], g_.n(grid::Y)), dx = offset(i, start_[0], g_.n(grid::X));
  const std::size_t plane = static_cast<std::size_t>(plane_of_z_[zl]);
  const Span s = spans_[static_cast<std::size_t>(plane_dz(plane)) * extent_[1] + dy];
  return static_cast<long>(row_k0_[plane * extent_[1] + dy]) + dx - s.begin;
}

bool MaskRegion::wins(std::size_t k) const {
  const auto first = std::lower_bound(shared_.begin(), shared_.end(), k, [](const Shared& s, std::size_t key) { return s.k < key; });
  for (auto s = first; s != shared_.end() && s->k == k; ++s)
    if (beaten(*s, k)) return false;
  return true;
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

void MaskRegion::draw_point(std::size_t p, int i, int j, int k, const Drawer& drawer, bool ties_win) {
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
  for_each_point([&](std::size_t p, std::size_t, int i, int j, int k) { draw_point(p, i, j, k, drawer, ties_win); });
}

void MaskRegion::draw(const Drawer& drawer, bool ties_win, std::array<double, 3> lo, std::array<double, 3> hi) {
  // Per axis, the region's offsets whose grid coordinate (or a periodic image of it) is in [lo, hi].
  // Also the grid index of each offset (-1 where it is outside), so the loop below does no modulo.
  std::array<std::vector<int>, 3> index;
  for (int a = 0; a < 3; ++a) {
    const int n = g_.n(grid::Axis(a));
    const double d = g_.spacing(grid::Axis(a)), L = g_.length(grid::Axis(a));
    index[a].assign(extent_[a], -1);
    for (int o = 0; o < extent_[a]; ++o) {
      const int i = wrap(start_[a] + o, n);
      const double x = i * d;
      for (double image : {x - L, x, x + L})
        if (image >= lo[a] && image <= hi[a]) index[a][o] = i;
    }
  }
  const int nz = g_.n(grid::Z);
  for (std::size_t plane = 0; plane < z_of_plane_.size(); ++plane) {
    const int k = g_.z_begin() + z_of_plane_[plane];
    if (index[2][offset(k, start_[2], nz)] < 0) continue;
    const Span* spans = spans_.data() + static_cast<std::size_t>(plane_dz(plane)) * extent_[1];
    for (int dy = 0; dy < extent_[1]; ++dy) {
      const int j = index[1][dy];
      if (j < 0) continue;
      const std::size_t k0 = row_k0_[plane * extent_[1] + dy];
      for (int n = 0; n < spans[dy].count; ++n) {
        const int dx = spans[dy].begin + n;
        if (index[0][dx] >= 0) draw_point(k0 + n, index[0][dx], j, k, drawer, ties_win);
      }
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

MaskRegion& MaskStore::add_region(const std::string& name, std::array<int, 3> start, std::array<int, 3> extent,
                                  const RegionBall* ball, DrawOrder order) {
  MaskRegion& r = regions_.emplace_back(g_, name, start, extent, ball);
  r.precedence_ = {static_cast<int>(order), static_cast<int>(regions_.size())};
  r.store_ = this;
  find_shared(r);
  return r;
}

void MaskStore::find_shared(MaskRegion& r) {
  for (auto& other : regions_) {
    auto& list = other.shared_;
    list.erase(std::remove_if(list.begin(), list.end(), [&](const MaskRegion::Shared& s) { return s.other == &r; }),
               list.end());
  }
  r.shared_.clear();
  for (auto& other : regions_) {
    if (&other == &r || !boxes_overlap(r, other, g_)) continue;
    // Walk the smaller region's local points, asking the other whether it holds each.
    MaskRegion& walk = r.size() <= other.size() ? r : other;
    MaskRegion& ask = &walk == &r ? other : r;
    const std::size_t before = ask.shared_.size();
    walk.for_each_point([&](std::size_t k, std::size_t, int i, int j, int kz) {
      const long q = ask.local_point(i, j, kz);
      if (q < 0) return;
      walk.shared_.push_back({k, &ask, static_cast<std::size_t>(q)});
      ask.shared_.push_back({static_cast<std::size_t>(q), &walk, k});
    });
    // walk's entries came in order of k; ask's in the order of walk's points.
    if (ask.shared_.size() != before) {
      auto by_k = [](const MaskRegion::Shared& a, const MaskRegion::Shared& b) { return a.k < b.k; };
      std::stable_sort(ask.shared_.begin(), ask.shared_.end(), by_k);
      std::stable_sort(walk.shared_.begin(), walk.shared_.end(), by_k);
    }
  }
}

std::vector<RegionOverlap> MaskStore::overlaps() const {
  std::vector<RegionOverlap> list;
  for (auto a = regions_.begin(); a != regions_.end(); ++a)
    for (auto b = std::next(a); b != regions_.end(); ++b) {
      if (!boxes_overlap(*a, *b, g_)) continue;
      RegionOverlap o{a->name(), b->name()};
      for (const auto& s : a->shared_) {
        if (s.other != &*b) continue;
        ++o.shared;
        o.solid_in_both += a->chi(s.k) > 0.0 && b->chi(s.k_other) > 0.0;
      }
      list.push_back(o);
    }
  return list;
}

double MaskStore::chi_at(int i, int j, int k) const {
  double chi = 0.0;
  for (const auto& r : regions_) {
    const long p = r.local_point(i, j, k);
    if (p >= 0) chi = std::max(chi, r.chi(static_cast<std::size_t>(p)));
  }
  return chi;
}

void MaskStore::fill_mask(fft::Field& chi) const {
  chi.fill_zero();
  for (const auto& r : regions_)
    r.for_each_point([&](std::size_t k, std::size_t p, int, int, int) {
      if (r.wins(k)) chi.real()[p] = r.chi(k);
    });
}

void MaskStore::fill_solid_velocity(fft::VectorField& us) const {
  for (int c = 0; c < 3; ++c) fill_solid_velocity(c, us[c]);
}

void MaskStore::fill_solid_velocity(int c, fft::Field& us) const {
  us.fill_zero();
  for (const auto& r : regions_)
    r.for_each_point([&](std::size_t k, std::size_t p, int, int, int) {
      if (r.wins(k)) us.real()[p] = r.us(c, k);
    });
}

std::size_t MaskStore::bytes() const {
  std::size_t b = 0;
  for (const auto& r : regions_) b += r.size() * (4 * sizeof(double) + 2) + r.shared_points() * sizeof(MaskRegion::Shared);
  return b;
}

}  // namespace wingbeat::penal
