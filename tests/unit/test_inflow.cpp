// The inflow layer: the frozen field's interpolation, the turbulent inlet's layer and clock,
// and spectral resampling (zero padding and truncation). Runs at 1 and 2 ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "fft/transform.hpp"
#include "inflow/frozen_field.hpp"
#include "inflow/inlet_term.hpp"
#include "inflow/resample.hpp"
#include "penalization/shapes.hpp"
#include "turbulence/rogallo.hpp"
#include "turbulence/spectrum.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

// u′ = (b cos(τ z/Lz), a sin(τ x/Lt), 0) sampled on nx_t columns of the rank's planes.
inflow::FrozenField one_mode_field(const grid::Grid& g, int nx_t, double a, double b) {
  const double length = g.length(grid::Y) * nx_t / g.n(grid::Y), dxt = length / nx_t;
  const int ny = g.n(grid::Y), nz = g.z_count();
  std::array<std::vector<double>, 3> v;
  for (auto& c : v) c.assign(static_cast<std::size_t>(nx_t) * ny * nz, 0.0);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx_t; ++x) {
        const std::size_t p = (static_cast<std::size_t>(z) * ny + y) * nx_t + x;
        v[0][p] = b * std::cos(tau * (g.z_begin() + z) * g.spacing(grid::Z) / g.length(grid::Z));
        v[1][p] = a * std::sin(tau * x * dxt / length);
      }
  return inflow::FrozenField(nx_t, length, ny, nz, std::move(v));
}

}  // namespace

TEST(FrozenField, InterpolatesLinearlyAndPeriodicallyWithFlusisWeights) {
  grid::Grid g({{16, 8, 8}, {4.0, 2.0, 2.0}}, MPI_COMM_WORLD);
  const auto f = one_mode_field(g, 12, 0.5, 0.0);  // length 2 · 12/8 = 3, dx_t = 0.25
  ASSERT_DOUBLE_EQ(f.length(), 3.0);
  const auto sample = [&](int i) { return 0.5 * std::sin(tau * i / 12.0); };
  for (int i = 0; i < 12; ++i) {
    const auto at = f.columns_at(i * 0.25);
    EXPECT_NEAR(f.value(1, at, 3, 0), sample(i), 1e-15);
  }
  const auto mid = f.columns_at(0.25 * 4.3);  // 30 % of the way from column 4 to 5
  EXPECT_NEAR(f.value(1, mid, 0, 0), 0.7 * sample(4) + 0.3 * sample(5), 1e-15);
  const auto wrap = f.columns_at(-0.25 * 0.5);  // between column 11 and column 0
  EXPECT_EQ(wrap.i1, 11);
  EXPECT_EQ(wrap.i2, 0);
  EXPECT_NEAR(f.value(1, wrap, 0, 0), 0.5 * sample(11) + 0.5 * sample(0), 1e-15);
  const auto far = f.columns_at(0.25 * 4.3 + 7 * 3.0);  // periodic in the field's length
  EXPECT_NEAR(f.value(1, far, 0, 0), f.value(1, mid, 0, 0), 1e-14);
}

TEST(TurbulentInlet, LayerIsMeanFlowPlusTheFieldCarriedByIt) {
  grid::Grid g({{32, 16, 16}, {4.0, 2.0, 2.0}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  const std::array<double, 3> mean{1.246, 0.0, 0.0};
  penal::MaskRegion& layer = penal::add_inlet_layer(store, 6, mean);
  const double a = 0.3, b = 0.2;
  inflow::TurbulentInlet inlet(g, layer, one_mode_field(g, 24, a, b), mean, 0.0);  // length 3, dx_t = 0.125
  const double dx = g.spacing(grid::X), dxt = 0.125, U = mean[0];
  const auto check = [&](double t) {
    inlet.before_rhs(t);
    double err = 0.0;
    for (std::size_t k = 0; k < layer.size(); ++k) {
      const auto ijk = layer.grid_index(k);
      const double xt = ijk[0] * dx - U * t, z = ijk[2] * g.spacing(grid::Z);
      err = std::max(err, std::abs(layer.us(0, k) - (U + b * std::cos(tau * z / 2.0))));
      err = std::max(err, std::abs(layer.us(1, k) - a * std::sin(tau * xt / 3.0)));
      err = std::max(err, std::abs(layer.us(2, k)));
      EXPECT_EQ(layer.chi(k), 1.0);
      EXPECT_EQ(layer.colour(k), 0);
    }
    MPI_Allreduce(MPI_IN_PLACE, &err, 1, MPI_DOUBLE, MPI_MAX, g.comm());
    return err;
  };
  // Where the shift U t puts the layer's columns onto the field's columns, u′ is the sampled
  // mode exactly; elsewhere linear interpolation misses it by at most (dx_t k)²/8 · a.
  EXPECT_LT(check(3 * dxt / U), 1e-14);
  const double k = tau / 3.0, bound = a * (dxt * k) * (dxt * k) / 8.0;
  const double between = check(0.37);
  EXPECT_GT(between, 0.1 * bound);
  EXPECT_LT(between, 1.0001 * bound);
}

TEST(TurbulentInlet, ClockRepeatsAfterTheFieldLengthAndSurvivesARestart) {
  grid::Grid g({{32, 16, 16}, {4.0, 2.0, 2.0}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  const std::array<double, 3> mean{1.246, 0.0, 0.0};
  penal::MaskRegion& layer = penal::add_inlet_layer(store, 4, mean);
  inflow::TurbulentInlet inlet(g, layer, one_mode_field(g, 24, 0.3, 0.2), mean, 0.0);
  fft::VectorField dummy;
  for (double t : {0.01, 0.025, 0.04}) inlet.after_step(dummy, t);  // three steps of varying dt
  EXPECT_NEAR(inlet.shift(0.04), 1.246 * 0.04, 1e-15);
  const double period = 3.0 / 1.246;  // the field's length over U: the paper's box 3.21 T
  inlet.before_rhs(0.04);
  std::vector<double> first;
  for (std::size_t k = 0; k < layer.size(); ++k) first.push_back(layer.us(1, k));
  inlet.before_rhs(0.04 + period);
  double d = 0.0;
  for (std::size_t k = 0; k < layer.size(); ++k) d = std::max(d, std::abs(layer.us(1, k) - first[k]));
  EXPECT_LT(d, 1e-13);

  penal::MaskStore store2(g);
  penal::MaskRegion& layer2 = penal::add_inlet_layer(store2, 4, mean);
  inflow::TurbulentInlet resumed(g, layer2, one_mode_field(g, 24, 0.3, 0.2), mean, 0.0);
  resumed.restore_state(inlet.save_state());
  EXPECT_EQ(resumed.shift(0.07), inlet.shift(0.07));
  EXPECT_THROW(resumed.restore_state({1.0}), std::invalid_argument);
}

TEST(Resample, ZeroPaddingKeepsEnergyPointValuesAndTruncationUndoesIt) {
  grid::Grid coarse({{16, 12, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  grid::Grid fine({{32, 24, 16}, {tau, tau, tau}}, MPI_COMM_WORLD, grid::SpectralOrder::natural);
  fft::Transform tc(coarse), tf(fine);
  auto u = fft::make_vector_field(coarse);
  turbulence::rogallo_field(coarse, tc, {7, 0.8, 2.0}, u);  // every mode but the Nyquist ones
  std::vector<fft::Field> original;
  for (int c = 0; c < 3; ++c) original.emplace_back(coarse), original.back().copy_from(u[c]);
  tc.forward(u);
  auto v = fft::make_vector_field(fine);
  double e_coarse = 0, e_fine = 0;
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(inflow::resample_spectrum(coarse, u[c], fine, v[c]), 1e-30);  // no Nyquist energy to leave out
    e_coarse += inflow::spectral_energy(coarse, u[c]);
    e_fine += inflow::spectral_energy(fine, v[c]);
  }
  EXPECT_NEAR(e_fine, e_coarse, 1e-14 * e_coarse);
  EXPECT_NEAR(e_coarse, 0.8, 1e-13);
  const auto sc = turbulence::shell_spectrum(coarse, u), sf = turbulence::shell_spectrum(fine, v);
  for (std::size_t s = 0; s < sc.size(); ++s) EXPECT_NEAR(sf[s], sc[s], 1e-15) << "shell " << s;
  for (std::size_t s = sc.size(); s < sf.size(); ++s) EXPECT_EQ(sf[s], 0.0) << "shell " << s;

  // Zero padding interpolates: the fine field at the coarse points is the coarse field.
  auto vp = fft::make_vector_field(fine);
  for (int c = 0; c < 3; ++c) vp[c].copy_from(v[c]);
  tf.backward(vp);
  double err = 0.0;
  for (int z = 0; z < fine.z_count(); ++z) {
    const int gz = fine.z_begin() + z;
    if (gz % 2 || gz / 2 < coarse.z_begin() || gz / 2 >= coarse.z_begin() + coarse.z_count()) continue;
    for (int y = 0; y < 24; y += 2)
      for (int x = 0; x < 32; x += 2)
        for (int c = 0; c < 3; ++c)
          err = std::max(err, std::abs(vp[c].real()[fine.physical_index(z, y, x)] -
                                       original[c].real()[coarse.physical_index(gz / 2 - coarse.z_begin(), y / 2, x / 2)]));
  }
  MPI_Allreduce(MPI_IN_PLACE, &err, 1, MPI_DOUBLE, MPI_MAX, fine.comm());
  EXPECT_LT(err, 1e-14);

  // And back: truncation to the coarse grid returns the original field.
  auto back = fft::make_vector_field(coarse);
  double diff = 0.0;
  for (int c = 0; c < 3; ++c) {
    inflow::resample_spectrum(fine, v[c], coarse, back[c]);
    tc.backward(back[c]);
    for (int z = 0; z < coarse.z_count(); ++z)
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x) {
          const std::size_t p = coarse.physical_index(z, y, x);
          diff = std::max(diff, std::abs(back[c].real()[p] - original[c].real()[p]));
        }
  }
  MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, coarse.comm());
  EXPECT_LT(diff, 1e-14);
}

TEST(Resample, NyquistModesAreLeftOutAndReported) {
  grid::Grid a({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD), b({{16, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform ta(a);
  fft::Field f(a), h(b);
  test_fields::fill(a, f, [](double x, double, double) { return std::cos(4 * x) + std::sin(x); });  // cos 4x: Nyquist of 8
  ta.forward(f);
  const double left_out = inflow::resample_spectrum(a, f, b, h);
  EXPECT_NEAR(left_out, 0.5, 1e-14);                         // ½⟨cos²(4x)⟩ on the 8-point grid: cos² = 1 there
  EXPECT_NEAR(inflow::spectral_energy(b, h), 0.25, 1e-14);  // ½⟨sin² x⟩
}
