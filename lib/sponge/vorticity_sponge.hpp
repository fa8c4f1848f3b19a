#pragma once
/// \file vorticity_sponge.hpp
/// FLUSI's vorticity sponge (MODEL.md §6.5; FLUSI src/sponge.f90): w = −χ_sp ω / C_sp, where
/// χ_sp = 1 in the sponge layer and where there is no solid (mask < 1e-12: the inlet, walls and
/// insects are exempt), and S = ∇ × ψ with ∇²ψ = −w, i.e. Ŝ = i k × ŵ/|k|², so that ∇ × S = w.
///
/// The layers, with t = sponge_thickness grid points (FLUSI's index rules, 0-based):
///  - xmin_xmax: x < t or x ≥ nx − t;   outlet_x: x ≥ nx − t;
///  - cavity: a frame on all six faces, x < t or x ≥ nx − t (only for nx > 4: FLUSI skips x in
///    its 2-D runs), or the same along y, or along z. The cavity sponge puts no wall: FLUSI's
///    cavity walls are another key ([Penalization] iCavity).
///
/// FLUSI tests mask < 1e-12 with the mask of the same right-hand side, so a solid that moves
/// into or out of the layer is sponged as it stands now: before_rhs() finds the solid's layer
/// points again every right-hand side (the sponge comes after every term that draws the mask).
/// Only regions whose box meets the layer are scanned, so a solid away from it costs nothing.
///
/// x layers: w is nonzero in the layer's planes only, so ŵ comes from a band transform (y and z
/// stages on those planes, then direct x sums per mode; fft/band_transform.hpp), and only for
/// the modes the solver keeps (inside the 2/3 ellipse with a truncated transform, or all). The
/// curl is added to N̂ row by row as the band transform hands its sums over: no full-size
/// field is stored. The cavity's frame reaches every x plane: w is a full field (3 × 8 B per
/// point) and ŵ its forward transform (3 FFTs), as FLUSI computes every sponge.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "fft/band_transform.hpp"
#include "fft/transform.hpp"
#include "operators/spectral_loop.hpp"
#include "penalization/mask_store.hpp"
#include "solver/term.hpp"

namespace wingbeat::sponge {

enum class SpongeType { xmin_xmax, outlet_x, cavity };
SpongeType parse_sponge_type(const std::string& s);  ///< throws std::invalid_argument
const char* sponge_type_name(SpongeType type);

class VorticitySponge : public solver::Term {
 public:
  /// thickness in grid points; c_sp = eps_sponge. store: the solids (null: none).
  VorticitySponge(const grid::Grid& g, const fft::Transform& fft, const penal::MaskStore* store,
                  SpongeType type, int thickness, double c_sp);

  std::string name() const override;
  /// Finds the solid's points in the layer anew (the mask of this right-hand side).
  void before_rhs(double) override { refresh(); }
  bool observes_vorticity_planes() const override { return true; }
  void observe_vorticity_plane(int c, int z_local, const double* plane) override;
  void observe_vorticity(const fft::VectorField& u, const fft::VectorField& omega, double t) override;
  void add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double t) override;
  void refresh();
  std::size_t points() const { return points_; }  ///< local sponge points (χ_sp = 1) now

 private:
  void fill_band_line(int z_local, int y, const double* row, fft::Complex* line) const;  // w on one row's band
  void fill_full_plane(int c, int z_local, const double* plane);  // w on one plane (cavity)
  void add_band_curl(fft::VectorField& nhat);
  void add_full_curl(fft::VectorField& nhat);
  bool region_meets_layer(const penal::MaskRegion& r) const;

  const grid::Grid& g_;
  const fft::Transform& fft_;
  const penal::MaskStore* store_;
  SpongeType type_;
  int thickness_;
  double c_sp_;
  std::vector<int> x_slot_;               // global x -> its index in the x layer, or -1
  std::vector<unsigned char> y_in_, z_in_;  // cavity: global y, z in the frame's y, z layers
  std::size_t layer_points_ = 0;          // local layer points without solids
  std::size_t points_ = 0;
  // The layer's solid points, per local row (z_local, y): x slots (band) or x (cavity),
  // rows [skip_begin_[r], skip_begin_[r + 1]) of skip_.
  std::vector<std::size_t> skip_begin_;
  std::vector<int> skip_;
  std::unique_ptr<fft::BandTransform> band_;  // x layers
  fft::VectorField w_;                        // cavity: w, then ŵ
  ops::BoxRows rows_;                         // cavity: the spectral rows the solver keeps
  std::atomic<int> planes_seen_{0};  // vorticity planes gathered since the last observe_vorticity
};

}  // namespace wingbeat::sponge
