# GoogleTest main shared by all test programs: starts MPI + FFTW, prints only on rank 0, and
# makes every rank agree on the verdict.
add_library(wingbeat_test_main STATIC support/mpi_gtest_main.cpp)
target_link_libraries(wingbeat_test_main PUBLIC wingbeat::fft GTest::gtest PRIVATE wingbeat_warnings)
target_include_directories(wingbeat_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
# shared_data.hpp's fallback when run by hand; CTest passes WINGBEAT_SHARED_DIR at run time instead.
target_compile_definitions(wingbeat_test_main PUBLIC WINGBEAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

wingbeat_add_gtest(NAME test_time SOURCES unit/test_time.cpp LIBS wingbeat::time)
wingbeat_add_gtest(NAME test_grid_fft MPI SOURCES unit/test_grid.cpp unit/test_fft.cpp
                   LIBS wingbeat::operators)
wingbeat_add_gtest(NAME test_pruned_transform MPI SOURCES unit/test_pruned_transform.cpp LIBS wingbeat::solver)
wingbeat_add_gtest(NAME test_node_exchange MPI SOURCES unit/test_node_exchange.cpp LIBS wingbeat::fft)
wingbeat_add_gtest(NAME test_operators MPI SOURCES unit/test_operators.cpp LIBS wingbeat::operators)
wingbeat_add_gtest(NAME test_solver MPI SOURCES unit/test_solver.cpp LIBS wingbeat::solver)
wingbeat_add_gtest(NAME test_penalization MPI SOURCES unit/test_penalization.cpp LIBS wingbeat::sponge)
wingbeat_add_gtest(NAME test_rigidbody SOURCES unit/test_rigidbody.cpp LIBS wingbeat::rigidbody)
wingbeat_add_gtest(NAME test_turbulence MPI SOURCES unit/test_turbulence.cpp LIBS wingbeat::turbulence)
wingbeat_add_gtest(NAME test_inflow MPI SOURCES unit/test_inflow.cpp LIBS wingbeat::inflow wingbeat::turbulence)
wingbeat_add_gtest(NAME test_insect SOURCES unit/test_insect.cpp LIBS wingbeat::insect)
wingbeat_add_gtest(NAME test_io SOURCES unit/test_time_series.cpp unit/test_run_folder.cpp LIBS wingbeat::io)
wingbeat_add_gtest(NAME test_campaign SOURCES unit/test_campaign.cpp LIBS wingbeat::campaign)
wingbeat_add_gtest(NAME test_post SOURCES unit/test_post.cpp LIBS wingbeat::post)
wingbeat_add_gtest(NAME test_post_fields MPI SOURCES unit/test_post_fields.cpp unit/test_frame_resample.cpp unit/test_field_file.cpp
                   LIBS wingbeat::post wingbeat::io)
wingbeat_add_gtest(NAME test_parameters SOURCES unit/test_parameters.cpp LIBS wingbeat::io
                   SHARED_FILTER "FlusiFiles.*")

# ci/sanitize.sh's proof that ThreadSanitizer sees OpenMP's threads (tsan preset only).
if(CMAKE_CXX_FLAGS MATCHES "sanitize=thread")
  add_executable(tsan_canary support/tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE OpenMP::OpenMP_CXX)
endif()

# Tests of the wingbeat program itself (label app): restart, outputs, stopping, bad input.
set(WINGBEAT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and h5py (Debian's)")
foreach(ranks 1 2)
  foreach(script restart fields stop penalization free_fall free_symmetry four_bees inlet disk_full unwritable kill
                 bad_checkpoint post_fields post_pressure body_frame)
    set(args $<TARGET_FILE:wingbeat> ${ranks} ${MPIEXEC_EXECUTABLE})
    if(NOT script STREQUAL "stop")
      list(APPEND args ${WINGBEAT_PYTHON})
    endif()
    add_test(NAME app_${script}_np${ranks} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/${script}_test.sh ${args})
    set_tests_properties(app_${script}_np${ranks} PROPERTIES LABELS "app;mpi" PROCESSORS ${ranks}
      ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 300)
  endforeach()
endforeach()
# The kill soak (label slow, by hand): 25 kills per case at 2 ranks, another seed.
add_test(NAME app_kill_soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/kill_test.sh $<TARGET_FILE:wingbeat> 2
         ${MPIEXEC_EXECUTABLE} ${WINGBEAT_PYTHON} 25 7)
set_tests_properties(app_kill_soak PROPERTIES LABELS "slow;app;mpi" PROCESSORS 2
  ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 1800)
add_test(NAME app_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_corpus.sh
         $<TARGET_FILE:wingbeat> ${MPIEXEC_EXECUTABLE})
set_tests_properties(app_bad_inputs PROPERTIES LABELS "app;mpi" PROCESSORS 2
  ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 300)
# The paper's Table I as the project's data: its printed T0 and Re_lambda against its other columns.
add_test(NAME data_hit_table1 COMMAND ${WINGBEAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/hit_table_test.py
         ${PROJECT_SOURCE_DIR}/verification/reference/hit_table1.csv)
set_tests_properties(data_hit_table1 PROPERTIES LABELS "unit")
# The rendered flow picture (ParaView, headless): skipped where ParaView cannot start.
add_test(NAME app_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/render_test.sh $<TARGET_FILE:wingbeat>
         ${MPIEXEC_EXECUTABLE} ${WINGBEAT_PYTHON})
set_tests_properties(app_render PROPERTIES LABELS "app" SKIP_RETURN_CODE 77
  ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 300)
add_test(NAME app_campaign_stats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/campaign_stats_test.sh
         $<TARGET_FILE:wingbeat> ${WINGBEAT_PYTHON})
set_tests_properties(app_campaign_stats PROPERTIES LABELS "app")
# Campaigns: the local launcher end to end with a kill and a resume, and the Slurm launcher
# against a one-node Slurm the test starts (skips where Slurm is missing or cannot start).
add_test(NAME app_campaign COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/campaign_test.sh
         $<TARGET_FILE:wingbeat> ${MPIEXEC_EXECUTABLE})
add_test(NAME app_campaign_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/campaign_slurm_test.sh
         $<TARGET_FILE:wingbeat> ${MPIEXEC_EXECUTABLE})
set_tests_properties(app_campaign app_campaign_slurm PROPERTIES LABELS "app" SKIP_RETURN_CODE 77
  ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 600)
add_test(NAME app_post COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/post_test.sh $<TARGET_FILE:wingbeat>)
set_tests_properties(app_post PROPERTIES LABELS "app")
add_test(NAME app_docs_schema COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/docs_schema_test.sh
         $<TARGET_FILE:wingbeat> ${PROJECT_SOURCE_DIR}/docs/usage.md)
set_tests_properties(app_docs_schema PROPERTIES LABELS "app")

# FLUSI regression (label regression): reads FLUSI's references in ../shared in place.
add_executable(test_flusi_regression regression/test_flusi_kinematics.cpp)
target_link_libraries(test_flusi_regression PRIVATE wingbeat::io wingbeat::post wingbeat_test_main GTest::gtest wingbeat_warnings)
add_test(NAME test_flusi_regression COMMAND test_flusi_regression)
set_tests_properties(test_flusi_regression PROPERTIES LABELS "regression" ENVIRONMENT "OMP_NUM_THREADS=1")
wingbeat_add_shared_test(test_flusi_regression)
add_executable(test_flusi_mask regression/test_flusi_mask.cpp)
target_link_libraries(test_flusi_mask PRIVATE wingbeat::io wingbeat_test_main GTest::gtest wingbeat_warnings)
foreach(ranks 1 2)
  wingbeat_mpi_command(cmd ${ranks} $<TARGET_FILE:test_flusi_mask>)
  add_test(NAME test_flusi_mask_np${ranks} COMMAND ${cmd})
  set_tests_properties(test_flusi_mask_np${ranks} PROPERTIES LABELS "regression;mpi" PROCESSORS ${ranks}
    ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1")
  wingbeat_add_shared_test(test_flusi_mask_np${ranks})
endforeach()
# The flow regressions (bumblebee, free-flying coin): each script runs FLUSI's case and writes
# its measured errors to a JSON in the build folder.
foreach(regression flow freeflight)
  foreach(ranks 1 2)
    set(name app_${regression}_flusi_np${ranks})
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/${regression}_test.sh
             $<TARGET_FILE:wingbeat> ${ranks} ${MPIEXEC_EXECUTABLE} ${WINGBEAT_PYTHON} ${WINGBEAT_SHARED_DIR}
             ${CMAKE_BINARY_DIR}/flusi_${regression}_regression_np${ranks}.json)
    set_tests_properties(${name} PROPERTIES LABELS "regression;app;mpi" PROCESSORS ${ranks}
      ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1")
    wingbeat_add_shared_test(${name})
  endforeach()
endforeach()
foreach(ranks 1 2)
  add_test(NAME app_dry_run_flusi_np${ranks} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/dry_run_test.sh
           $<TARGET_FILE:wingbeat> ${ranks} ${MPIEXEC_EXECUTABLE} ${WINGBEAT_PYTHON} ${WINGBEAT_SHARED_DIR})
  set_tests_properties(app_dry_run_flusi_np${ranks} PROPERTIES LABELS "regression;app;mpi" PROCESSORS ${ranks}
    ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1")
  wingbeat_add_shared_test(app_dry_run_flusi_np${ranks})
endforeach()

wingbeat_tests_skip_x_probe()
