# Helpers that register Wingbeat's tests with CTest, with the project's labels:
# unit, mpi, regression, verification, slow. MPI tests run at 1 and at 2 ranks.

# Environment every MPI launch gets: OpenMPI refuses root without these, and CI runs as root.
set(WINGBEAT_MPI_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_rmaps_base_oversubscribe=1)

# wingbeat_mpi_command(<out-var> <ranks> <exe> [args...]): the mpirun command line.
function(wingbeat_mpi_command out ranks)
  set(${out} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
      ${MPIEXEC_PREFLAGS} ${ARGN} PARENT_SCOPE)
endfunction()

# Exit code of a test that found its data absent (a GoogleTest program whose every test skipped,
# or a script): CTest shows it as skipped.
set(WINGBEAT_SKIP_CODE 77)

# wingbeat_add_shared_test(<test>...): marks tests that read the shared folder (FLUSI's files and
# references, WINGBEAT_SHARED_DIR): label `shared`, the folder in their environment, skip on 77.
# ci/test.sh reconfigures with a missing folder and runs `ctest -L shared` to see them skip.
function(wingbeat_add_shared_test)
  foreach(t ${ARGN})
    set_property(TEST ${t} APPEND PROPERTY LABELS shared)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "WINGBEAT_SHARED_DIR=${WINGBEAT_SHARED_DIR}")
    set_property(TEST ${t} PROPERTY SKIP_RETURN_CODE ${WINGBEAT_SKIP_CODE})
  endforeach()
endfunction()

# wingbeat_add_gtest(NAME <name> SOURCES ... LIBS ... [MPI] [LABELS ...] [SHARED_FILTER <gtest filter>])
# Builds a GoogleTest program; MPI ones are registered as <name>_np1 and <name>_np2. With
# SHARED_FILTER (non-MPI only), the tests it matches read the shared folder and are registered
# apart, as <name>_shared, so that they can show as skipped while the rest run.
function(wingbeat_add_gtest)
  cmake_parse_arguments(T "MPI" "NAME;SHARED_FILTER" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} wingbeat_test_main GTest::gtest wingbeat_warnings)
  if(T_MPI)
    foreach(ranks 1 2)
      wingbeat_mpi_command(cmd ${ranks} $<TARGET_FILE:${T_NAME}>)
      add_test(NAME ${T_NAME}_np${ranks} COMMAND ${cmd})
      set_tests_properties(${T_NAME}_np${ranks} PROPERTIES
        LABELS "unit;mpi;${T_LABELS}" PROCESSORS ${ranks}
        ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1")
    endforeach()
  elseif(T_SHARED_FILTER)
    add_test(NAME ${T_NAME} COMMAND ${T_NAME} --gtest_filter=-${T_SHARED_FILTER})
    add_test(NAME ${T_NAME}_shared COMMAND ${T_NAME} --gtest_filter=${T_SHARED_FILTER})
    set_tests_properties(${T_NAME} ${T_NAME}_shared PROPERTIES LABELS "unit;${T_LABELS}"
      ENVIRONMENT "OMP_NUM_THREADS=1")
    wingbeat_add_shared_test(${T_NAME}_shared)
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    set_tests_properties(${T_NAME} PROPERTIES LABELS "unit;${T_LABELS}"
      ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endfunction()

# wingbeat_tests_skip_x_probe(): every test of this directory runs with hwloc's GL plugin off.
# That plugin (Debian's libhwloc-plugins), loaded by every mpirun (the launcher), opens the X
# displays :0 to :9 to look for GPUs; an X server that exits during the probe (app_render's Xvfb,
# which ctest -j runs beside the others) kills the process with "X connection to :0 broken".
# No test needs the probe. Call it after the directory's last add_test.
function(wingbeat_tests_skip_x_probe)
  get_property(tests DIRECTORY PROPERTY TESTS)
  set_property(TEST ${tests} APPEND PROPERTY ENVIRONMENT HWLOC_COMPONENTS=-gl)
endfunction()

# wingbeat_add_verification(NAME <name> TARGET <exe> RANKS <n> ARGS ... CHECKS ... [LABELS ...])
# Runs a verification program that writes <name>.json, then asserts each CHECK
# ("key<=value", "key>=value", or "key=value+-tol") on the measured numbers in that file.
function(wingbeat_add_verification)
  cmake_parse_arguments(V "" "NAME;TARGET;RANKS;TIMEOUT" "ARGS;CHECKS;LABELS" ${ARGN})
  if(NOT V_TIMEOUT)
    set(V_TIMEOUT 600)
  endif()
  set(json ${CMAKE_CURRENT_BINARY_DIR}/${V_NAME}.json)
  wingbeat_mpi_command(cmd ${V_RANKS} $<TARGET_FILE:${V_TARGET}> ${V_ARGS} --json ${json})
  add_test(NAME ${V_NAME}_run COMMAND ${cmd})
  set_tests_properties(${V_NAME}_run PROPERTIES
    LABELS "verification;mpi;${V_LABELS}" PROCESSORS ${V_RANKS} TIMEOUT ${V_TIMEOUT}
    FIXTURES_SETUP ${V_NAME} ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1")
  add_test(NAME ${V_NAME}_check
    COMMAND $<TARGET_FILE:wingbeat_json_check> ${json} ${V_CHECKS})
  set_tests_properties(${V_NAME}_check PROPERTIES
    LABELS "verification;${V_LABELS}" FIXTURES_REQUIRED ${V_NAME})
endfunction()
