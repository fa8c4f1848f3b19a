// `wingbeat post cycle-average FILE`: per-wing-beat means of a forces file, normalized as the
// paper plots them; `wingbeat post bee-units`: the bee's physical numbers as FLUSI's
// nondimensional free-flight keys. The numbers come from lib/post and lib/insect; this file
// parses and prints.
#include "post.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "command_line.hpp"
#include "io/time_series.hpp"
#include "insect/bee_units.hpp"
#include "post/cycle_average.hpp"
#include "post/ensemble.hpp"

namespace wingbeat::app {

namespace {

constexpr const char* kPostUsage =
    "usage: wingbeat post cycle-average FILE.t [--period T] [--t0 T] [--out OUT.t]\n"
    "  per-beat means (trapezoidal, beats [t0 + kT, t0 + (k+1)T], default T = 1, t0 = 0) of every column;\n"
    "  for forces.t / forces_partN.t also (F + F_unst)/mg, (M + M_unst)/(mgR) and powers in W/kg.\n"
    "  Writes OUT.t (default FILE_cycles.t).\n"
    "       wingbeat post bee-units [--rho KG_M3] [--mass-mg M] [--R-mm R] [--f-hz F]\n"
    "  the bumblebee's mass, inertia and gravity as FLUSI's [Insects] keys (default: the paper's bee, rho 1.225).\n";

/// `post bee-units`: the [Insects] lines of a free-flight case file for the bee (MODEL.md §5.6).
int bee_units(const std::vector<std::string>& args) {
  insect::PhysicalBee bee;
  try {
    for (std::size_t i = 1; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (i + 1 >= args.size()) throw std::invalid_argument("option " + a + " needs a value");
      const double v = number(a, args[++i]);
      if (a == "--rho") bee.air_density = v;
      else if (a == "--mass-mg") bee.mass_kg = v * 1e-6;
      else if (a == "--R-mm") bee.wing_length_m = v * 1e-3;
      else if (a == "--f-hz") bee.frequency_hz = v;
      else throw std::invalid_argument("unknown option '" + a + "'");
    }
    const insect::FreeFlightUnits u = bee.free_flight_units();
    std::printf("; bee: m = %.6g mg, J_roll J_pitch J_yaw = %.6g %.6g %.6g kg m^2, R = %.6g mm, f = %.6g Hz,\n"
                "; g = %.6g m/s^2, air density rho = %.6g kg/m^3 (units rho R^3, rho R^5, R f^2)\n",
                bee.mass_kg * 1e6, bee.J_roll, bee.J_pitch, bee.J_yaw, bee.wing_length_m * 1e3, bee.frequency_hz,
                bee.gravity, bee.air_density);
    std::printf("[Insects]\nmass=%.6g;\ngravity=%.6g;\nJ_body_yawpitchroll=%.6g %.6g %.6g;\n", u.mass, u.gravity,
                u.J_yawpitchroll[0], u.J_yawpitchroll[1], u.J_yawpitchroll[2]);
    std::printf("; weight m g = %.6g rho R^4 f^2\n", bee.weight());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wingbeat post bee-units: %s\n%s", e.what(), kPostUsage);
    return 2;
  }
}

}  // namespace

int post(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "bee-units") return bee_units(args);
  if (args.empty() || args[0] != "cycle-average") {
    std::fprintf(stderr, "wingbeat post: %s\n%s", args.empty() ? "no post command given" : ("unknown post command '" + args[0] + "'").c_str(), kPostUsage);
    return 2;
  }
  std::string file, out;
  double period = 1.0, t0 = 0.0;
  try {
    for (std::size_t i = 1; i < args.size(); ++i) {
      const std::string& a = args[i];
      const bool has_value = i + 1 < args.size();
      if (a == "--period" && has_value) period = number(a, args[++i]);
      else if (a == "--t0" && has_value) t0 = number(a, args[++i]);
      else if (a == "--out" && has_value) out = args[++i];
      else if (!a.empty() && a[0] != '-' && file.empty()) file = a;
      else throw std::invalid_argument("unexpected argument '" + a + "'");
    }
    if (file.empty()) throw std::invalid_argument("no .t file given");
    if (!(period > 0.0)) throw std::invalid_argument("--period " + std::to_string(period) + ": must be > 0");
    if (out.empty()) out = (file.size() > 2 && file.substr(file.size() - 2) == ".t" ? file.substr(0, file.size() - 2) : file) + "_cycles.t";

    const post::TimeSeries series = post::read_time_series(file);
    const auto cycles = post::cycle_means(series, period, t0);
    const std::size_t n = series.rows.front().size();
    const bool forces = n == 15;  // FLUSI's forces columns (MODEL.md §8.2)
    const post::Bumblebee bee;
    const double mg = bee.weight(), wkg = bee.watts_per_kg();

    std::vector<std::string> columns{"cycle", "t_begin", "t_end"};
    for (std::size_t c = 1; c < n; ++c)
      columns.push_back("mean_" + (c < series.columns.size() ? series.columns[c] : "col" + std::to_string(c + 1)));
    if (forces)
      for (const char* name : {"Fx/mg", "Fy/mg", "Fz/mg", "Mx/mgR", "My/mgR", "Mz/mgR", "P_aero_W/kg", "P_inert_W/kg"})
        columns.push_back(name);
    io::TimeSeriesFile table(out, columns);

    std::printf("%s: %zu complete beat(s) of T = %g from t0 = %g\n", file.c_str(), cycles.size(), period, t0);
    if (forces) {
      std::printf("normalization (m = %.0f mg, R = %.1f mm, f = %.0f Hz, rho_air = %.3f kg/m^3, g = %.2f m/s^2):\n"
                  "  mg = %.4f rho R^4 f^2, mgR = %.4f rho R^5 f^2, 1 rho R^5 f^3 of power = %.4f W/kg\n"
                  "forces and moments include the unsteady corrections (F + F_unst, M + M_unst); global axes\n"
                  "(x downstream: thrust = -Fx; z up: lift = Fz)\n",
                  bee.mass_kg * 1e6, bee.wing_length_m * 1e3, bee.frequency_hz, bee.air_density, bee.gravity, mg, mg, wkg);
      std::printf("%6s %8s %8s %9s %9s %9s %9s %9s %9s %12s %12s\n", "cycle", "t_begin", "t_end", "Fx/mg", "Fy/mg",
                  "Fz/mg", "Mx/mgR", "My/mgR", "Mz/mgR", "P_aero W/kg", "P_inert W/kg");
    }
    for (const auto& c : cycles) {
      std::vector<double> row{static_cast<double>(c.cycle), c.t_begin, c.t_end};
      row.insert(row.end(), c.means.begin(), c.means.end());
      if (forces) {
        const std::array<double, 8> norm = post::normalized_loads(c.means, bee);
        row.insert(row.end(), norm.begin(), norm.end());
        std::printf("%6d %8.3f %8.3f %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %12.2f %12.2f\n", c.cycle, c.t_begin, c.t_end,
                    norm[0], norm[1], norm[2], norm[3], norm[4], norm[5], norm[6], norm[7]);
      } else {
        std::printf("%6d %8.3f %8.3f", c.cycle, c.t_begin, c.t_end);
        for (double v : c.means) std::printf(" %12.5e", v);
        std::printf("\n");
      }
      table.append(row);
    }
    table.flush();
    std::printf("wrote %s\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wingbeat post cycle-average: %s\n%s", e.what(), kPostUsage);
    return 2;
  }
}

}  // namespace wingbeat::app
