// GoogleTest entry point for MPI programs: all ranks run every test; only rank 0 prints,
// and the exit code is failure if any rank failed. A program whose every test skipped (the data
// in ../shared absent) exits 77, which CTest reports as skipped (SKIP_RETURN_CODE), not passed.
#include <gtest/gtest.h>
#include <mpi.h>

#include "fft/runtime.hpp"

int main(int argc, char** argv) {
  wingbeat::fft::Runtime runtime(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  const auto& unit = *::testing::UnitTest::GetInstance();
  const bool all_skipped = unit.test_to_run_count() > 0 && unit.skipped_test_count() == unit.test_to_run_count();
  constexpr int skipped_exit_code = 77;
  return failed != 0 ? 1 : (all_skipped ? skipped_exit_code : 0);
}
