// FLUSI regression of the insect mask (dry run, FLUSI's test insects_mask_BB_tethered): the
// bumblebee drawn from FLUSI's own parameter and kinematics files (read in place from
// ../shared/data/bumblebee/flusi_tests), its mask and solid velocity reduced to FLUSI's "key
// values" (max, min, mean, mean of squares, mean of (x+y+z) f; keyvalues.f90) at t = 0 … 1,
// against FLUSI's .ref files with FLUSI's rule (compare_key.f90): relative error < 1e-4,
// absolute where |ref| < 1e-7.
// FLUSI's dry run draws at the tsave times (0, 0.25, … 1) and, the body being tethered, draws
// it only once: each later call erases the wing-coloured points, and the body points a wing
// covered before are lost with them (delete_old_mask). Insect::redraw_like_flusi reproduces
// that, and matches every key value. Insect::draw, Wingbeat's mask, redraws body and wings
// at every time; it agrees at t = 0 and differs later by the lost body points (mask mean up to
// 0.6 %), which is reported, not asserted.
#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "insect/insect.hpp"
#include "io/ini_file.hpp"
#include "io/kinematics_file.hpp"
#include "penalization/mask_store.hpp"
#include "shared_data.hpp"

using namespace wingbeat;
namespace fs = std::filesystem;

namespace {

std::vector<double> numbers(const io::IniFile& ini, const std::string& section, const std::string& key) {
  std::vector<double> v;
  if (const auto* e = ini.find(section, key)) {
    std::string text = e->value;
    for (auto& c : text)
      if (c == 'd' || c == 'D') c = 'e';
    std::istringstream ss(text);
    for (double x; ss >> x;) v.push_back(x);
  }
  return v;
}

std::string text(const io::IniFile& ini, const std::string& section, const std::string& key) {
  const auto* e = ini.find(section, key);
  return e ? e->value : "";
}

/// FLUSI's key values of a full field (collective).
std::array<double, 5> key_values(const grid::Grid& g, const std::vector<double>& f) {
  double mx = -1e300, mn = 1e300, sums[3] = {0, 0, 0};
  const int nx = g.n(grid::X), ny = g.n(grid::Y);
  std::size_t p = 0;
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x, ++p) {
        const double v = f[p];
        mx = std::max(mx, v), mn = std::min(mn, v);
        const double X = x * g.length(grid::X) / nx, Y = y * g.length(grid::Y) / ny,
                     Z = (g.z_begin() + zl) * g.length(grid::Z) / g.n(grid::Z);
        sums[0] += v, sums[1] += v * v, sums[2] += (X + Y + Z) * v;
      }
  MPI_Allreduce(MPI_IN_PLACE, &mx, 1, MPI_DOUBLE, MPI_MAX, g.comm());
  MPI_Allreduce(MPI_IN_PLACE, &mn, 1, MPI_DOUBLE, MPI_MIN, g.comm());
  MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_DOUBLE, MPI_SUM, g.comm());
  const double n = static_cast<double>(g.points());
  return {mx, mn, sums[0] / n, sums[1] / n, sums[2] / n};
}

}  // namespace

TEST(FlusiRegression, BumblebeeMaskAndSolidVelocityMatchFlusisKeyValues) {
  const fs::path dir = test::shared_dir() / "data" / "bumblebee" / "flusi_tests" / "insects_mask_BB_tethered";
  if (!fs::exists(dir)) GTEST_SKIP() << "no " << dir << ": shared data absent, FLUSI regression skipped";
  const io::IniFile ini = io::IniFile::read((dir / "insect_test.ini").string());
  const double deg = std::numbers::pi / 180.0;
  const int n[3] = {static_cast<int>(numbers(ini, "Resolution", "nx")[0]), static_cast<int>(numbers(ini, "Resolution", "ny")[0]),
                    static_cast<int>(numbers(ini, "Resolution", "nz")[0])};
  const std::array<double, 3> L{numbers(ini, "Geometry", "xl")[0], numbers(ini, "Geometry", "yl")[0],
                                numbers(ini, "Geometry", "zl")[0]};
  grid::Grid g({{n[0], n[1], n[2]}, L}, MPI_COMM_WORLD);
  insect::InsectParameters p;
  const auto xc = numbers(ini, "Insects", "x0"), ypr = numbers(ini, "Insects", "yawpitchroll_0");
  p.centre = {xc[0], xc[1], xc[2]};
  p.attitude = {ypr[0] * deg, ypr[1] * deg, ypr[2] * deg};
  p.eta = numbers(ini, "Insects", "eta0")[0] * deg;
  const auto pl = numbers(ini, "Insects", "x_pivot_l"), pr = numbers(ini, "Insects", "x_pivot_r");
  p.pivot_left = {pl[0], pl[1], pl[2]}, p.pivot_right = {pr[0], pr[1], pr[2]};
  const std::string thickness = text(ini, "Insects", "WingThickness");  // "4.0*dx": FLUSI multiplies by dy
  p.wing_thickness = std::stod(thickness.substr(0, thickness.find('*'))) * g.spacing(grid::Y);
  p.smooth = g.spacing(grid::X);  // 1.0 * max(dx, dy, dz) on this cubic grid
  p.body = insect::make_bumblebee_body(insect::BodyDetails::all);
  p.periodic = text(ini, "Penalization", "periodic") == "yes";
  p.left = p.right = insect::fourier_motion(io::read_kinematics_file((dir / "kinematics.ini").string()));
  const insect::Insect bee(p, L);

  penal::MaskStore store(g);
  auto& region = store.add_region("insect", {0, 0, 0}, {n[0], n[1], n[2]});
  penal::MaskStore exact_store(g);
  auto& exact = exact_store.add_region("insect", {0, 0, 0}, {n[0], n[1], n[2]});
  double worst = 0.0, worst_exact = 0.0, worst_exact_t0 = 0.0;
  int compared = 0;
  for (int k = 0; k <= 4; ++k) {
    const double t = 0.25 * k;
    bee.redraw_like_flusi(region, t, k == 0);
    bee.draw(exact, t);
    const char* names[4] = {"mask", "usx", "usy", "usz"};
    for (int f = 0; f < 4; ++f) {
      char file[64];
      std::snprintf(file, sizeof file, "%s_%06d.ref", names[f], 250 * k);
      std::ifstream in(dir / file);
      ASSERT_TRUE(in) << file;
      std::array<double, 6> ref{};
      for (double& v : ref) in >> v;
      for (const penal::MaskRegion* r : {&region, &exact}) {
        // The region covers the box: its local points are in packed (z, y, x) order.
        std::vector<double> field(r->size());
        for (std::size_t q = 0; q < r->size(); ++q)  // FLUSI saves single precision
          field[q] = static_cast<float>(f == 0 ? r->chi(q) : r->us(f - 1, q));
        const auto mine = key_values(g, field);
        for (int i = 0; i < 5; ++i) {
          const double ri = ref[i + 1], diff = std::abs(mine[i] - ri);
          const double err = std::abs(ri) < 1e-7 ? diff : diff / std::abs(ri);
          if (r == &exact) {
            worst_exact = std::max(worst_exact, err);
            if (k == 0) worst_exact_t0 = std::max(worst_exact_t0, err);
            continue;
          }
          worst = std::max(worst, err);
          ++compared;
          EXPECT_LT(err, 1e-4) << file << " key " << i + 1 << ": " << mine[i] << " vs " << ri;
        }
      }
    }
  }
  EXPECT_LT(worst_exact_t0, 1e-4) << "at t = 0 both drawings are the same mask";
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("FLUSI insects_mask_BB_tethered: %d key values, max error %.3e with FLUSI's tethered redraw "
                "(pass rule 1e-4); Wingbeat's exact redraw: %.3e at t = 0, %.3e over t = 0..1\n",
                compared, worst, worst_exact_t0, worst_exact);
}
