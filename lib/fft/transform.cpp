#include "fft/transform.hpp"

#include <fftw3-mpi.h>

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

void import_wisdom(const std::string& file, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0 && std::ifstream(file).good()) fftw_import_wisdom_from_filename(file.c_str());
  fftw_mpi_broadcast_wisdom(comm);
}

void export_wisdom(const std::string& file, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  fftw_mpi_gather_wisdom(comm);
  if (rank == 0 && fftw_export_wisdom_to_filename(file.c_str()) == 0)
    throw std::runtime_error("cannot write FFTW wisdom file '" + file + "'");
}

}  // namespace

Planner parse_planner(const std::string& name) {
  if (name == "estimate") return Planner::estimate;
  if (name == "measure") return Planner::measure;
  if (name == "patient") return Planner::patient;
  throw std::invalid_argument("FFT planner '" + name + "' is unknown (allowed: estimate, measure, patient)");
}

Transform::Transform(const grid::Grid& grid, Planner planner, const std::string& wisdom_file)
    : grid_(grid) {
  if (!wisdom_file.empty()) import_wisdom(wisdom_file, grid.comm());
  fftw_plan_with_nthreads(plan_threads());

  const ptrdiff_t n[3] = {grid.n(grid::Z), grid.n(grid::Y), grid.n(grid::X)};
  const bool transposed = grid.order() == grid::SpectralOrder::transposed;
  const unsigned flags = planner_flag(planner);
  Field scratch(grid);  // planning with MEASURE overwrites the array it is given
  double* r = scratch.real();
  auto* c = reinterpret_cast<fftw_complex*>(scratch.spectral());
  forward_plan_ = fftw_mpi_plan_dft_r2c(3, n, r, c, grid.comm(),
                                        flags | (transposed ? FFTW_MPI_TRANSPOSED_OUT : 0u));
  backward_plan_ = fftw_mpi_plan_dft_c2r(3, n, c, r, grid.comm(),
                                         flags | (transposed ? FFTW_MPI_TRANSPOSED_IN : 0u));
  if (forward_plan_ == nullptr || backward_plan_ == nullptr)
    throw std::runtime_error("FFTW-MPI could not plan the 3-D transforms for this grid");

  if (!wisdom_file.empty()) export_wisdom(wisdom_file, grid.comm());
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

void Transform::forward(VectorField& v) const {
  for (auto& f : v) forward(f);
}

void Transform::backward(VectorField& v) const {
  for (auto& f : v) backward(f);
}

}  // namespace wingbeat::fft
