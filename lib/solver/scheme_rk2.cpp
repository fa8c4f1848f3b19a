// FLUSI's RK2 (fluid_time_step.f90, rungekutta2): Heun's method with the viscous integrating
// factor E = exp(−ν|k|² dt),
//   u* = E (ûⁿ + dt N₀),   ûⁿ⁺¹ = u* + dt/2 (N₁ − E N₀),   N₀ = P N̂(ûⁿ, t), N₁ = P N̂(u*, t + dt),
// which is ûⁿ⁺¹ = E ûⁿ + dt/2 (E N₀ + N₁). Two right-hand sides per step, no history: the
// step starts itself and a restart needs nothing but û.
// Two deliberate differences to FLUSI's code, both zero for the steady masks of FLUSI's RK2
// tests: the second right-hand side is evaluated at t + dt (FLUSI passes t, which puts a moving
// solid half a step behind and makes its motion first order), and N₀ is damped by this step's
// E (FLUSI multiplies by the factor of the last dt before recomputing it, so at a change of dt
// its step is not Heun's).
#include <cmath>

#include "solver/fluid_scheme.hpp"

namespace wingbeat::solver {

namespace {

class Rk2IntegratingFactor final : public FluidScheme {
 public:
  std::string description() const override { return "RK2 (Heun) with integrating factor"; }
  bool uses_history() const override { return false; }
  std::size_t bytes() const override { return 3 * start_[0].size() * sizeof(fft::Complex); }

  bool advance(SchemeStep& s) override {
    save_box_rows(s, s.uhat, start_);  // for the undo of a non-finite step
    for (auto& h : s.history) h.resize(s.rows.modes());
    s.factor_now.set_dt(s.dt);
    const grid::Grid& g = s.grid;
    const auto& kx = g.k(2);
    const auto& qx = s.factor_now.q_x();
    const auto& ex = s.factor_now.x_table();
    const int nk = s.rows.nk;
    const double dt = s.dt;
    fft::Complex* u[3] = {s.uhat[0].spectral(), s.uhat[1].spectral(), s.uhat[2].spectral()};
    const fft::Complex* n[3] = {s.rhs[0].spectral(), s.rhs[1].spectral(), s.rhs[2].spectral()};
    fft::Complex* en0[3] = {s.history[0].data(), s.history[1].data(), s.history[2].data()};  // E N₀, this step's scratch
    // Stage 1: E N₀ kept, û ← E (û + dt N₀).
    ops::for_each_row(g, s.rows, [&](const ops::SpectralRow& r) {
      const double e_row = s.factor_now.row(r.a, r.b), q_row = s.factor_now.row_q(r.a, r.b);
      const double kyz = r.ky * r.ky + r.kz * r.kz;
      for (int i = 0; i < nk; ++i) {
        const std::size_t j = r.offset + i, h = r.box * nk + i;
        const double e = ops::DealiasMask::keeps(q_row + qx[i]) ? e_row * ex[i] : 0.0;
        fft::Complex sx = n[0][j], sy = n[1][j], sz = n[2][j];
        project_mode(kx[i], r.ky, r.kz, kx[i] * kx[i] + kyz, sx, sy, sz);
        en0[0][h] = e * sx, en0[1][h] = e * sy, en0[2][h] = e * sz;
        for (int c = 0; c < 3; ++c) u[c][j] = e * u[c][j] + dt * en0[c][h];
      }
    });
    s.evaluate(s.t + dt);
    // Stage 2: û ← u* + dt/2 (N₁ − E N₀) on the kept modes.
    ops::for_each_row(g, s.rows, [&](const ops::SpectralRow& r) {
      const double q_row = s.factor_now.row_q(r.a, r.b);
      const double kyz = r.ky * r.ky + r.kz * r.kz;
      for (int i = 0; i < nk; ++i) {
        if (!ops::DealiasMask::keeps(q_row + qx[i])) continue;  // û and E N₀ are 0 there
        const std::size_t j = r.offset + i, h = r.box * nk + i;
        fft::Complex sx = n[0][j], sy = n[1][j], sz = n[2][j];
        project_mode(kx[i], r.ky, r.kz, kx[i] * kx[i] + kyz, sx, sy, sz);
        u[0][j] += 0.5 * dt * (sx - en0[0][h]);
        u[1][j] += 0.5 * dt * (sy - en0[1][h]);
        u[2][j] += 0.5 * dt * (sz - en0[2][h]);
      }
    });
    if (std::isfinite(box_norm2(s, s.uhat))) return true;
    load_box_rows(s, start_, s.uhat);
    return false;
  }

 private:
  BoxStorage start_;
};

}  // namespace

std::unique_ptr<FluidScheme> make_rk2_integrating_factor() { return std::make_unique<Rk2IntegratingFactor>(); }

}  // namespace wingbeat::solver
