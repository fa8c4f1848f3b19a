#pragma once
/// \file vorticity_sponge.hpp
/// FLUSI's vorticity sponge (MODEL.md §6.5): w = −χ_sp ω / C_sp, where χ_sp = 1 in the sponge
/// layer and where there is no solid (mask < 1e-12: the inlet and the insect are exempt), and
/// S = ∇ × ψ with ∇²ψ = −w, i.e. Ŝ = i k × ŵ/|k|², so that ∇ × S = w.
/// w is nonzero in the layer's planes only, so ŵ comes from a band transform (y and z stages
/// on those planes, then direct x sums per mode; fft/band_transform.hpp), and only for the
/// modes the solver keeps (inside the 2/3 ellipse with a truncated transform, or all). The
/// curl is added to N̂ row by row as the band transform hands its sums over: no full-size
/// field is stored.

#include <atomic>
#include <string>
#include <vector>

#include "fft/band_transform.hpp"
#include "fft/transform.hpp"
#include "penalization/mask_store.hpp"
#include "solver/term.hpp"

namespace wingbeat::sponge {

enum class SpongeType { xmin_xmax, outlet_x };
SpongeType parse_sponge_type(const std::string& s);  ///< throws std::invalid_argument

class VorticitySponge : public solver::Term {
 public:
  /// thickness in grid points along x; c_sp = eps_sponge. The layer's points are found once:
  /// call refresh() after a moving mask is redrawn.
  VorticitySponge(const grid::Grid& g, const fft::Transform& fft, const penal::MaskStore* store,
                  SpongeType type, int thickness, double c_sp);

  std::string name() const override;
  bool observes_vorticity_planes() const override { return true; }
  void observe_vorticity_plane(int c, int z_local, const double* plane) override;
  void observe_vorticity(const fft::VectorField& u, const fft::VectorField& omega, double t) override;
  void add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double t) override;
  void refresh();
  std::size_t points() const { return points_; }  ///< local sponge points

 private:
  void fill_line(int z_local, int y, const double* row, fft::Complex* line) const;  // w along one row

  const grid::Grid& g_;
  const penal::MaskStore* store_;
  SpongeType type_;
  int thickness_;
  double c_sp_;
  fft::BandTransform band_;          // the layer's planes, 3 components
  std::vector<unsigned char> chi_;  // χ_sp at the layer's points, [z_local][y][band index]
  std::size_t points_ = 0;
  std::atomic<int> planes_seen_{0};  // vorticity planes gathered since the last observe_vorticity
};

}  // namespace wingbeat::sponge
