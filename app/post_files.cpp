// Shared by the collective post commands: options, file names beside a field, reading velocity.
#include "post_files.hpp"

#include <mpi.h>

#include <cstdio>
#include <stdexcept>

#include "command_line.hpp"
#include "commands.hpp"
#include "io/ini_file.hpp"
#include "io/xdmf.hpp"

namespace wingbeat::app {

std::string component_file(const std::string& ux, int c) {
  if (c == 0) return ux;
  const auto slash = ux.find_last_of('/');
  const auto at = ux.rfind("ux");
  if (at == std::string::npos || (slash != std::string::npos && at < slash))
    throw std::invalid_argument(ux + ": the file name must contain 'ux' (uy, uz are found by replacing it)");
  std::string f = ux;
  f[at + 1] = c == 1 ? 'y' : 'z';
  return f;
}

std::string derived_file(const std::string& input, const std::string& prefix) {
  const auto slash = input.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : input.substr(0, slash + 1);
  const std::string name = input.substr(folder.size());
  const auto underscore = name.find_last_of('_');
  if (underscore != std::string::npos) return folder + prefix + name.substr(underscore);
  const auto dot = name.rfind(".h5");
  return folder + (dot == std::string::npos ? name : name.substr(0, dot)) + "_" + prefix + ".h5";
}

grid::Box box_of_file(const io::FieldShape& s, const std::string& path) {
  grid::Box b;
  b.n = s.n;
  b.length = s.length;
  if (!(s.length[0] > 0 && s.length[1] > 0 && s.length[2] > 0))
    throw io::InputError(path + ": dataset '" + s.dataset + "' has no attribute domain_size (allowed: a FLUSI field file)");
  return b;
}

void read_velocity_hat(const grid::Grid& g, const fft::Transform& fft, const std::string& ux, fft::VectorField& uhat) {
  for (int c = 0; c < 3; ++c) {
    io::read_field(g, component_file(ux, c), "", uhat[c]);
    fft.forward(uhat[c]);
  }
}

void write_derived(const grid::Grid& g, const fft::Field& f, const std::string& path, const std::string& dataset,
                   const io::FieldShape& from, const std::string& how) {
  io::FieldAttributes a;
  a.time = from.time;
  a.viscosity = from.viscosity;
  a.params = "; " + how;
  io::write_field(g, f, path, dataset, a, io::Precision::double_);
  const auto slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string xmf = path.substr(0, path.size() - (path.size() >= 3 && path.ends_with(".h5") ? 3 : 0)) + ".xmf";
  io::write_snapshot_xmf(xmf, g.box(), {from.time, {{dataset, name, dataset}}}, 8, g.rank());
  if (root()) std::printf("wrote %s (and %s)\n", path.c_str(), xmf.c_str());
}

int run_collective(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const io::InputError& e) {
    if (root()) std::fprintf(stderr, "wingbeat post %s: error in input:\n%s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    if (root()) std::fprintf(stderr, "wingbeat post %s: %s\n%s", command.c_str(), e.what(), post_usage_hint(command).c_str());
    return 2;
  } catch (const std::exception& e) {  // a write that failed on some rank: the others must not wait
    std::fprintf(stderr, "wingbeat post %s: %s\n", command.c_str(), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return 1;
}

}  // namespace wingbeat::app
