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
wingbeat_add_gtest(NAME test_solver MPI SOURCES unit/test_solver.cpp unit/test_time_schemes.cpp LIBS wingbeat::solver)
wingbeat_add_gtest(NAME test_penalization MPI SOURCES unit/test_penalization.cpp unit/test_mask_overlap.cpp
                   LIBS wingbeat::sponge)
wingbeat_add_gtest(NAME test_sponge MPI SOURCES unit/test_sponge.cpp LIBS wingbeat::sponge)
wingbeat_add_gtest(NAME test_scalar MPI SOURCES unit/test_scalar.cpp LIBS wingbeat::scalar)
wingbeat_add_gtest(NAME test_rigidbody SOURCES unit/test_rigidbody.cpp LIBS wingbeat::rigidbody)
wingbeat_add_gtest(NAME test_turbulence MPI SOURCES unit/test_turbulence.cpp LIBS wingbeat::turbulence)
wingbeat_add_gtest(NAME test_inflow MPI SOURCES unit/test_inflow.cpp LIBS wingbeat::inflow wingbeat::turbulence)
wingbeat_add_gtest(NAME test_insect SOURCES unit/test_insect.cpp LIBS wingbeat::insect)
wingbeat_add_gtest(NAME test_insect_shapes SOURCES unit/test_insect_shapes.cpp unit/test_kinematics_loader.cpp LIBS wingbeat::insect wingbeat::io)
wingbeat_add_gtest(NAME test_insect_jerry SOURCES unit/test_insect_jerry.cpp LIBS wingbeat::insect wingbeat::io)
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
                 bad_checkpoint post_fields post_pressure body_frame flusi_command_line mask_overlap)
    set(args $<TARGET_FILE:wingbeat> ${ranks} ${MPIEXEC_EXECUTABLE})
    if(NOT script MATCHES "^(stop|flusi_command_line)$")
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
         $<TARGET_FILE:wingbeat> ${PROJECT_SOURCE_DIR}/docs/reference/parameters.md)
set_tests_properties(app_docs_schema PROPERTIES LABELS "app")
# The front door: every command's and post command's --help, misspelt names, --version, the
# plot scripts' --help; and docs/reference/commands.md must be what the program's help prints.
add_test(NAME app_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/help_test.sh $<TARGET_FILE:wingbeat>
         ${PROJECT_SOURCE_DIR} ${WINGBEAT_PYTHON})
add_test(NAME app_docs_commands COMMAND ${WINGBEAT_PYTHON} ${PROJECT_SOURCE_DIR}/app/scripts/command_reference.py
         $<TARGET_FILE:wingbeat> ${PROJECT_SOURCE_DIR}/docs/reference/commands.md --check)
add_test(NAME app_case COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/case_test.sh $<TARGET_FILE:wingbeat>
         ${PROJECT_SOURCE_DIR}/app/cases)
set_tests_properties(app_help app_docs_commands app_case PROPERTIES LABELS "app")
# Every relative link of README.md, DEVELOPERS.md and docs/ (files and headings), and every docs/*.md
# path named in their text, must exist: pages move (docs/guide, reference, results, design).
add_test(NAME docs_links COMMAND ${WINGBEAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/links_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS "unit")
# Every `wingbeat ...` line in the guides' and references' code blocks names a real command and only
# options its --help lists.
add_test(NAME docs_guide_commands COMMAND ${WINGBEAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/guide_commands_test.py
         $<TARGET_FILE:wingbeat> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_guide_commands PROPERTIES LABELS "app")
# The first guide's run and plot blocks, taken from the page and run as written (the demo case,
# one beat, about 10 s).
add_test(NAME docs_first_guide COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/first_guide_test.sh $<TARGET_FILE:wingbeat>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_first_guide PROPERTIES LABELS "app;mpi")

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
# FLUSI's scalar case with FLUSI's grad D: every key file as FLUSI's, and an exact continuation.
# At 2 ranks only (45 s in the coverage build): the scalar's 1-rank paths are test_scalar_np1's,
# and FLUSI's suite runs the same case at 2 ranks too.
foreach(ranks 2)
  add_test(NAME app_scalar_flusi_np${ranks} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/scalar_flusi_test.sh
           $<TARGET_FILE:wingbeat> ${ranks} ${MPIEXEC_EXECUTABLE} ${WINGBEAT_PYTHON} ${WINGBEAT_SHARED_DIR})
  set_tests_properties(app_scalar_flusi_np${ranks} PROPERTIES LABELS "regression;app;mpi" PROCESSORS ${ranks}
    ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 600)
  wingbeat_add_shared_test(app_scalar_flusi_np${ranks})
endforeach()

# FLUSI's own test suite (label flusi_suite; ci/flusi_suite.sh runs it in an optimized build):
# each of FLUSI's 22 scripts unchanged, as FLUSI's unittest.sh runs it, judged by Wingbeat's
# reimplementation of FLUSI's judges (tests/flusi_suite/run_suite_test.sh). Each test states
# what it must show: pass, refused:KEY (a feature Wingbeat lacks, refused before any output), or
# sad:CHECKS (runs, and exactly these checks differ from FLUSI's references); docs/flusi.md
# gives the reason and the measured error of each.
set(flusi_suite_expectations
  "insects_mask_BB_tethered|sad:mask_000250.key,mask_000500.key,mask_000750.key,mask_001000.key,usy_000750.key,usz_000750.key"
  "insects_mask_FF_tethered|sad:mask_000250.key,mask_000500.key,mask_000750.key,usy_000000.key,usy_000500.key,usy_001000.key"
  "insects_mask_FF_tethered_bodyrotated|sad:mask_000500.key,mask_000750.key,usy_000750.key"
  "insects_mask_FF_tethered_kineloader|sad:mask_002250.key,mask_003000.key,usx_000750.key,usx_003000.key,usy_000750.key,usz_000750.key"
  "insects_mask_FF_moving_rotation|sad:usy_000500.key"
  "insects_mask_FF_moving_rotationtranslation|pass"
  "insects_mask_jerry|pass"
  "insects_mask_corrugation|refused:save_only_one_period"
  "insects_flow_FF_tethered|sad:energy.t,forces.t,forces_part1.t,forces_part2.t,forces_part3.t,mask_000750.key,mask_001000.key,usy_000000.key,usy_001000.key,vorabs_000250.key,vorabs_000500.key,vorabs_000750.key,vorabs_001000.key"
  "insects_flow_FF_freeflight|sad:energy.t,forces.t,forces_part1.t,forces_part2.t,forces_part3.t,rigidsolidsolver.t,vorabs_000250.key,vorabs_000500.key,vorabs_000750.key,vorabs_001000.key"
  "insects_flow_BB_tethered_AB2|sad:energy.t,forces.t,forces_part1.t,forces_part2.t,forces_part3.t,mask_000250.key,vorabs_000250.key"
  "insects_flow_BB_tethered_AB2_periodic|sad:energy.t,forces.t,forces_part1.t,forces_part2.t,forces_part3.t,mask_000250.key,vorabs_000250.key"
  "insects_flow_BB_tethered_RK4|sad:energy.t,forces.t,forces_part1.t,forces_part2.t,forces_part3.t,mask_000250.key,vorabs_000250.key"
  "insects_flow_COIN_freeflight|sad:energy.t"
  "vortexring1_AB2|sad:p_000000.key,p_000300.key,ux_000000.key,ux_000300.key,uy_000000.key,uy_000300.key,uz_000000.key,uz_000300.key,vorx_000000.key,vorx_000300.key,vorx_000500.key,vory_000000.key,vory_000300.key,vorz_000000.key,vorz_000300.key"
  "vortexring2_RK2|sad:missing,missing,missing,missing,missing,missing,missing,p_000000.key,ux_000000.key,uy_000000.key,uz_000000.key,vorx_000000.key,vory_000000.key,vorz_000000.key"
  "vortexring4_sponge|sad:p_000000.key,ux_000000.key,uy_000000.key,uy_000500.key,uz_000000.key,uz_000500.key,vorx_000000.key,vory_000000.key,vorz_000000.key"
  "sphere|pass"
  "sphere_restart|pass"
  "sphere_sponge_RK2|sad:forces.t,p_002010.key,p_003010.key,ux_002010.key,ux_003010.key,uy_002010.key,uy_003010.key,uz_002010.key,uz_003010.key,vorx_002010.key,vorx_003010.key,vory_002010.key,vory_003010.key,vorz_002010.key,vorz_003010.key"
  "striding|pass"
  "scalar|sad:scalar1_000250.key,scalar1_000501.key,scalar1_000750.key,scalar1_001000.key")
foreach(entry ${flusi_suite_expectations})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 expect)
  add_test(NAME flusi_suite_${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flusi_suite/run_suite_test.sh ${name}
           ${expect} $<TARGET_FILE:wingbeat> ${MPIEXEC_EXECUTABLE} ${WINGBEAT_SHARED_DIR} ${CMAKE_BINARY_DIR}/flusi_suite)
  set_tests_properties(flusi_suite_${name} PROPERTIES LABELS "flusi_suite;app;mpi" PROCESSORS 2
    ENVIRONMENT "${WINGBEAT_MPI_TEST_ENV};OMP_NUM_THREADS=1" TIMEOUT 900 FIXTURES_SETUP flusi_suite_runs)
  wingbeat_add_shared_test(flusi_suite_${name})
endforeach()
# The suite's table (happy, sad, time per test) and flusi_suite.json, after the tests that ran.
add_test(NAME flusi_suite_summary COMMAND ${WINGBEAT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/flusi_suite/summarize.py
         ${CMAKE_BINARY_DIR}/flusi_suite ${CMAKE_BINARY_DIR}/flusi_suite.json)
set_tests_properties(flusi_suite_summary PROPERTIES LABELS "flusi_suite" FIXTURES_CLEANUP flusi_suite_runs)
wingbeat_add_shared_test(flusi_suite_summary)

wingbeat_tests_skip_x_probe()
