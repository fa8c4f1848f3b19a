#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "solver/fluid_scheme.hpp"

namespace wingbeat::solver {

const std::vector<FluidSchemeEntry>& fluid_schemes() {
  // The one list: the schema's allowed iTimeMethodFluid names and the order study read it.
  static const std::vector<FluidSchemeEntry> list = {
      {"AB2", 2, "AB2 with the viscous integrating factor (FLUSI)", make_ab2_integrating_factor, true},
      {"AB2_ETD", 2, "exponential AB2: exact steady states (Wingbeat)", make_ab2_etd, true},
      {"RK2", 2, "Heun's RK2 with the integrating factor (FLUSI)", make_rk2_integrating_factor, false},
      {"RK4", 4, "classical RK4 with explicit diffusion, dt <= 0.5 dx^2/nu (FLUSI)", make_rk4_explicit_diffusion, false},
  };
  return list;
}

const FluidSchemeEntry& fluid_scheme(const std::string& key) {
  for (const auto& e : fluid_schemes())
    if (e.key == key) return e;
  std::string names;
  for (const auto& e : fluid_schemes()) names += (names.empty() ? "" : ", ") + e.key;
  throw std::invalid_argument("unknown fluid time scheme '" + key + "' (allowed: " + names + ")");
}

bool advance_ab2(SchemeStep& step, const std::function<bool(SchemeStep&)>& update) {
  step.factor_now.set_dt(step.dt);
  if (!update(step)) {
    step.rebuild_from_physical();
    return false;
  }
  save_box_rows(step, step.rhs, step.history);
  std::swap(step.factor_now, step.factor_prev);
  return true;
}

void save_box_rows(const SchemeStep& step, const fft::VectorField& from, BoxStorage& store) {
  const int nk = step.rows.nk;
  for (int c = 0; c < 3; ++c) {
    store[c].resize(step.rows.modes());
    const fft::Complex* f = from[c].spectral();
    fft::Complex* s = store[c].data();
    ops::for_each_row(step.grid, step.rows, [&](const ops::SpectralRow& r) {
      std::copy(f + r.offset, f + r.offset + nk, s + r.box * nk);
    });
  }
}

void load_box_rows(const SchemeStep& step, const BoxStorage& store, fft::VectorField& to) {
  const int nk = step.rows.nk;
  for (int c = 0; c < 3; ++c) {
    const fft::Complex* s = store[c].data();
    fft::Complex* t = to[c].spectral();
    ops::for_each_row(step.grid, step.rows, [&](const ops::SpectralRow& r) {
      std::copy(s + r.box * nk, s + (r.box + 1) * nk, t + r.offset);
    });
  }
}

double box_norm2(const SchemeStep& step, const fft::VectorField& v) {
  const int nk = step.rows.nk;
  const fft::Complex *x = v[0].spectral(), *y = v[1].spectral(), *z = v[2].spectral();
  double total = ops::sum_over_rows(step.grid, step.rows, [&](const ops::SpectralRow& r) {
    double s = 0.0;
    for (int i = 0; i < nk; ++i) {
      const std::size_t j = r.offset + i;
      s += std::norm(x[j]) + std::norm(y[j]) + std::norm(z[j]);
    }
    return s;
  });
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_DOUBLE, MPI_SUM, step.grid.comm());
  return total;
}

}  // namespace wingbeat::solver
