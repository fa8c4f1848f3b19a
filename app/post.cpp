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
#include "commands.hpp"
#include "io/time_series.hpp"
#include "insect/bee_units.hpp"
#include "post/cycle_average.hpp"
#include "post/ensemble.hpp"

namespace wingbeat::app {

/// `post bee-units`: the [Insects] lines of a free-flight case file for the bee (MODEL.md §5.6).
int post_bee_units(const std::vector<std::string>& args) {
  insect::PhysicalBee bee;
  try {
    const Options o = parse(args, post_command_named("bee-units").options);
    if (!o.positional.empty()) throw std::invalid_argument("unexpected argument '" + o.positional.front() + "'");
    bee.air_density = o.real("--rho", bee.air_density);
    if (o.has("--mass-mg")) bee.mass_kg = o.real("--mass-mg") * 1e-6;
    if (o.has("--R-mm")) bee.wing_length_m = o.real("--R-mm") * 1e-3;
    bee.frequency_hz = o.real("--f-hz", bee.frequency_hz);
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
    std::fprintf(stderr, "wingbeat post bee-units: %s\n%s", e.what(), post_usage_hint("bee-units").c_str());
    return 2;
  }
}

int post_cycle_average(const std::vector<std::string>& args) {
  try {
    const Options o = parse(args, post_command_named("cycle-average").options);
    if (o.positional.size() > 1) throw std::invalid_argument("unexpected argument '" + o.positional[1] + "'");
    if (o.positional.empty()) throw std::invalid_argument("no .t file given");
    const std::string file = o.positional[0];
    const double period = o.real("--period", 1.0), t0 = o.real("--t0", 0.0);
    std::string out = o.text("--out", "");
    if (!(period > 0.0)) throw std::invalid_argument("--period " + std::to_string(period) + ": must be > 0");
    if (out.empty()) out = (file.size() > 2 && file.substr(file.size() - 2) == ".t" ? file.substr(0, file.size() - 2) : file) + "_cycles.t";

    refuse_to_replace({out}, o);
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
    std::fprintf(stderr, "wingbeat post cycle-average: %s\n%s", e.what(), post_usage_hint("cycle-average").c_str());
    return 2;
  }
}

}  // namespace wingbeat::app
