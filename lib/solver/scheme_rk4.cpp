// FLUSI's RK4 (fluid_time_step.f90, rungekutta4): the classical four-stage Runge–Kutta method
// with the viscous term explicit in each stage, k = P N̂(û, t) − ν|k|² û, so dt ≤ 0.5 dx²/ν
// (FLUSI's adjust_dt). Stages at t, t + dt/2, t + dt/2, t + dt; no history.
#include <cmath>

#include "solver/fluid_scheme.hpp"

namespace wingbeat::solver {

namespace {

class Rk4ExplicitDiffusion final : public FluidScheme {
 public:
  std::string description() const override { return "RK4 with explicit diffusion"; }
  bool uses_history() const override { return false; }
  std::size_t bytes() const override { return 3 * start_[0].size() * sizeof(fft::Complex); }
  double dt_limit(const grid::Grid& g, double nu) const override {
    return nu > 0.0 ? 0.5 * g.min_spacing() * g.min_spacing() / nu : 0.0;
  }

  bool advance(SchemeStep& s) override {
    save_box_rows(s, s.uhat, start_);  // ûⁿ: every stage starts from it
    for (auto& h : s.history) h.resize(s.rows.modes());
    // The sum ûⁿ + dt Σ bᵢ kᵢ builds up in the history's storage (this step's scratch).
    constexpr double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
    constexpr double a[4] = {0.5, 0.5, 1.0, 0.0};  // the next stage's û = ûⁿ + a dt k
    for (int stage = 0; stage < 4; ++stage) {
      if (stage > 0) s.evaluate(s.t + a[stage - 1] * s.dt);
      combine(s, stage, b[stage], a[stage]);
    }
    if (std::isfinite(box_norm2(s, s.uhat))) return true;
    load_box_rows(s, start_, s.uhat);
    return false;
  }

 private:
  /// k of this stage from rhs and û; the sum gains dt b k; û becomes the next stage's
  /// ûⁿ + dt a k, or the sum after the last stage.
  void combine(SchemeStep& s, int stage, double b, double a) {
    const grid::Grid& g = s.grid;
    const auto& kx = g.k(2);
    const auto& kx2 = g.k2(2);
    const auto& qx = s.factor_now.q_x();
    const int nk = s.rows.nk;
    const double dt = s.dt, nu = s.nu;
    fft::Complex* u[3] = {s.uhat[0].spectral(), s.uhat[1].spectral(), s.uhat[2].spectral()};
    const fft::Complex* n[3] = {s.rhs[0].spectral(), s.rhs[1].spectral(), s.rhs[2].spectral()};
    fft::Complex* sum[3] = {s.history[0].data(), s.history[1].data(), s.history[2].data()};
    const fft::Complex* u0[3] = {start_[0].data(), start_[1].data(), start_[2].data()};
    ops::for_each_row(g, s.rows, [&](const ops::SpectralRow& r) {
      const double q_row = s.factor_now.row_q(r.a, r.b);
      const double kyz = r.ky * r.ky + r.kz * r.kz, kyz2 = r.ky2 + r.kz2;
      for (int i = 0; i < nk; ++i) {
        const std::size_t j = r.offset + i, h = r.box * nk + i;
        if (!ops::DealiasMask::keeps(q_row + qx[i])) {
          u[0][j] = u[1][j] = u[2][j] = 0.0;
          continue;
        }
        fft::Complex k[3] = {n[0][j], n[1][j], n[2][j]};
        project_mode(kx[i], r.ky, r.kz, kx[i] * kx[i] + kyz, k[0], k[1], k[2]);
        const double diffusion = nu * (kx2[i] + kyz2);
        for (int c = 0; c < 3; ++c) {
          k[c] -= diffusion * u[c][j];
          const fft::Complex before = stage == 0 ? u0[c][h] : sum[c][h];
          sum[c][h] = before + dt * b * k[c];
          u[c][j] = stage == 3 ? sum[c][h] : u0[c][h] + dt * a * k[c];
        }
      }
    });
  }

  BoxStorage start_;
};

}  // namespace

std::unique_ptr<FluidScheme> make_rk4_explicit_diffusion() { return std::make_unique<Rk4ExplicitDiffusion>(); }

}  // namespace wingbeat::solver
