// The field post commands: derived fields, statistics, spectra and FLUSI's regression checks.
// They parse options, read and write files, and call lib/post; every rank runs them, rank 0
// prints and writes the text files.
#include "post_fields.hpp"

#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <tuple>

#include "command_line.hpp"
#include "commands.hpp"
#include "io/field_file.hpp"
#include "io/ini_file.hpp"
#include "io/time_series.hpp"
#include "post/derived_fields.hpp"
#include "post/flusi_checks.hpp"
#include "post_files.hpp"
#include "turbulence/spectrum.hpp"

namespace wingbeat::app {

namespace {

/// One field file's grid and attributes; the file named in every error.
struct FieldInput {
  io::FieldShape shape;
  grid::Box box;
};
FieldInput field_input(const std::string& path) {
  FieldInput in;
  in.shape = io::field_shape(path, "", MPI_COMM_WORLD);
  in.box = box_of_file(in.shape, path);
  return in;
}

/// A velocity command's input: its options (--out), the ux file, its grid and û.
struct VelocityInput {
  Options options;
  std::string ux;
  FieldInput in;
  grid::Grid g;
  fft::Transform fft;
  fft::VectorField uhat;
  explicit VelocityInput(const std::vector<std::string>& args)
      : options(parse(args, post_command_named(args[0]).options)), ux(the_ux_file(options)), in(field_input(ux)),
        g(in.box, MPI_COMM_WORLD), fft(g), uhat(fft::make_vector_field(g)) {
    read_velocity_hat(g, fft, ux, uhat);
  }
  static std::string the_ux_file(const Options& o) {
    if (o.positional.size() != 1) throw std::invalid_argument("needs one ux field file");
    return o.positional[0];
  }
};

}  // namespace

namespace {

/// The files a velocity-derived command writes: --out or beside the ux file with its number.
std::vector<std::string> outputs_of(const std::string& command, const Options& o, const std::string& ux) {
  if (command == "vorticity") {
    const std::string x = o.text("--out", derived_file(ux, "vorx"));
    return {x, derived_file(x, "vory"), derived_file(x, "vorz")};
  }
  const std::string prefix = command == "vorabs" ? "vorabs" : command == "divergence" ? "divu" : "Q";
  return {o.text("--out", derived_file(ux, prefix))};
}

}  // namespace

int post_velocity_derived(const std::vector<std::string>& args) {
  VelocityInput v(args);
  const Options& o = v.options;
  const std::string& ux = v.ux;
  const FieldInput& in = v.in;
  const grid::Grid& g = v.g;
  const fft::Transform& fft = v.fft;
  const fft::VectorField& uhat = v.uhat;
  const std::string how = "wingbeat post " + args[0] + " of " + ux;
  const std::string& command = args[0];
  refuse_to_replace(outputs_of(command, o, ux), o);  // the run's own vorabs_NNNNNN.h5 among them
  if (command == "vorticity" || command == "vorabs") {
    fft::VectorField omega = fft::make_vector_field(g);
    post::vorticity(g, fft, uhat, omega);
    if (command == "vorticity") {
      const std::vector<std::string> files = outputs_of(command, o, ux);
      const char* names[3] = {"vorx", "vory", "vorz"};
      for (int c = 0; c < 3; ++c) write_derived(g, omega[c], files[c], names[c], in.shape, how);
      return 0;
    }
    fft::Field out(g);
    post::magnitude(g, omega, out);
    write_derived(g, out, outputs_of(command, o, ux)[0], "vorabs", in.shape, how);
    return 0;
  }
  fft::Field out(g);
  if (command == "divergence") {
    post::divergence(g, fft, uhat, out);
    write_derived(g, out, outputs_of(command, o, ux)[0], "divu", in.shape, how);
    return 0;
  }
  fft::Field a(g), b(g);
  post::q_criterion(g, fft, uhat, out, a, b);
  const post::FieldStatistics s = post::statistics(g, out);
  write_derived(g, out, outputs_of(command, o, ux)[0], "Q", in.shape, how);
  if (root()) std::printf("Q: mean %.6e, std %.6e, min %.6e, max %.6e\n", s.mean, s.std, s.min, s.max);
  return 0;
}

int post_stats(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.empty()) throw std::invalid_argument("needs at least one field file");
  if (root()) std::printf("%-40s %-8s %14s %14s %14s %14s %14s\n", "file", "dataset", "time", "mean", "std", "min", "max");
  for (const std::string& path : o.positional) {
    const FieldInput in = field_input(path);
    const grid::Grid g(in.box, MPI_COMM_WORLD);
    fft::Field f(g);
    io::read_field(g, path, in.shape.dataset, f);
    const post::FieldStatistics s = post::statistics(g, f);
    if (root())
      std::printf("%-40s %-8s %14.6e %14.6e %14.6e %14.6e %14.6e\n", path.c_str(), in.shape.dataset.c_str(),
                  in.shape.time, s.mean, s.std, s.min, s.max);
  }
  return 0;
}

int post_difference(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.size() != 3) throw std::invalid_argument("needs A.h5 B.h5 OUT.h5");
  refuse_to_replace({o.positional[2]}, o);
  const std::string &a_path = o.positional[0], &b_path = o.positional[1];
  const FieldInput in = field_input(a_path);
  const grid::Grid g(in.box, MPI_COMM_WORLD);
  fft::Field a(g), b(g);
  io::read_field(g, a_path, in.shape.dataset, a);
  io::read_field(g, b_path, "", b);  // another grid is an InputError naming b_path
  post::difference(g, a, b, a);
  write_derived(g, a, o.positional[2], in.shape.dataset, in.shape, "wingbeat post difference " + a_path + " - " + b_path);
  const post::FieldStatistics s = post::statistics(g, a);
  if (root()) std::printf("A - B: mean %.6e, std %.6e, min %.6e, max %.6e\n", s.mean, s.std, s.min, s.max);
  return 0;
}

int post_time_average(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.empty() || !o.has("--out")) throw std::invalid_argument("needs field files and --out OUT.h5");
  refuse_to_replace({o.values.at("--out").front()}, o);
  const FieldInput in = field_input(o.positional.front());
  const grid::Grid g(in.box, MPI_COMM_WORLD);
  fft::Field f(g), mean(g);
  const int count = static_cast<int>(o.positional.size());
  for (const std::string& path : o.positional) {
    io::read_field(g, path, in.shape.dataset, f);  // the first file's dataset and grid in every one
    post::accumulate_mean(g, f, count, mean);
  }
  io::FieldShape shape = in.shape;
  shape.time = field_input(o.positional.back()).shape.time;  // the time at the end of the average
  write_derived(g, mean, o.values.at("--out").front(), in.shape.dataset, shape,
                "wingbeat post time-average of " + std::to_string(count) + " files from " + o.positional.front());
  return 0;
}

int post_spectrum(const std::vector<std::string>& args) {
  const VelocityInput v(args);
  const std::vector<double> e = turbulence::shell_spectrum(v.g, v.uhat);  // collective
  const double dk = turbulence::shell_width(v.g);
  std::string path = derived_file(v.ux, "spectrum");
  if (path.ends_with(".h5")) path.resize(path.size() - 3);
  path = v.options.text("--out", path + ".t");
  refuse_to_replace({path}, v.options);
  if (!root()) return 0;
  double energy = 0;
  io::TimeSeriesFile out(path, {"k", "E(k)", "shell"});
  // E(k) as a density (E_s / dk), as the run's spectrum files: its integral over k is the energy.
  for (std::size_t s = 0; s < e.size(); ++s) out.append({s * dk, e[s] / dk, static_cast<double>(s)}), energy += e[s];
  out.flush();
  std::printf("wrote %s: %zu shells of width %.6g, energy 1/2<|u|^2> = %.10g\n", path.c_str(), e.size(), dk, energy);
  std::printf("plot: /usr/bin/python3 app/scripts/plot_spectrum.py %s spectrum.png (with the k^(-5/3) line)\n", path.c_str());
  return 0;
}

int post_keyvalues(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.size() != 1) throw std::invalid_argument("needs one field file");
  const std::string& path = o.positional[0];
  const FieldInput in = field_input(path);
  const grid::Grid g(in.box, MPI_COMM_WORLD);
  fft::Field f(g);
  io::read_field(g, path, in.shape.dataset, f);
  const post::KeyValues k = post::key_values(g, f, in.shape.time);
  if (!root()) return 0;
  // FLUSI's name: the file's name up to its first '.', then "key" (mask_000000.h5 -> mask_000000.key).
  const auto slash = path.find_last_of('/');
  const auto dot = path.find('.', slash == std::string::npos ? 0 : slash + 1);
  const std::string key = (dot == std::string::npos ? path + "." : path.substr(0, dot + 1)) + "key";
  std::ofstream out(key);
  out << post::key_line(k) << '\n';
  if (!out) throw std::runtime_error("cannot write '" + key + "'");
  std::printf("%15s %15s %15s %15s %15s %15s\n%s\nwrote %s\n", "time", "max", "min", "mean", "mean_square", "Q",
              post::key_line(k).c_str(), key.c_str());
  return 0;
}

namespace {

/// The present and the reference file of a comparison, read by `read`; a file that cannot be
/// read is bad input (exit 2), not a failed comparison.
template <class Read>
auto read_present_and_reference(const std::vector<std::string>& args, const char* needs, Read read) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.size() != 2) throw std::invalid_argument(needs);
  try {
    return std::make_tuple(o.positional, read(o.positional[0]), read(o.positional[1]));
  } catch (const std::runtime_error& e) {
    throw io::InputError(e.what());
  }
}

}  // namespace

int post_compare_keys(const std::vector<std::string>& args) {
  const auto [files, a, r] = read_present_and_reference(args, "needs PRESENT.key REFERENCE.key", post::read_key_file);
  const post::KeyComparison c = post::compare_keys(a, r);
  if (root()) {
    const post::KeyValues e{c.errors[0], c.errors[1], c.errors[2], c.errors[3], c.errors[4], c.errors[5]};
    std::printf("%-10s %15s %15s %15s %15s %15s %15s\n", "", "time", "max", "min", "mean", "mean_square", "Q");
    std::printf("%-10s %s\n%-10s %s\n%-10s %s\n", "present", post::key_line(a).c_str(), "reference",
                post::key_line(r).c_str(), "error", post::key_line(e).c_str());
    std::printf("%s (FLUSI's rule: every error below 1e-4, relative where |reference| >= 1e-7)\n",
                c.pass ? "OK" : "DIFFERENT");
  }
  return c.pass ? 0 : 1;
}

int post_compare_timeseries(const std::vector<std::string>& args) {
  const auto [files, a, r] = read_present_and_reference(args, "needs PRESENT.t REFERENCE.t",
                                                          [](const std::string& f) { return post::read_time_series(f, true); });
  const post::SeriesComparison c = post::compare_series(a, r);
  if (root()) {
    if (!c.same_columns) {
      std::printf("DIFFERENT: %s and %s have different numbers of columns\n", files[0].c_str(), files[1].c_str());
    } else {
      std::printf("compared %zu rows (the reference has %zu, the present file %zu); largest error %.3e", c.rows,
                  c.reference_rows, a.rows.size(), c.max_error);
      if (c.max_error > 0)
        std::printf(" at row %zu (t = %.8e), column %zu: %.8e vs %.8e", c.worst_row + 1, r.rows[c.worst_row][0],
                    c.worst_column + 1, c.worst_present, c.worst_reference);
      std::printf("\n%s (FLUSI's rule: relative errors up to 1e-4 where |reference| > 1e-4 and |diff| > 1e-7%s)\n",
                  c.pass ? "OK" : "DIFFERENT", a.rows.size() < r.rows.size() ? "; the present series is shorter" : "");
    }
  }
  return c.pass ? 0 : 1;
}

}  // namespace wingbeat::app
