// Exponential AB2 (ETD2, Cox & Matthews 2002, variable step): û⁺ = E û + h φ1 N̂ +
// (h²/h0) φ2 (N̂ − N̂⁻), ETD1 on the first step. Same order and cost as the integrating factor,
// and its steady states are exact, which the integrating factor's are not (their error is
// O(ν|k|² dt)): for penalized steady flows.
#include <mpi.h>

#include <cmath>

#include "solver/fluid_scheme.hpp"

namespace wingbeat::solver {

namespace {

/// φ1(z) = (e^z − 1)/z and φ2(z) = (e^z − 1 − z)/z² from e^z, with Taylor series near 0 where
/// the quotients cancel (|z| < 1e-2: error below 1e-12).
inline void phi_functions(double z, double ez, double& phi1, double& phi2) {
  if (std::abs(z) < 1e-2) {
    phi1 = 1.0 + z * (0.5 + z * (1.0 / 6 + z * (1.0 / 24 + z / 120)));
    phi2 = 0.5 + z * (1.0 / 6 + z * (1.0 / 24 + z * (1.0 / 120 + z / 720)));
  } else {
    phi1 = (ez - 1.0) / z;
    phi2 = (ez - 1.0 - z) / (z * z);
  }
}

class Ab2Etd final : public FluidScheme {
 public:
  std::string description() const override { return "exponential AB2 (ETD2)"; }
  bool uses_history() const override { return true; }

  bool advance(SchemeStep& s) override {
    return advance_ab2(s, [](SchemeStep& step) { return update(step); });
  }

 private:
  static bool update(SchemeStep& s) {
    // û ← E û + P[(h φ1 + (h²/h0) φ2) N̂ⁿ − (h²/h0) φ2 N̂ⁿ⁻¹], h = dt1, h0 = dt0 (ETD1 without
    // history). E comes from the 1-D tables as in the integrating-factor update.
    const grid::Grid& g = s.grid;
    const auto& kx = g.k(2);
    const auto& kx2 = g.k2(2);
    const auto& qx = s.factor_now.q_x();
    const auto& ex = s.factor_now.x_table();
    const int nk = s.rows.nk;  // the modes outside the box stay zero
    const double h = s.dt, r = s.last_dt > 0.0 ? s.dt * s.dt / s.last_dt : 0.0, nu = s.nu;
    fft::Complex *ux = s.uhat[0].spectral(), *uy = s.uhat[1].spectral(), *uz = s.uhat[2].spectral();
    const fft::Complex *nx = s.rhs[0].spectral(), *ny = s.rhs[1].spectral(), *nz = s.rhs[2].spectral();
    const fft::Complex *px = s.history[0].data(), *py = s.history[1].data(), *pz = s.history[2].data();
    const double local = ops::sum_over_rows(g, s.rows, [&](const ops::SpectralRow& row) {
      const double e_row = s.factor_now.row(row.a, row.b), q_row = s.factor_now.row_q(row.a, row.b);
      const double kyz = row.ky * row.ky + row.kz * row.kz, kyz2 = row.ky2 + row.kz2;
      double row_sum = 0.0;
      for (int i = 0; i < nk; ++i) {
        const std::size_t j = row.offset + i, hi = row.box * nk + i;
        if (!ops::DealiasMask::keeps(q_row + qx[i])) {
          ux[j] = uy[j] = uz[j] = 0.0;
          continue;
        }
        const double e = e_row * ex[i], z = -nu * (kx2[i] + kyz2) * h;
        double phi1, phi2;
        phi_functions(z, e, phi1, phi2);
        const double a_now = h * phi1 + r * phi2, a_prev = -r * phi2;
        fft::Complex sx = a_now * nx[j] + a_prev * px[hi];
        fft::Complex sy = a_now * ny[j] + a_prev * py[hi];
        fft::Complex sz = a_now * nz[j] + a_prev * pz[hi];
        project_mode(kx[i], row.ky, row.kz, kx[i] * kx[i] + kyz, sx, sy, sz);
        ux[j] = e * ux[j] + sx;
        uy[j] = e * uy[j] + sy;
        uz[j] = e * uz[j] + sz;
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

std::unique_ptr<FluidScheme> make_ab2_etd() { return std::make_unique<Ab2Etd>(); }

}  // namespace wingbeat::solver
