// The vorticity sponge's layers as FLUSI defines them (src/sponge.f90, penalize_vort), and its
// solid exemption as FLUSI applies it: with the mask of the same right-hand side.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "operators/spectral_loop.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/shapes.hpp"
#include "sponge/vorticity_sponge.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using sponge::SpongeType;
using wingbeat::test_fields::tau;

namespace {

/// FLUSI's penalize_vort conditions, written out as sponge.f90 writes them (0-based indices).
bool flusi_layer(SpongeType type, int t, int nx, int ny, int nz, int ix, int iy, int iz) {
  const bool x_ends = ix <= t - 1 || ix >= nx - 1 - t + 1;
  switch (type) {
    case SpongeType::xmin_xmax: return x_ends;
    case SpongeType::outlet_x: return ix >= nx - 1 - t + 1;
    case SpongeType::cavity:
      return (nx > 4 && x_ends) || iy <= t - 1 || iy >= ny - 1 - t + 1 || iz <= t - 1 || iz >= nz - 1 - t + 1;
  }
  return false;
}

/// FLUSI's χ_sp: in the layer and mask < 1e-12.
bool flusi_chi_sp(const grid::Grid& g, const penal::MaskStore* store, SpongeType type, int t, int ix, int iy, int iz) {
  if (store && store->chi_at(ix, iy, iz) >= 1e-12) return false;
  return flusi_layer(type, t, g.n(grid::X), g.n(grid::Y), g.n(grid::Z), ix, iy, iz);
}

long global_sum(long local) {
  MPI_Allreduce(MPI_IN_PLACE, &local, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return local;
}

long flusi_points(const grid::Grid& g, const penal::MaskStore* store, SpongeType type, int t) {
  long n = 0;
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x) n += flusi_chi_sp(g, store, type, t, x, y, g.z_begin() + zl);
  return global_sum(n);
}

/// The sponge's N̂ against FLUSI's computation (w = −χ_sp ω/C_sp on the whole grid, a full
/// forward transform, Ŝ = i k × ŵ/|k|²) on the modes the 2/3 rule keeps; returns the largest
/// error relative to the largest |Ŝ|, which must be > 1e-3. ω is w on entry.
double error_against_flusi(const grid::Grid& g, const fft::Transform& t, const penal::MaskStore* store,
                           SpongeType type, int thickness, double c_sp, const fft::VectorField& omega,
                           const fft::VectorField& n) {
  auto ref = fft::make_vector_field(g);
  for (int c = 0; c < 3; ++c) {
    ref[c].copy_from(omega[c]);
    for (int zl = 0; zl < g.z_count(); ++zl)
      for (int y = 0; y < g.n(grid::Y); ++y)
        for (int x = 0; x < g.n(grid::X); ++x) {
          double& v = ref[c].real()[g.physical_index(zl, y, x)];
          v = flusi_chi_sp(g, store, type, thickness, x, y, g.z_begin() + zl) ? -v / c_sp : 0.0;
        }
  }
  t.forward(ref);
  const auto box = ops::dealias_box(g);
  const ops::DealiasMask mask(g);
  double worst = 0.0, largest = 0.0;
  const fft::Complex I{0.0, 1.0};
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b) {
      const auto r = ops::spectral_row(g, a, b);
      if (std::abs(r.my) > box->my_max || std::abs(r.mz) > box->mz_max) continue;
      for (int i = 0; i < box->kx_count; ++i) {
        const std::size_t j = r.offset + i;
        const double kk = g.k2(2)[i] + r.ky2 + r.kz2;
        if (kk == 0.0 || !ops::DealiasMask::keeps(mask.q(0, a) + mask.q(1, b) + mask.q(2, i))) continue;
        const fft::Complex px = ref[0].spectral()[j] / kk, py = ref[1].spectral()[j] / kk, pz = ref[2].spectral()[j] / kk;
        const fft::Complex s[3] = {I * (r.ky * pz - r.kz * py), I * (r.kz * px - g.k(2)[i] * pz),
                                   I * (g.k(2)[i] * py - r.ky * px)};
        for (int c = 0; c < 3; ++c) {
          worst = std::max(worst, std::abs(n[c].spectral()[j] - s[c]));
          largest = std::max(largest, std::abs(s[c]));
        }
      }
    }
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_GT(largest, 1e-3);
  return worst / largest;
}

void fill_vorticity(const grid::Grid& g, fft::VectorField& w) {
  for (int c = 0; c < 3; ++c)
    test_fields::fill(g, w[c], [c](double x, double y, double z) {
      return std::sin(x + c) * std::cos(2 * y - z) + 0.3 * std::cos(3 * x * (c + 1) + z);
    });
}

/// N̂ of the sponge for ω = w, fed plane by plane as the solver's backward transform shows them.
fft::VectorField sponge_rhs(const grid::Grid& g, sponge::VorticitySponge& sp, const fft::VectorField& w) {
  auto u = fft::make_vector_field(g), n = fft::make_vector_field(g);
  const std::size_t plane = static_cast<std::size_t>(g.n(grid::Y)) * g.padded_nx();
  for (int c = 0; c < 3; ++c)
    for (int zl = 0; zl < g.z_count(); ++zl) sp.observe_vorticity_plane(c, zl, w[c].real() + zl * plane);
  sp.observe_vorticity(u, w, 0.0);
  sp.add_spectral(u, n, 0.0);
  return n;
}

const penal::Drawer solid = [](double, double, double) { return penal::SolidPoint{1.0, {0, 0, 0}, 1}; };

}  // namespace

TEST(VorticitySponge, CavityIsFlusisFrameOnAllSixFaces) {
  // The counts by hand: all points minus the untouched core, (nx − 2t)(ny − 2t)(nz − 2t); with
  // nx <= 4 FLUSI leaves x out ("2D runs"): nx (ny nz − (ny − 2t)(nz − 2t)). nz = 8 and 10: 4
  // and 5 planes per rank on 2 ranks.
  struct Case {
    int nx, ny, nz, t;
    long points;
  };
  for (const Case& k : {Case{12, 10, 8, 2, 12 * 10 * 8 - 8 * 6 * 4}, Case{12, 10, 10, 3, 12 * 10 * 10 - 6 * 4 * 4},
                        Case{4, 10, 8, 2, 4 * (10 * 8 - 6 * 4)}, Case{12, 10, 8, 5, 12 * 10 * 8}}) {
    grid::Grid g({{k.nx, k.ny, k.nz}, {tau, 2.0, 3.0}}, MPI_COMM_WORLD);
    fft::Transform t(g);
    sponge::VorticitySponge sp(g, t, nullptr, SpongeType::cavity, k.t, 0.5);
    EXPECT_EQ(global_sum(static_cast<long>(sp.points())), k.points) << k.nx << " x " << k.ny << " x " << k.nz;
    EXPECT_EQ(flusi_points(g, nullptr, SpongeType::cavity, k.t), k.points);  // the reference rule itself
  }
  EXPECT_EQ(sponge::parse_sponge_type("cavity"), SpongeType::cavity);
  EXPECT_THROW(sponge::parse_sponge_type("cavity_open_z"), std::invalid_argument);
}

TEST(VorticitySponge, CavityEqualsFlusisFullTransformAndSparesTheSolid) {
  // A sphere that reaches into the frame: its points (mask >= 1e-12) are not sponged.
  for (int nz : {12, 10}) {
    grid::Grid g({{24, 16, nz}, {tau, 2.0, 3.0}}, MPI_COMM_WORLD);
    fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));
    penal::MaskStore store(g);
    penal::add_sphere(store, {0.6, 1.0, 1.5}, 1.6, 1.5 * g.spacing(grid::X));
    const int thickness = 3;
    const double c_sp = 0.3;
    sponge::VorticitySponge sp(g, t, &store, SpongeType::cavity, thickness, c_sp);
    const long frame = 24L * 16 * nz - 18L * 10 * (nz - 6);
    const long expected = flusi_points(g, &store, SpongeType::cavity, thickness);
    EXPECT_LT(expected, frame - 20);  // the sphere does reach into the frame
    EXPECT_EQ(global_sum(static_cast<long>(sp.points())), expected);
    auto w = fft::make_vector_field(g);
    fill_vorticity(g, w);
    const auto n = sponge_rhs(g, sp, w);
    EXPECT_LT(error_against_flusi(g, t, &store, SpongeType::cavity, thickness, c_sp, w, n), 1e-14) << "nz = " << nz;
    // Read from ω instead of plane by plane: the same N̂, bit for bit.
    auto u = fft::make_vector_field(g), n_whole = fft::make_vector_field(g);
    sp.observe_vorticity(u, w, 0.0);
    sp.add_spectral(u, n_whole, 0.0);
    for (int c = 0; c < 3; ++c)
      for (std::size_t j = 0; j < g.spectral_size(); ++j)
        ASSERT_EQ(n[c].spectral()[j], n_whole[c].spectral()[j]) << "component " << c << ", mode " << j;
  }
}

TEST(VorticitySponge, FollowsASolidThatMovesIntoAndOutOfTheLayer) {
  // FLUSI tests the mask of the same right-hand side. A solid (a free insect's region) starts
  // away from the layer, drifts into it and leaves again: each right-hand side (before_rhs)
  // exempts the points it covers now and sponges those it has left.
  for (SpongeType type : {SpongeType::xmin_xmax, SpongeType::outlet_x, SpongeType::cavity}) {
    grid::Grid g({{24, 16, 10}, {tau, 2.0, 3.0}}, MPI_COMM_WORLD);
    fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));
    penal::MaskStore store(g);
    penal::MaskRegion& body = store.add_region("body", {8, 6, 3}, {6, 5, 4});
    body.draw(solid);
    const int thickness = 4;
    const double c_sp = 0.2;
    sponge::VorticitySponge sp(g, t, &store, type, thickness, c_sp);
    const long empty_layer = flusi_points(g, nullptr, type, thickness);
    auto w = fft::make_vector_field(g);
    fill_vorticity(g, w);
    const char* name = sponge::sponge_type_name(type);
    for (int x_start : {8, 17, 22, 8}) {  // away, into the outlet's layer, across the periodic end, away
      body.move_to({x_start, 6, 3});
      body.draw(solid);
      sp.before_rhs(0.0);
      const long expected = flusi_points(g, &store, type, thickness);
      if (x_start != 8) {
        EXPECT_LT(expected, empty_layer) << name << ": the body is in the layer at x = " << x_start;
      }
      EXPECT_EQ(global_sum(static_cast<long>(sp.points())), expected) << name << ", x = " << x_start;
      const auto n = sponge_rhs(g, sp, w);
      EXPECT_LT(error_against_flusi(g, t, &store, type, thickness, c_sp, w, n), 1e-14) << name << ", x = " << x_start;
    }
    if (type != SpongeType::cavity) {
      EXPECT_EQ(global_sum(static_cast<long>(sp.points())), empty_layer) << name;  // it has left: sponged again
    }
  }
}
