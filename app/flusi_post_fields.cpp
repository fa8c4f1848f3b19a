// FLUSI's --postprocess field modes that Wingbeat computes the same way
// (src/postprocessing/convert_vorticity.f90, time_avg_HDF5.f90): the three component files
// given one by one, each output's dataset named as FLUSI names it (the basename up to its last
// '_'), single precision as FLUSI's post tools write, the first input's time (time-avg: 0), no
// .xmf. The arithmetic is Wingbeat's post library (spectral derivatives, as FLUSI's default).
// FLUSI's finite-difference variants and --second-order are other numbers: refused.
#include "flusi_post_fields.hpp"

#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "commands.hpp"
#include "post_files.hpp"
#include "io/ini_file.hpp"
#include "post/derived_fields.hpp"

namespace wingbeat::app {

namespace {

/// FLUSI's output name: ".h5" appended when missing (FLUSI does the same).
std::string flusi_output(std::string path) {
  if (path.size() < 3 || path.compare(path.size() - 3, 3, ".h5") != 0) path += ".h5";
  return path;
}

/// FLUSI's get_dsetname: the basename up to its last '_' ("vorabs_000100.h5" -> "vorabs").
/// FLUSI's HDF5 write fails on an empty name; Wingbeat says why instead.
std::string flusi_dataset(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto underscore = base.find_last_of('_');
  if (underscore == std::string::npos || underscore == 0)
    throw io::InputError(path + ": FLUSI names the dataset after the file's name up to its last '_' "
                         "(e.g. vorabs_000100.h5 holds vorabs): this name has none");
  return base.substr(0, underscore);
}

void write_flusi(const grid::Grid& g, const fft::Field& f, const std::string& path, double time) {
  io::FieldAttributes a;
  a.time = time;
  io::write_field(g, f, path, flusi_dataset(path), a, io::Precision::single);
  if (root()) std::printf("wrote %s (dataset %s)\n", path.c_str(), flusi_dataset(path).c_str());
}

/// The velocity of three explicitly named component files, spectral, on the grid of the first.
struct FlusiVelocity {
  io::FieldShape shape;
  grid::Grid g;
  fft::Transform fft;
  fft::VectorField uhat;
  explicit FlusiVelocity(const std::vector<std::string>& files)
      : shape(io::field_shape(files.at(0), "", MPI_COMM_WORLD)), g(box_of_file(shape, files[0]), MPI_COMM_WORLD),
        fft(g), uhat(fft::make_vector_field(g)) {
    for (int c = 0; c < 3; ++c) {
      io::read_field(g, files[c], "", uhat[c]);
      fft.forward(uhat[c]);
    }
  }
};

void refuse_options(const std::vector<std::string>& args, std::size_t from, const char* mode) {
  for (std::size_t i = from; i < args.size(); ++i)
    throw std::invalid_argument(std::string(mode) + ": FLUSI's option '" + args[i] +
                                "' (finite differences or precision) is not provided: Wingbeat derives spectrally, "
                                "as FLUSI does without it");
}

int vorticity(const std::vector<std::string>& a) {
  // --vorticity UX UY UZ OUTX OUTY OUTZ
  if (a.size() < 7) throw std::invalid_argument("--vorticity needs UX UY UZ OUTX OUTY OUTZ");
  refuse_options(a, 7, "--vorticity");
  for (int c = 0; c < 3; ++c) flusi_dataset(flusi_output(a[4 + c]));  // every name before any write
  const FlusiVelocity v({a[1], a[2], a[3]});
  fft::VectorField omega = fft::make_vector_field(v.g);
  post::vorticity(v.g, v.fft, v.uhat, omega);
  for (int c = 0; c < 3; ++c) write_flusi(v.g, omega[c], flusi_output(a[4 + c]), v.shape.time);
  return 0;
}

int vor_abs(const std::vector<std::string>& a) {
  // --vor-abs UX UY UZ OUT
  if (a.size() < 5) throw std::invalid_argument("--vor-abs needs UX UY UZ OUT");
  refuse_options(a, 5, "--vor-abs");
  flusi_dataset(flusi_output(a[4]));  // a bad name before minutes of reading
  const FlusiVelocity v({a[1], a[2], a[3]});
  fft::VectorField omega = fft::make_vector_field(v.g);
  post::vorticity(v.g, v.fft, v.uhat, omega);
  fft::Field out(v.g);
  post::magnitude(v.g, omega, out);
  write_flusi(v.g, out, flusi_output(a[4]), v.shape.time);
  return 0;
}

int divergence(const std::vector<std::string>& a) {
  // --divergence UX UY UZ OUT   (FLUSI's --double-precision would write doubles: refused)
  if (a.size() < 5) throw std::invalid_argument("--divergence needs UX UY UZ OUT");
  refuse_options(a, 5, "--divergence");
  flusi_dataset(flusi_output(a[4]));  // a bad name before minutes of reading
  const FlusiVelocity v({a[1], a[2], a[3]});
  fft::Field out(v.g);
  post::divergence(v.g, v.fft, v.uhat, out);
  write_flusi(v.g, out, flusi_output(a[4]), v.shape.time);
  return 0;
}

int time_avg(const std::vector<std::string>& a) {
  // --time-avg LIST.txt OUT.h5: the mean of the fields named one per line; FLUSI writes time 0.
  if (a.size() != 3) throw std::invalid_argument("--time-avg needs LIST.txt OUT.h5");
  std::vector<std::string> files;
  {
    std::ifstream in(a[1]);
    if (!in) throw io::InputError(a[1] + ": cannot read the list of files");
    for (std::string line; std::getline(in, line);) {
      const auto first = line.find_first_not_of(" \t\r"), last = line.find_last_not_of(" \t\r");
      if (first != std::string::npos) files.push_back(line.substr(first, last - first + 1));
    }
  }
  if (files.empty()) throw io::InputError(a[1] + ": names no file");
  flusi_dataset(flusi_output(a[2]));
  const io::FieldShape shape = io::field_shape(files.front(), "", MPI_COMM_WORLD);
  const grid::Grid g(box_of_file(shape, files.front()), MPI_COMM_WORLD);
  fft::Field f(g), mean(g);
  for (const std::string& path : files) {
    io::read_field(g, path, "", f);
    post::accumulate_mean(g, f, static_cast<int>(files.size()), mean);
  }
  write_flusi(g, mean, flusi_output(a[2]), 0.0);
  return 0;
}

}  // namespace

const std::vector<FlusiFieldMode>& flusi_field_modes() {
  static const std::vector<FlusiFieldMode> modes = {
      {"--vorticity", "UX UY UZ OUTX OUTY OUTZ", vorticity},
      {"--vor-abs", "UX UY UZ OUT", vor_abs},
      {"--divergence", "UX UY UZ OUT", divergence},
      {"--time-avg", "LIST.txt OUT.h5", time_avg},
  };
  return modes;
}

int run_flusi_field_mode(const FlusiFieldMode& mode, const std::vector<std::string>& args) {
  try {
    return mode.run(args);
  } catch (const io::InputError& e) {
    if (root()) std::fprintf(stderr, "wingbeat --postprocess %s: error in input:\n%s\n", mode.flusi, e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    if (root())
      std::fprintf(stderr, "wingbeat --postprocess %s: %s\nusage: wingbeat --postprocess %s %s\n", mode.flusi, e.what(),
                   mode.flusi, mode.arguments);
    return 2;
  } catch (const std::exception& e) {  // a write that failed on some rank: the others must not wait
    std::fprintf(stderr, "wingbeat --postprocess %s: %s\n", mode.flusi, e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return 1;
}

}  // namespace wingbeat::app
