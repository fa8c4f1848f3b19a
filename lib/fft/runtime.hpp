#pragma once
/// \file runtime.hpp
/// Process-wide start-up and shut-down of MPI, FFTW threads and FFTW-MPI, in the order FFTW
/// requires (threads before fftw_mpi_init). Create exactly one at the top of main().

#include <mpi.h>

#include <string>

namespace wingbeat::fft {

class Runtime {
 public:
  /// Initializes MPI (thread level FUNNELED: only the main thread calls MPI), FFTW threads and
  /// FFTW-MPI, and sets the OpenMP threads of this rank. fft_threads: threads per rank
  /// (0: default_threads()).
  Runtime(int* argc, char*** argv, int fft_threads = 0);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  int fft_threads() const { return fft_threads_; }
  /// Where the thread count came from (for the run's layout line).
  const std::string& threads_reason() const { return threads_reason_; }

 private:
  int fft_threads_ = 1;
  std::string threads_reason_;
};

/// Threads per rank when none are asked for: OMP_NUM_THREADS if set; else the cores the
/// launcher bound this rank to; else (unbound) the node's cores divided by its ranks, so that
/// ranks x threads fill the node without oversubscribing it.
int default_threads(MPI_Comm comm, std::string* why = nullptr);

/// Threads FFTW plans are made with (set by Runtime).
int plan_threads();
/// Where Runtime's thread count came from (OMP_NUM_THREADS, binding, or cores / ranks).
const std::string& threads_reason();

}  // namespace wingbeat::fft
