// Free-flight statistics of a campaign folder: reads body.t files, writes tables. The numbers
// come from lib/post (cycle means, interpolation, box statistics).
#include "post_campaign_free.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include "post/cycle_average.hpp"
#include "post/ensemble.hpp"

namespace wingbeat::app {

namespace fs = std::filesystem;

namespace {

// body.t (docs/guide/free_flight.md): time, yaw, pitch, roll [deg], Ω_b roll, pitch, yaw, |Ω_b| [deg/s],
// |u_b| [R f], |u_b|/u∞ (with a mean flow).
constexpr std::array<std::size_t, 4> kOmega{7, 4, 5, 6};  // |Ω_b| first
constexpr std::array<const char*, 4> kOmegaNames{"abs", "roll", "pitch", "yaw"};
constexpr std::array<std::size_t, 3> kAngles{1, 2, 3};
constexpr std::array<const char*, 3> kAngleNames{"yaw_deg", "pitch_deg", "roll_deg"};

struct Realization {
  std::string name;
  post::TimeSeries body;
};

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

}  // namespace

bool free_flight_tables(const std::vector<CampaignGroup>& groups, int first, int last, double period, const fs::path& out) {
  std::map<std::string, std::vector<Realization>> found;
  double t_end = 1e300;
  bool any = false;
  for (const auto& g : groups)
    for (const auto& run : g.runs) {
      if (!fs::exists(run / "body.t")) continue;
      any = true;
      Realization r{run.filename().string(), {}};
      try {
        r.body = post::read_time_series((run / "body.t").string());
      } catch (const std::exception& e) {
        std::printf("%s: %s (left out of the free-flight statistics)\n", (run / "body.t").c_str(), e.what());
        continue;
      }
      const double end = r.body.rows.empty() ? 0.0 : r.body.rows.back()[0];
      if (end < last * period - 1e-9 || r.body.rows.front().size() < 9) {
        std::printf("%s: ends at t = %g, before beat %d (left out of the free-flight statistics)\n",
                    (run / "body.t").c_str(), end, last);
        continue;
      }
      t_end = std::min(t_end, end);
      found[g.name].push_back(std::move(r));
    }
  if (!any) return false;
  if (found.empty()) throw std::runtime_error("free flight: no body.t reaches beat " + std::to_string(last));

  // The common grid: every 1/100 of a beat up to the shortest run's end.
  std::vector<double> times;
  for (long k = 0; k * period / 100.0 <= t_end + 1e-12; ++k) times.push_back(k * period / 100.0);

  fs::create_directories(out);
  std::ofstream omega(out / "free_flight_omega.csv"), each(out / "free_flight_realizations.csv"),
      states(out / "free_flight_states.csv"), end(out / "free_flight_end.csv"), md(out / "free_flight.md");
  omega << "state,series,I,Lambda,t,N";
  for (const char* n : kOmegaNames) omega << ",mean_" << n << ",std_" << n;
  omega << "\n";
  each << "state,realization,t,abs,roll,pitch,yaw\n";
  states << "state,series,I,Lambda,quantity,N,mean,std,std_over_mean,median,q1,q3,whisker_low,whisker_high,outliers\n";
  end << "state,series,I,Lambda,quantity,N,mean,std\n";
  // No "|" inside the cells: it would split them.
  md << "| state | I | Λ | N | mean Ω_b magnitude, beats " << first << "–" << last << " [°/s] | Ω roll | Ω pitch | Ω yaw | "
        "u_b/u∞ | Δyaw at the end [°] | Δpitch | Δroll |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::array<const char*, 5> last_names{"Omega_abs_deg/s", "Omega_roll_deg/s", "Omega_pitch_deg/s",
                                              "Omega_yaw_deg/s", "u_b/u_inf"};
  for (const auto& g : groups) {
    const auto it = found.find(g.name);
    if (it == found.end()) continue;
    const auto& runs = it->second;
    const std::string head = g.name + "," + g.series + "," + num(g.intensity) + "," + num(g.integral) + ",";
    // |Ω_b|(t) and components: per realization on the grid, then the ensemble's mean ± σ.
    std::vector<std::array<std::vector<double>, 4>> on_grid;
    for (const auto& r : runs) {
      std::array<std::vector<double>, 4> c;
      for (std::size_t q = 0; q < 4; ++q) c[q] = post::column_at(r.body, kOmega[q], times);
      for (std::size_t k = 0; k < times.size(); ++k)
        each << g.name << ',' << r.name << ',' << num(times[k]) << ',' << num(c[0][k]) << ',' << num(c[1][k]) << ','
             << num(c[2][k]) << ',' << num(c[3][k]) << '\n';
      on_grid.push_back(std::move(c));
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
      omega << head << num(times[k]) << ',' << runs.size();
      for (std::size_t q = 0; q < 4; ++q) {
        std::vector<double> v;
        for (const auto& c : on_grid) v.push_back(c[q][k]);
        const post::MeanStd m = post::mean_std(v);
        omega << ',' << num(m.mean) << ',' << num(m.std);
      }
      omega << '\n';
    }
    // The last cycles: each realization's mean over beats first..last (the beats are equally
    // long, so the mean of the beat means), as box statistics over the ensemble.
    std::array<std::vector<double>, 5> cycle;
    std::array<std::vector<double>, 3> angle_end;
    std::vector<double> speed_end;
    const std::size_t speed = runs.front().body.rows.front().size() > 9 ? 9 : 8;  // |u_b|/u∞, else |u_b|
    for (const auto& r : runs) {
      const auto beats = post::cycle_means(r.body, period, 0.0);
      std::array<double, 5> sum{};
      int counted = 0;
      for (const auto& b : beats)
        if (b.cycle >= first && b.cycle <= last) {
          for (std::size_t q = 0; q < 4; ++q) sum[q] += b.means[kOmega[q] - 1];
          sum[4] += b.means[speed - 1];
          ++counted;
        }
      if (counted != last - first + 1) throw std::runtime_error(g.name + "/" + r.name + ": beats " + std::to_string(first) +
                                                                "-" + std::to_string(last) + " are not all complete");
      for (std::size_t q = 0; q < 5; ++q) cycle[q].push_back(sum[q] / counted);
      const std::vector<double> at_end{times.back()};
      for (std::size_t a = 0; a < 3; ++a) {
        post::TimeSeries angle;  // the change since the start, unwrapped: free of the ±180° jumps
        const auto u = post::unwrapped_degrees(r.body, kAngles[a]);
        for (std::size_t k = 0; k < u.size(); ++k) angle.rows.push_back({r.body.rows[k][0], u[k] - u.front()});
        angle_end[a].push_back(post::column_at(angle, 1, at_end)[0]);
      }
      speed_end.push_back(post::column_at(r.body, speed, at_end)[0]);
    }
    std::array<post::BoxStatistics, 5> box;
    for (std::size_t q = 0; q < 5; ++q) {
      box[q] = post::box_statistics(cycle[q]);
      std::string outliers;
      for (double o : box[q].outliers) {
        if (!outliers.empty()) outliers += ';';
        outliers += num(o);
      }
      states << head << last_names[q] << ',' << box[q].n << ',' << num(box[q].mean) << ',' << num(box[q].std) << ','
             << num(box[q].cv) << ',' << num(box[q].median) << ',' << num(box[q].q1) << ',' << num(box[q].q3) << ','
             << num(box[q].whisker_low) << ',' << num(box[q].whisker_high) << ',' << outliers << '\n';
    }
    std::array<post::MeanStd, 3> angles;
    for (std::size_t a = 0; a < 3; ++a) {
      angles[a] = post::mean_std(angle_end[a]);
      end << head << "delta_" << kAngleNames[a] << ',' << runs.size() << ',' << num(angles[a].mean) << ','
          << num(angles[a].std) << '\n';
    }
    const post::MeanStd s = post::mean_std(speed_end);
    end << head << (speed == 9 ? "u_b/u_inf" : "u_b") << ',' << runs.size() << ',' << num(s.mean) << ',' << num(s.std) << '\n';
    char row[640];
    std::snprintf(row, sizeof row,
                  "| %s | %.3g | %.3g | %zu | %.4g ± %.3g | %.4g ± %.3g | %.4g ± %.3g | %.4g ± %.3g | %.4g ± %.3g | "
                  "%.3g ± %.3g | %.3g ± %.3g | %.3g ± %.3g |\n",
                  g.name.c_str(), g.intensity, g.integral, runs.size(), box[0].mean, box[0].std, box[1].mean, box[1].std,
                  box[2].mean, box[2].std, box[3].mean, box[3].std, box[4].mean, box[4].std, angles[0].mean,
                  angles[0].std, angles[1].mean, angles[1].std, angles[2].mean, angles[2].std);
    md << row;
  }
  md << "\nMeans over beats " << first << "–" << last << " of each realization, ± the sample standard deviation over "
     << "the ensemble; angle changes from t = 0 and |u_b| at t = " << num(times.back()) << " (the shortest run's end).\n";
  if (!omega || !each || !states || !end || !md) throw std::runtime_error("cannot write the free-flight tables in " + out.string());
  std::printf("wrote %s/free_flight_omega.csv, free_flight_realizations.csv, free_flight_states.csv, free_flight_end.csv, "
              "free_flight.md (beats %d-%d)\n", out.c_str(), first, last);
  return true;
}

}  // namespace wingbeat::app
