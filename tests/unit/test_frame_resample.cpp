// A field seen from a rotated, shifted frame: trilinear sampling against the analytic field.
#include <gtest/gtest.h>

#include <cmath>

#include "fft/field.hpp"
#include "post/frame_resample.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

namespace {

double f(double x, double y, double z) { return std::sin(x) * std::cos(2 * y) + 0.5 * std::cos(z - 0.3); }

/// max |out − f(c + Mᵀ x_f)| over the frame's box.
double frame_error(int n, const post::Frame& frame, const grid::Box& target_box) {
  grid::Grid g(grid::Box{{n, n, n}, {tau, tau, tau}}, MPI_COMM_WORLD);
  grid::Grid t(target_box, MPI_COMM_WORLD);
  fft::Field field(g), out(t);
  test_fields::fill(g, field, f);
  post::resample_to_frame(g, field, frame, t, out);
  const rigidbody::Mat3 back = frame.to_frame.transpose();
  return test_fields::max_error(t, out, [&](double x, double y, double z) {
    const rigidbody::Vec3 xf(x - 0.5 * t.length(grid::X), y - 0.5 * t.length(grid::Y), z - 0.5 * t.length(grid::Z));
    const rigidbody::Vec3 xg = frame.origin + back * xf;
    return f(xg[0], xg[1], xg[2]);
  });
}

}  // namespace

TEST(FrameResample, AFrameShiftedByWholeCellsReproducesTheFieldExactly) {
  // No rotation, the origin on a grid point, the target's spacing the grid's: every sample falls
  // on a grid point (across the periodic boundary too), so the values are copied.
  post::Frame frame;
  frame.origin = rigidbody::Vec3(5 * tau / 16, 13 * tau / 16, 2 * tau / 16);
  EXPECT_LT(frame_error(16, frame, grid::Box{{16, 16, 16}, {tau, tau, tau}}), 1e-14);
}

TEST(FrameResample, ARotatedFrameConvergesAtSecondOrderAcrossThePeriodicBoundary) {
  post::Frame frame;
  frame.origin = rigidbody::Vec3(0.4, 5.9, 3.0);  // near the boundaries: the box wraps around
  frame.to_frame = rigidbody::rotation_x(0.3) * rigidbody::rotation_y(-0.4) * rigidbody::rotation_z(2.5);
  const grid::Box box{{24, 20, 16}, {3.0, 2.5, 2.0}};
  const double coarse = frame_error(32, frame, box), fine = frame_error(64, frame, box);
  // Trilinear interpolation: at most h²/8 Σ max|∂²f| = h²/8 (1 + 4 + 0.5) per axis sum.
  const double h = tau / 32;
  EXPECT_LT(coarse, h * h / 8 * 5.5);
  const double order = std::log2(coarse / fine);
  EXPECT_GT(order, 1.8) << coarse << " " << fine;
  EXPECT_LT(order, 2.2) << coarse << " " << fine;
}
