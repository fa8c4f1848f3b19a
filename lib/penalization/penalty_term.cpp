#include "penalization/penalty_term.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "penalization/smooth_step.hpp"

namespace wingbeat::penal {

Penalization::Penalization(const MaskStore& store, double c_eta, double cfl_eta, Vec centre, bool unsteady,
                           int colours)
    : store_(store), c_eta_(c_eta), cfl_eta_(cfl_eta), owner_centre_(static_cast<std::size_t>(colours), centre),
      part_centre_(static_cast<std::size_t>(colours), centre), unsteady_(unsteady),
      parts_(static_cast<std::size_t>(colours)) {
  if (colours < 1 || colours > 127) throw std::invalid_argument("penalization: colours must be in [1, 127]");
}

std::string Penalization::name() const {
  char b[160];
  std::snprintf(b, sizeof b, "penalization -chi/C_eta (u - u_s), C_eta = %.4g, %zu region(s)%s", c_eta_,
                store_.regions().size(), unsteady_ ? ", unsteady corrections" : "");
  return b;
}

void Penalization::observe_vorticity(const fft::VectorField&, const fft::VectorField& omega, double) {
  omega2_local_ = {};
  const double dv = store_.grid().cell_volume();
  for (const auto& region : store_.regions())
    region.for_each_solid_point([&](std::size_t k, std::size_t p, int, int, int) {
      const double chi = region.chi(k);
      const double w = (2.0 - chi) * chi * dv;
      for (int c = 0; c < 3; ++c) omega2_local_[c] += w * omega[c].real()[p] * omega[c].real()[p];
    });
}

void Penalization::add_physical(solver::PhysicalRhs& rhs) {
  const grid::Grid& g = store_.grid();
  const double inv = 1.0 / c_eta_, dv = g.cell_volume();
  const std::array<double, 3> d{g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)};
  const std::array<double, 3> L{g.length(grid::X), g.length(grid::Y), g.length(grid::Z)};
  // Per colour: F(3) M(3) chi_us(3) r_chi_us(3) penal_power volume Mc(3) rc_chi_us(3) — summed;
  // residual — min. M and r_chi_us about the part's centre, Mc and rc_chi_us about the centre.
  constexpr int kSums = 20;
  // Then, for every colour together: ½Σ(2χ−χ²)u² (3), Σ(2χ−χ²)ω² (3), penalization power (3).
  constexpr int kMasked = 9;
  const int colours = this->colours();
  std::vector<double> sums(static_cast<std::size_t>(colours * kSums + kMasked), 0.0);
  double* masked = &sums[static_cast<std::size_t>(colours * kSums)];
  for (int c = 0; c < 3; ++c) masked[3 + c] = omega2_local_[c];
  std::vector<double> residual(static_cast<std::size_t>(colours), std::numeric_limits<double>::infinity());
  double* n[3] = {rhs.n[0].real(), rhs.n[1].real(), rhs.n[2].real()};
  const double* u[3] = {rhs.u[0].real(), rhs.u[1].real(), rhs.u[2].real()};
  for (const auto& region : store_.regions()) {
    region.for_each_solid_point([&](std::size_t k, std::size_t p, int i, int j, int kz) {
      const double chi = region.chi(k);
      Vec f{}, us{};
      double diff2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        us[c] = region.us(c, k);
        const double du = u[c][p] - us[c];
        f[c] = chi * inv * du;
        n[c][p] -= rhs.scale * f[c];
        diff2 += du * du;
      }
      if (rhs.diagnostic) return;
      const double hidden = 0.5 * (2.0 - chi) * chi * dv;
      for (int c = 0; c < 3; ++c) {
        masked[c] += hidden * u[c][p] * u[c][p];
        masked[6 + c] -= us[c] * f[c] * dv;
      }
      const int ijk[3] = {i, j, kz};
      // A point two wings share (MaskRegion::draw) gives each half of its loads.
      const int colour = region.colour(k), partner = region.partner(k);
      const int owners[2] = {colour, partner};
      const double w = partner == 0 ? 1.0 : 0.5;
      for (int o = 0; o < (partner == 0 ? 1 : 2); ++o) {
        const int col = owners[o];  // < colours(): the insect term checks its block at construction
        Vec r, rc;
        for (int a = 0; a < 3; ++a) {
          r[a] = periodic_offset(ijk[a] * d[a], part_centre_[col][a], L[a]);
          rc[a] = periodic_offset(ijk[a] * d[a], owner_centre_[col][a], L[a]);
        }
        double* s = &sums[static_cast<std::size_t>(col * kSums)];
        const Vec cu{w * chi * us[0], w * chi * us[1], w * chi * us[2]};
        const Vec fw{w * f[0], w * f[1], w * f[2]};
        auto cross = [](const Vec& a, const Vec& b) {
          return Vec{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        };
        // About the owner's centre: the same numbers where the part's centre is it (a body, a
        // sphere), so that a one-part solid's total equals its part bit for bit.
        const bool own_centre = part_centre_[col] == owner_centre_[col];
        const Vec m = cross(r, fw), rcu = cross(r, cu);
        const Vec mc = own_centre ? m : cross(rc, fw), rccu = own_centre ? rcu : cross(rc, cu);
        for (int c = 0; c < 3; ++c) {
          s[c] += fw[c] * dv, s[3 + c] += m[c] * dv, s[6 + c] += cu[c] * dv, s[9 + c] += rcu[c] * dv;
          s[14 + c] += mc[c] * dv, s[17 + c] += rccu[c] * dv;
          s[12] -= us[c] * fw[c] * dv;
        }
        s[13] += w * chi * dv;
        residual[static_cast<std::size_t>(col)] = std::min(residual[static_cast<std::size_t>(col)], std::sqrt(diff2));
      }
    });
  }
  if (rhs.diagnostic) return;
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, g.comm());
  MPI_Allreduce(MPI_IN_PLACE, residual.data(), colours, MPI_DOUBLE, MPI_MIN, g.comm());
  const double dt = rhs.t - t_;  // NaN on the first call: no unsteady correction then
  for (int col = 0; col < colours; ++col) {
    PartLoads& pl = parts_[static_cast<std::size_t>(col)];
    const double* s = &sums[static_cast<std::size_t>(col * kSums)];
    Vec chi_us, r_chi_us, rc_chi_us;
    for (int c = 0; c < 3; ++c) chi_us[c] = s[6 + c], r_chi_us[c] = s[9 + c], rc_chi_us[c] = s[17 + c];
    const bool differentiate = unsteady_ && std::isfinite(dt) && dt > 0.0;
    for (int c = 0; c < 3; ++c) {
      pl.force[c] = s[c];
      pl.moment[c] = s[3 + c];
      pl.moment_c[c] = s[14 + c];
      if (dt == 0.0) continue;  // the same time again (after a restart): the corrections stand
      pl.force_unst[c] = differentiate ? (chi_us[c] - pl.chi_us[c]) / dt : 0.0;
      pl.moment_unst[c] = differentiate ? (r_chi_us[c] - pl.r_chi_us[c]) / dt : 0.0;
      pl.moment_c_unst[c] = differentiate ? (rc_chi_us[c] - pl.rc_chi_us[c]) / dt : 0.0;
    }
    pl.chi_us = chi_us, pl.r_chi_us = r_chi_us, pl.rc_chi_us = rc_chi_us;
    pl.penal_power = s[12];
    pl.volume = s[13];
    pl.residual = residual[static_cast<std::size_t>(col)];
  }
  for (int c = 0; c < 3; ++c)
    masked_.u2[c] = masked[c], masked_.omega2[c] = masked[3 + c], masked_.penal_power[c] = masked[6 + c];
  t_ = rhs.t;
}

namespace {
// The per-colour vectors a restart needs, in the order save_state() writes them.
std::array<Vec*, 6> history_vectors(PartLoads& p) {
  return {&p.chi_us, &p.r_chi_us, &p.rc_chi_us, &p.force_unst, &p.moment_unst, &p.moment_c_unst};
}
}  // namespace

std::vector<double> Penalization::save_state() const {
  std::vector<double> h{t_};
  for (auto p : parts_)
    for (const Vec* v : history_vectors(p)) h.insert(h.end(), v->begin(), v->end());
  return h;
}

void Penalization::restore_state(const std::vector<double>& h) {
  const std::size_t expected = 1 + parts_.size() * 6 * 3;
  if (h.size() != expected)
    throw std::invalid_argument("penalization history of " + std::to_string(h.size()) + " values, expected " +
                                std::to_string(expected) + " (" + std::to_string(parts_.size()) + " colours)");
  t_ = h[0];
  std::size_t k = 1;
  for (auto& p : parts_)
    for (Vec* v : history_vectors(p))
      for (double& x : *v) x = h[k++];
}

PartLoads Penalization::total() const { return total(1, colours() - 1); }

PartLoads Penalization::total(int first, int count) const {
  PartLoads t;
  t.residual = std::numeric_limits<double>::infinity();
  for (int col = first; col < first + count; ++col) {
    const PartLoads& p = part(col);
    for (int c = 0; c < 3; ++c) {
      t.force[c] += p.force[c], t.force_unst[c] += p.force_unst[c];
      t.moment[c] += p.moment_c[c], t.moment_unst[c] += p.moment_c_unst[c];  // about the centre
      t.chi_us[c] += p.chi_us[c], t.r_chi_us[c] += p.r_chi_us[c];
    }
    t.aero_power += p.aero_power, t.inertial_power += p.inertial_power;
    t.penal_power += p.penal_power, t.volume += p.volume;
    t.residual = std::min(t.residual, p.residual);
  }
  return t;
}

Vec Penalization::total_force_all_colours() const {
  Vec f{};
  for (const auto& p : parts_)
    for (int c = 0; c < 3; ++c) f[c] += p.force[c];
  return f;
}

}  // namespace wingbeat::penal
