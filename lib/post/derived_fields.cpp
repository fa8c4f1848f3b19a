#include "post/derived_fields.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "operators/differential.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::post {

void vorticity(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, fft::VectorField& omega) {
  ops::curl(g, uhat, omega);
  t.backward(omega);
}

void magnitude(const grid::Grid& g, const fft::VectorField& v, fft::Field& out) {
  const double *x = v[0].real(), *y = v[1].real(), *z = v[2].real();
  double* o = out.real();
  ops::for_each_point(g, [&](std::size_t p, int, int, int) { o[p] = std::sqrt(x[p] * x[p] + y[p] * y[p] + z[p] * z[p]); });
}

namespace {
/// ∂_axis u_c in physical space, into out.
void physical_derivative(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, int axis, int c,
                         fft::Field& out) {
  ops::derivative(g, uhat[c], axis, out);
  t.backward(out);
}
}  // namespace

void q_criterion(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, fft::Field& q,
                 fft::Field& a, fft::Field& b) {
  // −½ ∂_i u_j ∂_j u_i = −½ [Σ_i (∂_i u_i)² + 2 Σ_{i<j} ∂_i u_j ∂_j u_i]: nine derivatives, two
  // held at a time.
  double* qp = q.real();
  const double *ap = a.real(), *bp = b.real();
  ops::for_each_point(g, [&](std::size_t p, int, int, int) { qp[p] = 0.0; });
  for (int i = 0; i < 3; ++i) {
    physical_derivative(g, t, uhat, i, i, a);
    ops::for_each_point(g, [&](std::size_t p, int, int, int) { qp[p] -= 0.5 * ap[p] * ap[p]; });
    for (int j = i + 1; j < 3; ++j) {
      physical_derivative(g, t, uhat, i, j, a);
      physical_derivative(g, t, uhat, j, i, b);
      ops::for_each_point(g, [&](std::size_t p, int, int, int) { qp[p] -= ap[p] * bp[p]; });
    }
  }
}

void divergence(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat, fft::Field& out) {
  ops::divergence(g, uhat, out);
  t.backward(out);
}

FieldStatistics statistics(const grid::Grid& g, const fft::Field& f) {
  const double* v = f.real();
  const double n = static_cast<double>(g.points());
  double sums[2] = {ops::reduce_points<ops::Reduce::sum>(g, [&](std::size_t p) { return v[p]; }), 0.0};
  MPI_Allreduce(MPI_IN_PLACE, sums, 1, MPI_DOUBLE, MPI_SUM, g.comm());
  const double mean = sums[0] / n;
  // The spread about the mean, summed in a second pass: exact where the mean is large.
  sums[1] = ops::reduce_points<ops::Reduce::sum>(g, [&](std::size_t p) { return (v[p] - mean) * (v[p] - mean); });
  MPI_Allreduce(MPI_IN_PLACE, &sums[1], 1, MPI_DOUBLE, MPI_SUM, g.comm());
  // reduce_points' maximum starts at 0, so the extremes take a loop of their own.
  const int nz = g.z_count(), ny = g.n(grid::Y), nx = g.n(grid::X);
  double hi = -INFINITY, lo = INFINITY;
#pragma omp parallel for collapse(2) reduction(max : hi) reduction(min : lo) schedule(static)
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y) {
      const double* row = v + g.physical_index(z, y, 0);
      for (int x = 0; x < nx; ++x) hi = std::max(hi, row[x]), lo = std::min(lo, row[x]);
    }
  double extremes[2] = {hi, -lo};  // both as maxima: one reduction
  MPI_Allreduce(MPI_IN_PLACE, extremes, 2, MPI_DOUBLE, MPI_MAX, g.comm());
  FieldStatistics s;
  s.mean = mean, s.std = std::sqrt(sums[1] / n), s.min = -extremes[1], s.max = extremes[0];
  return s;
}

void difference(const grid::Grid& g, const fft::Field& a, const fft::Field& b, fft::Field& out) {
  const double *x = a.real(), *y = b.real();
  double* o = out.real();
  ops::for_each_point(g, [&](std::size_t p, int, int, int) { o[p] = x[p] - y[p]; });
}

void accumulate_mean(const grid::Grid& g, const fft::Field& f, int count, fft::Field& out) {
  const double* x = f.real();
  double* o = out.real();
  const double w = 1.0 / count;
  ops::for_each_point(g, [&](std::size_t p, int, int, int) { o[p] += w * x[p]; });
}

}  // namespace wingbeat::post
