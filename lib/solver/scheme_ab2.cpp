// FLUSI's AB2 with the exact viscous integrating factor (MODEL.md §6.2, §6.4), Euler on the
// first step: û⁺ = (û + P[b10 N̂ⁿ + b11 E(dt0) N̂ⁿ⁻¹]) E(dt1).
#include <mpi.h>

#include <cmath>

#include "solver/fluid_scheme.hpp"
#include "time/ab2.hpp"

namespace wingbeat::solver {

namespace {

class Ab2IntegratingFactor final : public FluidScheme {
 public:
  std::string description() const override { return "AB2 with integrating factor"; }
  bool uses_history() const override { return true; }

  bool advance(SchemeStep& s) override {
    return advance_ab2(s, [](SchemeStep& step) { return update(step, time::ab2_weights(step.dt, step.last_dt)); });
  }

 private:
  static bool update(SchemeStep& s, const time::Ab2Weights& w) {
    // û ← (û + P[b10 N̂ⁿ + b11 E(dt0) N̂ⁿ⁻¹]) E(dt1) in one pass. The history is kept raw and
    // projected/damped here on the fly (P and E are linear), which saves writing it back.
    const grid::Grid& g = s.grid;
    const auto& kx = g.k(2);
    const auto& qx = s.factor_now.q_x();
    const auto& ex_now = s.factor_now.x_table();
    const auto& ex_prev = s.factor_prev.x_table();
    // Modes outside the box are zero in û and stay zero (the 2/3 rule): pruned runs skip them.
    const int nk = s.rows.nk;
    fft::Complex *ux = s.uhat[0].spectral(), *uy = s.uhat[1].spectral(), *uz = s.uhat[2].spectral();
    const fft::Complex *nx = s.rhs[0].spectral(), *ny = s.rhs[1].spectral(), *nz = s.rhs[2].spectral();
    const fft::Complex *px = s.history[0].data(), *py = s.history[1].data(), *pz = s.history[2].data();
    const double b10 = w.current;
    // The sum of |û|² of the result costs no memory traffic and turns NaN/Inf anywhere into a
    // non-finite total, so a blow-up is caught in the step it happens.
    const double local = ops::sum_over_rows(g, s.rows, [&](const ops::SpectralRow& r) {
      double row_sum = 0.0;
      const double e_row = s.factor_now.row(r.a, r.b);
      const double b11_row = w.previous * s.factor_prev.row(r.a, r.b);
      const double q_row = s.factor_now.row_q(r.a, r.b);
      const double kyz = r.ky * r.ky + r.kz * r.kz;
      const std::size_t h0 = r.box * nk;
      for (int i = 0; i < nk; ++i) {
        const std::size_t j = r.offset + i, h = h0 + i;
        const double e = ops::DealiasMask::keeps(q_row + qx[i]) ? e_row * ex_now[i] : 0.0;
        const double b11 = b11_row * ex_prev[i];
        fft::Complex sx = b10 * nx[j] + b11 * px[h];
        fft::Complex sy = b10 * ny[j] + b11 * py[h];
        fft::Complex sz = b10 * nz[j] + b11 * pz[h];
        project_mode(kx[i], r.ky, r.kz, kx[i] * kx[i] + kyz, sx, sy, sz);
        ux[j] = (ux[j] + sx) * e;
        uy[j] = (uy[j] + sy) * e;
        uz[j] = (uz[j] + sz) * e;
        row_sum += std::norm(ux[j]) + std::norm(uy[j]) + std::norm(uz[j]);
      }
      return row_sum;
    });
    double total = local;
    MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_DOUBLE, MPI_SUM, g.comm());
    return std::isfinite(total);
  }
};

}  // namespace

std::unique_ptr<FluidScheme> make_ab2_integrating_factor() { return std::make_unique<Ab2IntegratingFactor>(); }

}  // namespace wingbeat::solver
