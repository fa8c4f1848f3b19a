#include "fft/transform.hpp"

#include <fftw3-mpi.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fft/runtime.hpp"

namespace wingbeat::fft {

namespace {

unsigned planner_flag(Planner p) {
  switch (p) {
    case Planner::estimate: return FFTW_ESTIMATE;
    case Planner::measure: return FFTW_MEASURE;
    case Planner::patient: return FFTW_PATIENT;
  }
  return FFTW_ESTIMATE;
}

fftw_plan as_plan(void* p) { return static_cast<fftw_plan>(p); }

/// Rank 0 reads the file (when it exists) and every rank gets its wisdom. Returns whether
/// wisdom was read. A file another run is writing is never seen half-written: writers rename
/// a complete file into place.
bool import_wisdom(const std::string& file, MPI_Comm comm) {
  int rank = 0, read = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0 && std::ifstream(file).good()) read = fftw_import_wisdom_from_filename(file.c_str()) != 0 ? 1 : 0;
  MPI_Bcast(&read, 1, MPI_INT, 0, comm);
  fftw_mpi_broadcast_wisdom(comm);
  return read != 0;
}

/// Gathers every rank's wisdom and writes it atomically (a temporary file in the same folder,
/// then rename), so concurrent runs of a campaign each leave a complete file. Returns an
/// empty string, or why it could not be written (the run goes on: wisdom only saves time).
std::string export_wisdom(const std::string& file, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  fftw_mpi_gather_wisdom(comm);
  if (rank != 0) return "";
  std::error_code ec;
  const std::filesystem::path target(file);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  const std::string temp = file + ".tmp." + host + "." + std::to_string(getpid());
  if (fftw_export_wisdom_to_filename(temp.c_str()) == 0) {
    std::remove(temp.c_str());
    return "cannot write FFTW wisdom file '" + temp + "'";
  }
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::remove(temp.c_str());
    return "cannot rename FFTW wisdom into '" + file + "': " + ec.message();
  }
  return "";
}

}  // namespace

Planner parse_planner(const std::string& name) {
  if (name == "estimate") return Planner::estimate;
  if (name == "measure") return Planner::measure;
  if (name == "patient") return Planner::patient;
  throw std::invalid_argument("FFT planner '" + name + "' is unknown (allowed: estimate, measure, patient)");
}

std::string default_wisdom_file(const grid::Grid& g, Planner planner) {
  std::string dir;
  if (const char* w = std::getenv("WINGBEAT_WISDOM_DIR"); w && *w) {
    dir = w;
  } else if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    dir = std::string(x) + "/wingbeat";
  } else if (const char* h = std::getenv("HOME"); h && *h) {
    dir = std::string(h) + "/.cache/wingbeat";
  } else {
    return "";
  }
  char name[200];
  std::snprintf(name, sizeof name, "/fftw-wisdom-%dx%dx%d-%dranks-%dthreads-%s-%s.txt", g.n(grid::X), g.n(grid::Y),
                g.n(grid::Z), g.ranks(), plan_threads(),
                g.order() == grid::SpectralOrder::transposed ? "transposed" : "natural",
                planner == Planner::patient ? "patient" : "measure");
  return dir + name;
}

Transform::Transform(const grid::Grid& grid, Planner planner, const std::string& wisdom_file,
                     std::optional<SpectralBox> truncation, bool prune)
    : grid_(grid) {
  const double t0 = MPI_Wtime();
  // Estimated plans are instant and need no wisdom; `auto` names a file per grid and layout.
  wisdom_file_ = planner == Planner::estimate ? "" : wisdom_file == "auto" ? default_wisdom_file(grid, planner) : wisdom_file;
  if (!wisdom_file_.empty()) wisdom_read_ = import_wisdom(wisdom_file_, grid.comm());
  fftw_plan_with_nthreads(plan_threads());

  const ptrdiff_t n[3] = {grid.n(grid::Z), grid.n(grid::Y), grid.n(grid::X)};
  const bool transposed = grid.order() == grid::SpectralOrder::transposed;
  const bool can_prune = !(grid.order() == grid::SpectralOrder::natural && grid.ranks() > 1);
  // With a truncation the full 3-D transforms only serve start-up and outputs: estimated
  // plans, so that MEASURE's planning time (16-27 s at 256³) goes to the step's plans only.
  const unsigned flags = (truncation && can_prune) ? FFTW_ESTIMATE : planner_flag(planner);
  Field scratch(grid);  // planning with MEASURE overwrites the array it is given
  double* r = scratch.real();
  auto* c = reinterpret_cast<fftw_complex*>(scratch.spectral());
  forward_plan_ = fftw_mpi_plan_dft_r2c(3, n, r, c, grid.comm(),
                                        flags | (transposed ? FFTW_MPI_TRANSPOSED_OUT : 0u));
  backward_plan_ = fftw_mpi_plan_dft_c2r(3, n, c, r, grid.comm(),
                                         flags | (transposed ? FFTW_MPI_TRANSPOSED_IN : 0u));
  if (forward_plan_ == nullptr || backward_plan_ == nullptr)
    throw std::runtime_error("FFTW-MPI could not plan the 3-D transforms for this grid");
  if (truncation && can_prune) pruned_ = std::make_unique<PrunedTransform>(grid, *truncation, planner_flag(planner), prune);

  if (!wisdom_file_.empty()) wisdom_problem_ = export_wisdom(wisdom_file_, grid.comm());
  planning_seconds_ = MPI_Wtime() - t0;
}

Transform::~Transform() {
  if (forward_plan_) fftw_destroy_plan(as_plan(forward_plan_));
  if (backward_plan_) fftw_destroy_plan(as_plan(backward_plan_));
}

void Transform::forward_unnormalized(Field& f) const {
  fftw_mpi_execute_dft_r2c(as_plan(forward_plan_), f.real(),
                           reinterpret_cast<fftw_complex*>(f.spectral()));
}

void Transform::forward(Field& f) const {
  forward_unnormalized(f);
  normalize(f);
}

void Transform::normalize(Field& f) const {
  const double scale = 1.0 / static_cast<double>(grid_.points());
  Complex* c = f.spectral();
  const std::size_t size = grid_.spectral_size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < size; ++i) c[i] *= scale;
}

void Transform::backward(Field& f) const {
  fftw_mpi_execute_dft_c2r(as_plan(backward_plan_), reinterpret_cast<fftw_complex*>(f.spectral()),
                           f.real());
}

void Transform::forward_truncated(Field& f, bool normalize_it) const {
  if (!pruned_) {
    forward_unnormalized(f);
  } else {
    pruned_->forward(f);
  }
  if (normalize_it) normalize(f);
}

void Transform::backward_truncated(Field& f) const {
  if (pruned_) {
    pruned_->backward(f);
  } else {
    backward(f);
  }
}

void Transform::forward_truncated(VectorField& v, bool normalize_it) const {
  for (auto& f : v) forward_truncated(f, normalize_it);
}

void Transform::backward_truncated(VectorField& v) const {
  for (auto& f : v) backward_truncated(f);
}

void Transform::backward_truncated(VectorField& v,
                                   const std::function<void(int c, int z_local, const double* plane)>& visit) const {
  const std::size_t plane = static_cast<std::size_t>(grid_.n(grid::Y)) * grid_.padded_nx();
  for (int c = 0; c < 3; ++c) {
    const PlaneVisitor one = [&visit, c](int z, const double* p) { visit(c, z, p); };
    if (pruned_) {
      pruned_->backward(v[c], &one);
      continue;
    }
    backward(v[c]);
    const double* r = v[c].real();
#pragma omp parallel for schedule(static)
    for (int z = 0; z < grid_.z_count(); ++z) one(z, r + z * plane);
  }
}

void Transform::forward(VectorField& v) const {
  for (auto& f : v) forward(f);
}

void Transform::backward(VectorField& v) const {
  for (auto& f : v) backward(f);
}

}  // namespace wingbeat::fft
