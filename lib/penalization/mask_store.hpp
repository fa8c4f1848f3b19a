#pragma once
/// \file mask_store.hpp
/// Where solids are: the smoothed mask χ ∈ [0, 1], the solid velocity u_s and the colour of each
/// point, stored per region — a box of grid indices around one object (a sphere, a wall, the
/// inlet layer, one insect), which may wrap around the periodic boundaries. Only the region's
/// points on this rank are stored, so a compact obstacle costs its bounding box, not full 3-D
/// arrays. Colours: 0 walls/inlet (excluded from insect forces); then a block of five per
/// insect, FLUSI's numbers shifted by 5 (k − 1) for insect k: 1 body, 2 .. 5 wings (2 and 3
/// the bee's left and right), 6 the second insect's body, 7 and 8 its wings, and so on.
///
/// Regions may overlap (an insect's box over the inlet layer, two insects close together):
/// FLUSI draws every object into one mask, each over what is there, with the max rule. A point
/// two regions share is penalized once, by the region whose χ is larger there — its χ, u_s,
/// colour (so the loads) — FLUSI's drawing order breaking a tie (DrawOrder; the later wins).
/// The store lists the shared points when a region is placed or moves; the penalization's
/// loops skip a region's point where another wins, so regions whose χ > 0 points do not meet
/// give what each gives alone, bit for bit.

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fft/field.hpp"
#include "grid/grid.hpp"

namespace wingbeat::penal {

constexpr int kColoursPerInsect = 5;  ///< body + up to four wings (FLUSI's 1 .. 5)
constexpr int kColours = 1 + kColoursPerInsect;  ///< colours of a run with one insect: 0 .. 5 as in FLUSI
/// Colours of a run with `insects` insects (at least one block, as FLUSI's files have).
constexpr int colour_count(int insects) { return 1 + kColoursPerInsect * (insects > 1 ? insects : 1); }
/// The body colour of insect k (0-based); its wings follow it.
constexpr int body_colour(int insect) { return 1 + kColoursPerInsect * insect; }
/// Whether a colour is a wing of some insect (not 0, not a body).
constexpr bool is_wing_colour(int colour) { return colour > 0 && (colour - 1) % kColoursPerInsect != 0; }

/// Whether two boxes of grid indices overlap on the periodic grid of n points per axis (starts
/// wrapped into [0, n), extents at most n): they do when they overlap along every axis.
bool periodic_boxes_overlap(std::array<int, 3> start_a, std::array<int, 3> extent_a, std::array<int, 3> start_b,
                            std::array<int, 3> extent_b, std::array<int, 3> n);

/// FLUSI's drawing order (create_mask_fsi): its object — the insects, in their order, or the
/// sphere — first, then the channel walls, then the inlet, each drawn over what is there. The
/// later region wins a point where two regions' χ are equal (the inlet's χ = 1 takes its
/// whole layer, as FLUSI's turbulent_inlet overwrites it).
enum class DrawOrder : int { object = 0, wall = 1, inlet = 2 };

class MaskStore;

/// What a drawer returns for one point.
struct SolidPoint {
  double chi = 0.0;
  std::array<double, 3> us{0.0, 0.0, 0.0};
  int colour = 1;
};

/// A drawer gets the point's coordinates (x_i = i dx, not wrapped) and returns its solid data.
using Drawer = std::function<SolidPoint(double x, double y, double z)>;

/// A ball that holds everything a region's object can draw: radius[a] cells along axis a, its
/// centre anywhere in the box-relative cells [centre_lo[a], centre_lo[a] + 1) (the object may
/// sit anywhere in a cell; Insect::index_box puts its centre in the cell [ρ, ρ + 1)). A region
/// given one keeps only the box's points the ball can reach from some such centre: an
/// insect's reach ball fills about half of its bounding box.
struct RegionBall {
  std::array<double, 3> radius{0, 0, 0};
  std::array<double, 3> centre_lo{0, 0, 0};
};

class MaskRegion {
 public:
  /// With a ball, only the box's points it can reach are kept (the box's rows are cut to the
  /// ball's chord); a box clamped to the grid along some axis keeps all its points.
  MaskRegion(const grid::Grid& g, std::string name, std::array<int, 3> start, std::array<int, 3> extent,
             const RegionBall* ball = nullptr);

  /// Draws every local point of the region with `drawer`, keeping the larger χ where a point is
  /// drawn twice (FLUSI's max rule; the colour and u_s follow the larger χ). With ties_win, an
  /// equal χ takes over too (FLUSI's wings: `mask <= mask_wing`), except over another wing's
  /// point, which the two share: the mean u_s, the later wing's colour and the earlier one as
  /// the point's partner, the loads split half and half (a symmetric insect stays symmetric,
  /// wing by wing). Points where the drawer returns χ = 0 are left as they are.
  void draw(const Drawer& drawer, bool ties_win = false);
  /// The same, restricted to the region's points inside the box [lo, hi] of global coordinates
  /// (taken periodically; lo may be negative, hi beyond the box): a small moving part — a wing
  /// — then costs its own bounding box, not the whole region. The drawer must return χ = 0
  /// outside [lo, hi].
  void draw(const Drawer& drawer, bool ties_win, std::array<double, 3> lo, std::array<double, 3> hi);
  void clear();
  /// Moves the box to a new start (a free-flying insect's region follows its centre); the
  /// extent and the ball's cut stay. If the start changes, the points are located anew and
  /// cleared (the caller redraws), and the store lists anew the points it shares.
  void move_to(std::array<int, 3> start);
  /// Resets the points of colour >= first_colour (χ, u_s and colour to 0).
  void erase_colours_from(int first_colour);
  /// Sets local point k (a cached static part, written back before the moving parts).
  void set_point(std::size_t k, double chi, int colour) {
    chi_[k] = chi, colour_[k] = static_cast<std::int8_t>(colour), partner_[k] = 0;
    for (auto& u : us_) u[k] = 0.0;
  }
  /// Sets local point k with its solid velocity (a layer whose target changes every step: the
  /// turbulent inlet).
  void set_point(std::size_t k, double chi, std::array<double, 3> us, int colour) {
    chi_[k] = chi, colour_[k] = static_cast<std::int8_t>(colour), partner_[k] = 0;
    for (int c = 0; c < 3; ++c) us_[c][k] = us[c];
  }

  const std::string& name() const { return name_; }
  std::size_t size() const { return chi_.size(); }
  /// Physical-array index of the region's local point k (computed from the box: a loop over
  /// the points takes for_each_point instead).
  std::size_t physical_index(std::size_t k) const;
  /// Global grid indices of local point k (computed from the box, as physical_index).
  std::array<int, 3> grid_index(std::size_t k) const;
  /// Calls f(k, p, i, j, kz) for every local point k in order, with its physical-array index p
  /// and global grid indices (i, j, kz). The indices follow from the box row by row (no index
  /// is stored per point: 20 B per point of an insect's region).
  template <class F>
  void for_each_point(F&& f) const {
    const int nx = g_.n(grid::X);
    for_each_row([&](std::size_t k0, std::size_t row, int j, int kz, Span s) {
      int i = start_[0] + s.begin;
      if (i >= nx) i -= nx;
      for (int n = 0; n < s.count; ++n, ++i) {
        if (i == nx) i = 0;  // the box wraps around the periodic boundary
        f(k0 + n, row + static_cast<std::size_t>(i), i, j, kz);
      }
    });
  }
  /// The same for the points with χ > 0 that are this region's (wins(k)): the penalization's
  /// loops. A row's χ is scanned in a tight loop and f is called for the solid points alone.
  template <class F>
  void for_each_solid_point(F&& f) const {
    const int nx = g_.n(grid::X);
    const double* chi = chi_.data();
    const Shared* shared = shared_.data();  // a cursor: the points come in order of k
    const Shared* const shared_end = shared + shared_.size();
    for_each_row([&](std::size_t k0, std::size_t row, int j, int kz, Span s) {
      for (int n = 0; n < s.count; ++n) {
        if (chi[k0 + n] <= 0.0) continue;
        if (shared != shared_end && !wins_from(k0 + n, shared, shared_end)) continue;
        int i = start_[0] + s.begin + n;
        if (i >= nx) i -= nx;
        f(k0 + n, row + static_cast<std::size_t>(i), i, j, kz);
      }
    });
  }
  double chi(std::size_t k) const { return chi_[k]; }
  double us(int c, std::size_t k) const { return us_[c][k]; }
  int colour(std::size_t k) const { return colour_[k]; }
  /// The second colour of a point two wings share (0: none); its loads go half to each.
  int partner(std::size_t k) const { return partner_[k]; }
  const std::array<int, 3>& start() const { return start_; }
  const std::array<int, 3>& extent() const { return extent_; }
  /// True if the global point (i, j, k) is one of the region's points, on any rank: in its box
  /// (periodically) and, with a ball, within the ball's reach.
  bool covers(int i, int j, int k) const;
  /// Whether the region keeps only its ball's points (false: the whole box).
  bool cut_to_ball() const { return ball_; }
  /// The local point of global indices (i, j, k), or -1 if it is not a local point of the region.
  long local_point(int i, int j, int k) const;
  /// Whether local point k is this region's: no other region that shares it holds a larger χ
  /// there, or an equal χ and comes later in FLUSI's drawing order. True at every point a
  /// region shares with none.
  bool wins(std::size_t k) const;
  /// How many of the local points another region shares (each pair of regions counted once per
  /// point and partner).
  std::size_t shared_points() const { return shared_.size(); }

 private:
  friend class MaskStore;
  /// A local point another region covers too, and that region's local point there.
  struct Shared {
    std::size_t k;
    const MaskRegion* other;
    std::size_t k_other;
  };

  const grid::Grid& g_;
  std::string name_;
  std::array<int, 3> start_, extent_;
  /// The offsets [begin, begin + count) in x a row of the box keeps.
  struct Span {
    int begin = 0, count = 0;
  };
  // The local points are the box's planes on this rank, each extent[1] rows, a row the span of
  // its (dy, dz) offsets: indices follow from these tables and the box.
  bool ball_ = false;
  std::vector<Span> spans_;               // (dz extent[1] + dy) -> the row's span (box-relative, fixed)
  std::vector<int> plane_of_z_;           // local z plane -> plane number in the region, or -1
  std::vector<int> z_of_plane_;           // plane number in the region -> local z plane
  std::vector<std::size_t> row_k0_;       // (plane extent[1] + dy) -> the row's first point; + the total
  std::vector<double> chi_;
  std::array<std::vector<double>, 3> us_;
  std::vector<std::int8_t> colour_, partner_;
  std::vector<Shared> shared_;             // sorted by k; empty unless boxes overlap
  std::pair<int, int> precedence_{0, 0};   // (DrawOrder, place in the store): the later wins a tie
  MaskStore* store_ = nullptr;             // told when the region moves (null: not in a store)

  /// Whether the other region of s beats this one at local point k.
  bool beaten(const Shared& s, std::size_t k) const {
    const double other = s.other->chi_[s.k_other];
    return other > chi_[k] || (other == chi_[k] && s.other->precedence_ > precedence_);
  }
  /// wins(k) with a cursor into shared_ that only moves forward (k increasing between calls).
  bool wins_from(std::size_t k, const Shared*& cursor, const Shared* end) const {
    while (cursor != end && cursor->k < k) ++cursor;
    for (const Shared* s = cursor; s != end && s->k == k; ++s)
      if (beaten(*s, k)) return false;
    return true;
  }
  void draw_point(std::size_t p, int i, int j, int k, const Drawer& drawer, bool ties_win);
  /// The box-relative z offset of a region plane.
  int plane_dz(std::size_t plane) const {
    const int nz = g_.n(grid::Z), d = g_.z_begin() + z_of_plane_[plane] - start_[2];
    return d < 0 ? d + nz : d;
  }
  /// Calls f(k0, row, j, kz, span) for every non-empty x row of the local box: k0 its first
  /// local point, row the physical index of (x = 0, j, kz), span its x offsets.
  template <class F>
  void for_each_row(F&& f) const {
    const int ny = g_.n(grid::Y);
    std::size_t k0 = 0;
    for (std::size_t plane = 0; plane < z_of_plane_.size(); ++plane) {
      const int zl = z_of_plane_[plane];
      const Span* spans = spans_.data() + static_cast<std::size_t>(plane_dz(plane)) * extent_[1];
      for (int dy = 0; dy < extent_[1]; ++dy) {
        if (spans[dy].count == 0) continue;
        const int j = (start_[1] + dy) % ny;
        f(k0, g_.physical_index(zl, j, 0), j, g_.z_begin() + zl, spans[dy]);
        k0 += static_cast<std::size_t>(spans[dy].count);
      }
    }
  }
  void locate(std::array<int, 3> start);  // lists the local points of the box at start
};

/// Two regions whose boxes overlap, and what they share on this rank.
struct RegionOverlap {
  std::string first, second;  ///< in the store's order
  long shared = 0;            ///< local points both regions hold
  long solid_in_both = 0;     ///< of those, the points where both χ > 0 (the max rule decides)
};

class MaskStore {
 public:
  explicit MaskStore(const grid::Grid& g) : g_(g) {}

  MaskStore(const MaskStore&) = delete;  // regions point at one another and at the store
  MaskStore& operator=(const MaskStore&) = delete;

  /// A new region; start may be negative or beyond n (it wraps), extent is clamped to n; with a
  /// ball, only the points it reaches (MaskRegion's constructor). order: its place in FLUSI's
  /// drawing order, which breaks ties of χ where it overlaps other regions (the header's rule).
  /// The reference stays valid while the store lives (later regions do not move it).
  MaskRegion& add_region(const std::string& name, std::array<int, 3> start, std::array<int, 3> extent,
                         const RegionBall* ball = nullptr, DrawOrder order = DrawOrder::object);
  std::deque<MaskRegion>& regions() { return regions_; }
  const std::deque<MaskRegion>& regions() const { return regions_; }

  /// Every pair of regions whose boxes overlap, the same list on every rank (the counts are
  /// this rank's: sum them over the ranks).
  std::vector<RegionOverlap> overlaps() const;

  /// χ at a local physical point given by its global indices: the largest of the regions'
  /// there (0 outside every region).
  double chi_at(int i, int j, int k) const;
  /// Full fields for output: χ, u_s of the region each point is (wins), zero outside the
  /// regions.
  void fill_mask(fft::Field& chi) const;
  void fill_solid_velocity(fft::VectorField& us) const;
  /// Component c of u_s alone.
  void fill_solid_velocity(int c, fft::Field& us) const;
  /// Bytes held by the regions on this rank (for the memory report).
  std::size_t bytes() const;
  const grid::Grid& grid() const { return g_; }

 private:
  friend class MaskRegion;
  const grid::Grid& g_;
  std::deque<MaskRegion> regions_;  // a deque: add_region's references stay valid

  /// Lists anew the local points r shares with every other region (both sides' lists): when r
  /// is placed or moves. Walks the smaller region of each pair whose boxes overlap.
  void find_shared(MaskRegion& r);
};

}  // namespace wingbeat::penal
