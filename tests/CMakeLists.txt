# GoogleTest main shared by all test programs: starts MPI + FFTW, prints only on rank 0, and
# makes every rank agree on the verdict.
add_library(wingbeat_test_main STATIC support/mpi_gtest_main.cpp)
target_link_libraries(wingbeat_test_main PUBLIC wingbeat::fft GTest::gtest PRIVATE wingbeat_warnings)
target_include_directories(wingbeat_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

wingbeat_add_gtest(NAME test_time SOURCES unit/test_time.cpp LIBS wingbeat::time)
wingbeat_add_gtest(NAME test_grid_fft MPI SOURCES unit/test_grid.cpp unit/test_fft.cpp
                   LIBS wingbeat::operators)
wingbeat_add_gtest(NAME test_operators MPI SOURCES unit/test_operators.cpp LIBS wingbeat::operators)
wingbeat_add_gtest(NAME test_solver MPI SOURCES unit/test_solver.cpp LIBS wingbeat::solver)
wingbeat_add_gtest(NAME test_rigidbody SOURCES unit/test_rigidbody.cpp LIBS wingbeat::rigidbody)
wingbeat_add_gtest(NAME test_io SOURCES unit/test_time_series.cpp LIBS wingbeat::io)
