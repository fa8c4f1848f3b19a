#include "scalar/passive_scalar.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "penalization/smooth_step.hpp"

namespace wingbeat::scalar {

namespace {

// Tam & Webb's optimized first derivative (a₋₃ .. a₃, a₀ = 0; 4th order), as FLUSI's
// passive_scalar.f90 has it, and the 4th-order central second derivative.
constexpr double kA[7] = {-0.02651995, +0.18941314, -0.79926643, 0.0, 0.79926643, -0.18941314, 0.02651995};
constexpr double kB[5] = {-1.0 / 12.0, 4.0 / 3.0, -5.0 / 2.0, 4.0 / 3.0, -1.0 / 12.0};
constexpr int kWidth = 3;

// A scalar above this fails (FLUSI's test in cal_nlk_scalar).
constexpr double kFailAbove = 1.0e4;

}  // namespace

const std::vector<std::string>& inicond_names() {
  static const std::vector<std::string> names{"right_left_discontinuous", "right_left_smooth", "right_left_smooth2",
                                              "cosine", "Kadoch2012", "empty"};
  return names;
}

Inicond parse_inicond(const std::string& name) {
  const auto& names = inicond_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<Inicond>(k);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown scalar initial condition '" + name + "' (allowed: " + list + ")");
}

ScalarOperator::ScalarOperator(const grid::Grid& g, DiffusivityGradient gradient)
    : g_(g), gradient_(gradient), halo_(g, kWidth) {
  const int nx = g.n(grid::X), ny = g.n(grid::Y);
  xwrap_.resize(7 * static_cast<std::size_t>(nx));
  ywrap_.resize(7 * static_cast<std::size_t>(ny));
  for (int d = -kWidth; d <= kWidth; ++d) {
    for (int i = 0; i < nx; ++i) xwrap_[static_cast<std::size_t>(d + kWidth) * nx + i] = ((i + d) % nx + nx) % nx;
    for (int j = 0; j < ny; ++j) ywrap_[static_cast<std::size_t>(d + kWidth) * ny + j] = ((j + d) % ny + ny) % ny;
  }
}

void ScalarOperator::evaluate(const ScalarParameters& p, const fft::Field& phi, const std::vector<double>& phi_halo,
                              const fft::VectorField& u, const fft::Field* chi, const std::vector<double>* chi_halo,
                              const penal::MaskStore* store, double c_eta, fft::Field& rhs) const {
  const int nx = g_.n(grid::X), ny = g_.n(grid::Y), nzl = g_.z_count(), px = g_.padded_nx();
  const double dxi[3] = {1.0 / g_.spacing(grid::X), 1.0 / g_.spacing(grid::Y), 1.0 / g_.spacing(grid::Z)};
  const double dx2i[3] = {dxi[0] * dxi[0], dxi[1] * dxi[1], dxi[2] * dxi[2]};
  const double kappa = p.kappa, eps = p.eps;
  const bool flusi = gradient_ == DiffusivityGradient::flusi;
  const double *ux = u[0].real(), *uy = u[1].real(), *uz = u[2].real();
  double* out = rhs.real();
  const double* f = phi.real();

#pragma omp parallel for schedule(static)
  for (int zl = 0; zl < nzl; ++zl) {
    const double* fp[7];  // φ planes zl − 3 .. zl + 3
    const double* cp[7];  // χ planes
    for (int d = 0; d < 7; ++d) {
      fp[d] = halo_.plane(f, phi_halo, zl + d - kWidth);
      cp[d] = chi ? halo_.plane(chi->real(), *chi_halo, zl + d - kWidth) : nullptr;
    }
    for (int y = 0; y < ny; ++y) {
      std::size_t rows[7];  // offsets of rows y − 3 .. y + 3 in a plane
      for (int d = 0; d < 7; ++d) rows[d] = static_cast<std::size_t>(ywrap_[static_cast<std::size_t>(d) * ny + y]) * px;
      const std::size_t row = rows[kWidth];
      for (int x = 0; x < nx; ++x) {
        std::size_t xs[7];
        for (int d = 0; d < 7; ++d) xs[d] = static_cast<std::size_t>(xwrap_[static_cast<std::size_t>(d) * nx + x]);
        const std::size_t q = row + static_cast<std::size_t>(x);  // index within the plane
        const double* here = fp[kWidth] + row;
        double gx = 0.0, gy = 0.0, gz = 0.0;
        for (int d = 0; d < 7; ++d) {
          gx += kA[d] * here[xs[d]];
          gy += kA[d] * fp[kWidth][rows[d] + static_cast<std::size_t>(x)];
          gz += kA[d] * fp[d][q];
        }
        gx *= dxi[0], gy *= dxi[1], gz *= dxi[2];
        double gxx = 0.0, gyy = 0.0, gzz = 0.0;
        for (int d = 0; d < 5; ++d) {
          gxx += kB[d] * here[xs[d + 1]];
          gyy += kB[d] * fp[kWidth][rows[d + 1] + static_cast<std::size_t>(x)];
          gzz += kB[d] * fp[d + 1][q];
        }
        gxx *= dx2i[0], gyy *= dx2i[1], gzz *= dx2i[2];
        const std::size_t P = static_cast<std::size_t>(zl) * ny * px + q;
        double c = 0.0, cx = 0.0, cy = 0.0, cz = 0.0;
        if (chi) {
          c = cp[kWidth][q];
          const double* chere = cp[kWidth] + row;
          for (int d = 0; d < 7; ++d) {
            cx += kA[d] * chere[xs[d]];
            cy += kA[d] * cp[kWidth][rows[d] + static_cast<std::size_t>(x)];
            cz += kA[d] * cp[d][q];
          }
          cx *= dxi[0], cy *= dxi[1], cz *= dxi[2];
        }
        const double D = kappa * (1.0 - c) + eps * c;
        // ∂D per direction: exact (ε − κ)∂χ, or FLUSI's κ(1 − ∂χ) + ε∂χ.
        const double Dx = flusi ? kappa * (1.0 - cx) + eps * cx : (eps - kappa) * cx;
        const double Dy = flusi ? kappa * (1.0 - cy) + eps * cy : (eps - kappa) * cy;
        const double Dz = flusi ? kappa * (1.0 - cz) + eps * cz : (eps - kappa) * cz;
        // −χ u_s·∇φ is added below at the solid points (u_s lives in the mask's regions).
        const double wx = -((1.0 - c) * ux[P]), wy = -((1.0 - c) * uy[P]), wz = -((1.0 - c) * uz[P]);
        out[P] = wx * gx + wy * gy + wz * gz + Dx * gx + D * gxx + Dy * gy + D * gyy + Dz * gz + D * gzz;
      }
    }
  }

  // −χ u_s·∇φ where a solid moves: each point of the region that is its (the max rule).
  if (store) {
    for (const auto& region : store->regions()) {
      region.for_each_solid_point([&](std::size_t k, std::size_t P, int i, int j, int kz) {
        const double usx = region.us(0, k), usy = region.us(1, k), usz = region.us(2, k);
        if (usx == 0.0 && usy == 0.0 && usz == 0.0) return;
        const int zl = kz - g_.z_begin();
        const std::size_t row = static_cast<std::size_t>(j) * px;
        double gx = 0.0, gy = 0.0, gz = 0.0;
        for (int d = 0; d < 7; ++d) {
          gx += kA[d] * f[P - static_cast<std::size_t>(i) + static_cast<std::size_t>(xwrap_[static_cast<std::size_t>(d) * nx + i])];
          gy += kA[d] * halo_.plane(f, phi_halo, zl)[static_cast<std::size_t>(ywrap_[static_cast<std::size_t>(d) * ny + j]) * px + i];
          gz += kA[d] * halo_.plane(f, phi_halo, zl + d - kWidth)[row + static_cast<std::size_t>(i)];
        }
        const double c = region.chi(k);
        out[P] -= c * (usx * gx * dxi[0] + usy * gy * dxi[1] + usz * gz * dxi[2]);
      });
    }
  }

  if (p.gauss_blob) {
    const double dx = g_.spacing(grid::X), dy = g_.spacing(grid::Y), dz = g_.spacing(grid::Z);
    for (int zl = 0; zl < nzl; ++zl)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const double X = x * dx, Y = y * dy, Z = (g_.z_begin() + zl) * dz;
          const double R = (X - p.blob[0]) * (X - p.blob[0]) + (Y - p.blob[1]) * (Y - p.blob[1]) +
                           (Z - p.blob[2]) * (Z - p.blob[2]);
          const double m = std::exp(-R / p.blob[3]);
          const std::size_t P = g_.physical_index(zl, y, x);
          if (m > 1e-4) out[P] += -m * (f[P] - 1.0) / c_eta;
        }
  }
}

PassiveScalars::PassiveScalars(const grid::Grid& g, PassiveScalarParameters p, const penal::MaskStore* store)
    : g_(g), p_(std::move(p)), store_(store), op_(g, p_.gradient) {
  if (p_.scalars.empty() || p_.scalars.size() > 9) throw std::invalid_argument("PassiveScalars: 1 .. 9 scalars");
  for (std::size_t j = 0; j < p_.scalars.size(); ++j) {
    phi_.emplace_back(g), rhs_now_.emplace_back(g), rhs_prev_.emplace_back(g);
  }
  if (store_) chi_ = fft::Field(g);
}

std::string PassiveScalars::name() const {
  std::string s = "passive scalar: " + std::to_string(count()) + " field(s), 4th-order finite differences, AB2 (FLUSI); kappa =";
  char b[32];
  for (const auto& q : p_.scalars) {
    std::snprintf(b, sizeof b, " %g", q.kappa);
    s.append(b);
  }
  s.append(p_.gradient == DiffusivityGradient::flusi ? "; grad D as FLUSI" : "; grad D exact");
  return s;
}

void PassiveScalars::set_initial_condition() {
  if (store_) store_->fill_mask(chi_);
  const int nx = g_.n(grid::X), ny = g_.n(grid::Y);
  const double dx = g_.spacing(grid::X), dy = g_.spacing(grid::Y), dz = g_.spacing(grid::Z);
  const double xl = g_.length(grid::X), yl = g_.length(grid::Y), zl_ = g_.length(grid::Z);
  const double pi = std::numbers::pi;
  for (std::size_t j = 0; j < phi_.size(); ++j) {
    fft::Field& phi = phi_[j];
    phi.fill_zero();
    double* v = phi.real();
    const Inicond ic = p_.scalars[j].inicond;
    for (int zl = 0; zl < g_.z_count(); ++zl)
      for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
          const std::size_t P = g_.physical_index(zl, iy, ix);
          const double x = ix * dx, y = iy * dy, z = (g_.z_begin() + zl) * dz;
          const double solid = store_ ? chi_.real()[P] : 0.0;
          double value = 0.0;
          switch (ic) {
            case Inicond::right_left_discontinuous: value = (y > 0.5 * yl ? 1.0 : 0.0) * (1.0 - solid); break;
            case Inicond::right_left_smooth:
              value = penal::smooth_step(std::abs(y - 0.5 * yl), 0.25 * yl, 4.0 * dy) * (1.0 - solid);
              break;
            case Inicond::right_left_smooth2:
              value = penal::smooth_step(std::abs(z - 0.5 * zl_), 0.25 * zl_, 2.0 * dz) * (1.0 - solid);
              break;
            case Inicond::cosine: value = std::cos(pi * (x - 0.5 * xl)) + std::cos(4.0 * pi * (x - 0.5 * xl)); break;
            case Inicond::kadoch2012: {
              const double yy = y - 1.0 - p_.size, zz = z - 1.0 - p_.size;
              value = std::cos(pi * zz) * (std::cos(4.0 * pi * yy) + std::cos(pi * yy));
              break;
            }
            case Inicond::empty: value = 0.0; break;
          }
          v[P] = value;
        }
    rhs_prev_[j].fill_zero();
  }
  last_dt_ = 0.0;
  initialized_ = true;
}

void PassiveScalars::add_physical(solver::PhysicalRhs& rhs) {
  // A diagnostic evaluation (the pressure output) must not replace the step's Rₙ.
  if (rhs.diagnostic || failed_) return;
  if (!initialized_) set_initial_condition();
  // FLUSI's sanity test: a scalar above 1e4 fails (Wingbeat: a NaN or inf too); with
  // stop_on_fail the run ends, else the scalars are no longer computed.
  double worst = -std::numeric_limits<double>::infinity();
  int bad = 0;
  for (const auto& phi : phi_) {
    const double* v = phi.real();
    for (int zl = 0; zl < g_.z_count(); ++zl)
      for (int y = 0; y < g_.n(grid::Y); ++y)
        for (int x = 0; x < g_.n(grid::X); ++x) {
          const double value = v[g_.physical_index(zl, y, x)];
          if (!std::isfinite(value)) bad = 1;
          else worst = std::max(worst, value);
        }
  }
  double global[2] = {worst, static_cast<double>(bad)};
  MPI_Allreduce(MPI_IN_PLACE, global, 2, MPI_DOUBLE, MPI_MAX, g_.comm());
  if (global[0] > kFailAbove || global[1] > 0.0) {
    char b[200];
    std::snprintf(b, sizeof b, "passive scalar failed at t = %.6g (max = %.6g%s)", rhs.t, global[0],
                  global[1] > 0.0 ? ", values not finite" : "");
    if (p_.stop_on_fail) throw ScalarFailure(std::string(b) + ": [PassiveScalar] stop_on_fail=yes ends the run");
    if (g_.rank() == 0) std::printf("warning: %s; the scalars are no longer computed (stop_on_fail=no)\n", b);
    failed_ = true;
    pending_ = false;
    return;
  }
  const fft::Field* chi = nullptr;
  if (store_) {
    store_->fill_mask(chi_);
    op_.exchange(chi_, chi_halo_);
    chi = &chi_;
  }
  for (std::size_t j = 0; j < phi_.size(); ++j) {
    op_.exchange(phi_[j], phi_halo_);
    op_.evaluate(p_.scalars[j], phi_[j], phi_halo_, rhs.u, chi, store_ ? &chi_halo_ : nullptr, store_, p_.c_eta,
                 rhs_now_[j]);
  }
  t_rhs_ = rhs.t;
  pending_ = true;
}

void PassiveScalars::after_step(fft::VectorField& /*uhat*/, double t) {
  if (!pending_) return;
  pending_ = false;
  const double dt = t - t_rhs_;
  // FLUSI's euler_startup on the first step, then adamsbashforth's b10, b11 (no integrating factor).
  const bool euler = !(last_dt_ > 0.0);
  const double b10 = euler ? dt : dt / last_dt_ * (0.5 * dt + last_dt_);
  const double b11 = euler ? 0.0 : -0.5 * dt * dt / last_dt_;
  for (std::size_t j = 0; j < phi_.size(); ++j) {
    double* v = phi_[j].real();
    const double *r0 = rhs_now_[j].real(), *r1 = rhs_prev_[j].real();
    for (int zl = 0; zl < g_.z_count(); ++zl)
      for (int y = 0; y < g_.n(grid::Y); ++y) {
        const std::size_t row = g_.physical_index(zl, y, 0);
        for (int x = 0; x < g_.n(grid::X); ++x) v[row + x] = v[row + x] + b10 * r0[row + x] + b11 * r1[row + x];
      }
    rhs_now_[j].swap(rhs_prev_[j]);  // Rₙ becomes the next step's Rₙ₋₁
  }
  last_dt_ = dt;
}

std::vector<double> PassiveScalars::save_state() const {
  return {last_dt_, failed_ ? 1.0 : 0.0, initialized_ ? 1.0 : 0.0, static_cast<double>(count())};
}

void PassiveScalars::restore_state(const std::vector<double>& values) {
  if (values.size() != 4 || values[3] != count())
    throw std::invalid_argument("the passive scalars' state holds " + std::to_string(values.size()) +
                                " values, this run's has 4 for " + std::to_string(count()) + " scalar(s)");
  last_dt_ = values[0], failed_ = values[1] != 0.0, initialized_ = values[2] != 0.0;
  pending_ = false;
}

std::vector<std::pair<std::string, fft::Field*>> PassiveScalars::checkpoint_fields() {
  std::vector<std::pair<std::string, fft::Field*>> fields;
  for (int j = 0; j < count(); ++j) {
    fields.emplace_back(field_name(j), &phi_[static_cast<std::size_t>(j)]);
    // FLUSI's backup names its history scalarJ_nlk0/1; this is the last right-hand side Rₙ₋₁.
    fields.emplace_back(field_name(j) + "_rhs_prev", &rhs_prev_[static_cast<std::size_t>(j)]);
  }
  return fields;
}

std::vector<double> PassiveScalars::series_row(int j, double t) const {
  const double* v = field(j).real();
  const double* c = store_ ? chi_.real() : nullptr;
  double sums[1] = {0.0}, maxi = -std::numeric_limits<double>::infinity();
  for (int zl = 0; zl < g_.z_count(); ++zl)
    for (int y = 0; y < g_.n(grid::Y); ++y)
      for (int x = 0; x < g_.n(grid::X); ++x) {
        const std::size_t P = g_.physical_index(zl, y, x);
        sums[0] += v[P] * (1.0 - (c ? c[P] : 0.0));
        maxi = std::max(maxi, v[P]);
      }
  MPI_Allreduce(MPI_IN_PLACE, sums, 1, MPI_DOUBLE, MPI_SUM, g_.comm());
  MPI_Allreduce(MPI_IN_PLACE, &maxi, 1, MPI_DOUBLE, MPI_MAX, g_.comm());
  return {t, sums[0] * g_.cell_volume(), maxi};
}

}  // namespace wingbeat::scalar
