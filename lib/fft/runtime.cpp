#include "fft/runtime.hpp"

#include <fftw3-mpi.h>
#include <mpi.h>
#include <omp.h>

#include <stdexcept>

namespace wingbeat::fft {

namespace {
int g_plan_threads = 1;
}

int plan_threads() { return g_plan_threads; }

Runtime::Runtime(int* argc, char*** argv, int fft_threads) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED, needed by FFTW threads");
  if (fftw_init_threads() == 0) throw std::runtime_error("fftw_init_threads failed");
  fftw_mpi_init();
  fft_threads_ = fft_threads > 0 ? fft_threads : omp_get_max_threads();
  g_plan_threads = fft_threads_;
  fftw_plan_with_nthreads(fft_threads_);
}

Runtime::~Runtime() {
  fftw_mpi_cleanup();
  fftw_cleanup_threads();
  MPI_Finalize();
}

}  // namespace wingbeat::fft
