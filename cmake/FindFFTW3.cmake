# FindFFTW3: Debian ships FFTW3 without CMake package files, so we locate it ourselves.
#
# Imported targets (double precision):
#   FFTW3::fftw3          serial library and headers
#   FFTW3::fftw3_mpi      MPI distributed transforms (links FFTW3::fftw3 and MPI::MPI_C)
#   FFTW3::fftw3_threads  POSIX-threads parallel transforms
# Result variable: FFTW3_FOUND.
include(FindPackageHandleStandardArgs)

find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_path(FFTW3_MPI_INCLUDE_DIR fftw3-mpi.h HINTS ${FFTW3_INCLUDE_DIR})
find_library(FFTW3_LIBRARY fftw3)
find_library(FFTW3_MPI_LIBRARY fftw3_mpi)
find_library(FFTW3_THREADS_LIBRARY fftw3_threads)

find_package_handle_standard_args(FFTW3
  REQUIRED_VARS FFTW3_LIBRARY FFTW3_INCLUDE_DIR FFTW3_MPI_LIBRARY FFTW3_MPI_INCLUDE_DIR
                FFTW3_THREADS_LIBRARY
  FAIL_MESSAGE "FFTW3 with MPI and threads not found: install libfftw3-dev and libfftw3-mpi-dev (bash ci/setup.sh)")

if(FFTW3_FOUND AND NOT TARGET FFTW3::fftw3)
  add_library(FFTW3::fftw3 UNKNOWN IMPORTED)
  set_target_properties(FFTW3::fftw3 PROPERTIES
    IMPORTED_LOCATION "${FFTW3_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${FFTW3_INCLUDE_DIR}")

  add_library(FFTW3::fftw3_threads UNKNOWN IMPORTED)
  set_target_properties(FFTW3::fftw3_threads PROPERTIES
    IMPORTED_LOCATION "${FFTW3_THREADS_LIBRARY}"
    INTERFACE_LINK_LIBRARIES "FFTW3::fftw3;Threads::Threads")

  add_library(FFTW3::fftw3_mpi UNKNOWN IMPORTED)
  set_target_properties(FFTW3::fftw3_mpi PROPERTIES
    IMPORTED_LOCATION "${FFTW3_MPI_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${FFTW3_MPI_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "FFTW3::fftw3;MPI::MPI_C")
endif()
mark_as_advanced(FFTW3_INCLUDE_DIR FFTW3_MPI_INCLUDE_DIR FFTW3_LIBRARY FFTW3_MPI_LIBRARY
                 FFTW3_THREADS_LIBRARY)
