#include "fft/runtime.hpp"

#include <fftw3-mpi.h>
#include <mpi.h>
#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace wingbeat::fft {

namespace {
int g_plan_threads = 1;
std::string g_threads_reason = "default";
}

const std::string& threads_reason() { return g_threads_reason; }

int plan_threads() { return g_plan_threads; }

int default_threads(MPI_Comm comm, std::string* why) {
  if (const char* env = std::getenv("OMP_NUM_THREADS"); env && *env) {
    if (why) *why = "OMP_NUM_THREADS";
    return omp_get_max_threads();
  }
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int local_ranks = 1;
  MPI_Comm_size(node, &local_ranks);
  MPI_Comm_free(&node);
  const int online = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  cpu_set_t mask;
  CPU_ZERO(&mask);
  const int allowed = sched_getaffinity(0, sizeof mask, &mask) == 0 ? CPU_COUNT(&mask) : online;
  if (allowed < online) {
    // Bound by the launcher (Open MPI binds each rank to its cores): use exactly those.
    if (why) *why = "the cores this rank is bound to";
    return std::max(1, allowed);
  }
  if (why) *why = "cores / ranks on this node";
  return std::max(1, online / local_ranks);
}

Runtime::Runtime(int* argc, char*** argv, int fft_threads) {
  // Open MPI's MPI-IO opens every file through a shared-file-pointer component. Its default
  // (sharedfp/sm) takes a named semaphore, /dev/shm/sem.OMPIO_<file name>, during the open. A
  // rank killed inside an open (a job's time limit, kill -9) leaves it taken, and every later
  // open of a file of that name on the node, by any run, then waits forever: in CI a killed
  // checkpoint write hung every later run at its first checkpoint (.h5.tmp). Wingbeat never uses
  // shared file pointers, so that component is left out unless the user chose one.
  setenv("OMPI_MCA_sharedfp", "^sm", 0);
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED, needed by FFTW threads");
  if (fftw_init_threads() == 0) throw std::runtime_error("fftw_init_threads failed");
  fftw_mpi_init();
  fft_threads_ = fft_threads > 0 ? fft_threads : default_threads(MPI_COMM_WORLD, &threads_reason_);
  if (fft_threads > 0) threads_reason_ = "requested";
  g_threads_reason = threads_reason_;
  omp_set_num_threads(fft_threads_);  // the pointwise passes and the pruned stages use as many
  g_plan_threads = fft_threads_;
  fftw_plan_with_nthreads(fft_threads_);
}

Runtime::~Runtime() {
  fftw_mpi_cleanup();
  fftw_cleanup_threads();
  MPI_Finalize();
}

}  // namespace wingbeat::fft
