cmake_minimum_required(VERSION 3.25)
project(wingbeat VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(WINGBEAT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(WINGBEAT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(WINGBEAT_BUILD_TESTS "Build unit tests and verification programs" ON)
option(WINGBEAT_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# --- dependencies (all from Debian packages, see ci/setup.sh) -------------------------------
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(FFTW3 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)

set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "HDF5 was found (${HDF5_C_LIBRARIES}) but it is not the parallel (MPI) build. "
                      "Install libhdf5-openmpi-dev (bash ci/setup.sh), or point HDF5_DIR at a parallel HDF5.")
endif()

# --- warnings, applied to our own targets only -----------------------------------------------
add_library(wingbeat_warnings INTERFACE)
target_compile_options(wingbeat_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${WINGBEAT_WERROR}>:-Werror>)

add_subdirectory(lib)
add_subdirectory(app)
if(WINGBEAT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

set(WINGBEAT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The shared/ folder beside the checkout (reference data and FLUSI files, read in place)")

if(WINGBEAT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/WingbeatTesting.cmake)
  add_subdirectory(tests)
  add_subdirectory(verification)
endif()

if(WINGBEAT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
