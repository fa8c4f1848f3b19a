#pragma once
/// \file runtime.hpp
/// Process-wide start-up and shut-down of MPI, FFTW threads and FFTW-MPI, in the order FFTW
/// requires (threads before fftw_mpi_init). Create exactly one at the top of main().

namespace wingbeat::fft {

class Runtime {
 public:
  /// Initializes MPI (thread level FUNNELED: only the main thread calls MPI), FFTW threads and
  /// FFTW-MPI. fft_threads = threads each FFTW plan uses (0: OMP_NUM_THREADS or 1).
  Runtime(int* argc, char*** argv, int fft_threads = 0);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  int fft_threads() const { return fft_threads_; }

 private:
  int fft_threads_ = 1;
};

/// Threads FFTW plans are made with (set by Runtime).
int plan_threads();

}  // namespace wingbeat::fft
