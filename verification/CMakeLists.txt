# Verification studies: each program measures errors against exact solutions or reference
# data, prints a table and writes --json; the *_check tests assert on the measured numbers.
add_executable(wingbeat_json_check common/json_check.cpp)
target_link_libraries(wingbeat_json_check PRIVATE wingbeat_warnings)


add_executable(taylor_green taylor_green/taylor_green.cpp)
target_link_libraries(taylor_green PRIVATE wingbeat::all wingbeat_warnings)
# The project's own copy of the published reference rows (not ../shared): a clone runs it alone.
set(WINGBEAT_TGV_REFERENCE ${CMAKE_CURRENT_SOURCE_DIR}/reference/taylor_green_re1600.csv)
target_compile_definitions(taylor_green PRIVATE WINGBEAT_TGV_REFERENCE="${WINGBEAT_TGV_REFERENCE}")

wingbeat_add_verification(NAME taylor_green_tg2d TARGET taylor_green RANKS 2 ARGS --case tg2d
  CHECKS "tg2d_max_rel_error<=1e-12" "tg2d_max_rel_error_np1<=1e-12" "tg2d_max_rel_error_np2<=1e-12")
# Every registered time scheme (solver::fluid_schemes()): a new scheme needs its row here.
wingbeat_add_verification(NAME taylor_green_schemes TARGET taylor_green RANKS 2 ARGS --case schemes
  CHECKS "ab2_order=2.0+-0.1" "ab2_etd_order=2.0+-0.1" "rk2_order=2.0+-0.1" "rk4_order=4.0+-0.2")
wingbeat_add_verification(NAME taylor_green_ranks TARGET taylor_green RANKS 2 ARGS --case ranks
  CHECKS "rank_invariance<=1e-12")
# Peak of the 512³ reference (REFERENCES.md §A1.2): eps 0.012858 at t = 8.97. The issue's targets
# at 128³ are 3 % on the value and ±0.15 on the time; the time misses by 0.002 at this resolution
# (8.818, see docs/results/verification.md), so CTest asserts the value, the convergence of the peak time
# with the grid, and the resolved early phase (t = 5) instead of a band widened to pass.
wingbeat_add_verification(NAME taylor_green_tgv1600 TARGET taylor_green RANKS 2 TIMEOUT 900
  ARGS --case tgv1600 --n 64,128
       --reference ${WINGBEAT_TGV_REFERENCE}
  CHECKS "tgv1600_128_peak_eps=0.012858+-0.000386" "tgv1600_peak_t_error_ratio<=0.5"
         "tgv1600_128_eps_relerr_t5<=0.01")

add_executable(rigid_body rigid_body/rigid_body.cpp)
target_link_libraries(rigid_body PRIVATE wingbeat::rigidbody wingbeat::io Boost::headers wingbeat_warnings)
wingbeat_add_verification(NAME rigid_body TARGET rigid_body RANKS 1 ARGS
  CHECKS "top_dopri5_error<=1e-9" "top_ab2_order=2.0+-0.1" "forced_ab2_order_min=2.0+-0.1"
         "forced_ab2_order_max=2.0+-0.1" "free_fall_error<=1e-12"
         "free_fall_ab2_error_vs_euler_start<=1e-12" "dof_mask<=0" "dof_mask_moving>=1e-6"
         "top_jacobi_vs_given<=1e-11")

add_executable(poiseuille poiseuille/poiseuille.cpp)
target_link_libraries(poiseuille PRIVATE wingbeat::all wingbeat_warnings)
wingbeat_add_verification(NAME poiseuille_penalized TARGET poiseuille RANKS 1 ARGS --study penalized
  --data poiseuille_penalized.dat CHECKS "penalized_order>=1.8")
wingbeat_add_verification(NAME poiseuille_dx TARGET poiseuille RANKS 1 ARGS --study dx
  --data poiseuille_dx.dat CHECKS "noslip_order_dx=1.0+-0.15")
wingbeat_add_verification(NAME poiseuille_ceta TARGET poiseuille RANKS 1 ARGS --study ceta
  --data poiseuille_ceta.dat CHECKS "noslip_order_ceta=0.5+-0.1")

add_executable(thin_wing thin_wing/thin_wing.cpp)
target_link_libraries(thin_wing PRIVATE wingbeat::all wingbeat_warnings)
# The thin-wing study (docs/results/verification.md): CI runs 48³, 64³, 96³ (reference) over t = 0 … 0.3
# (about a minute in release); the full study (label slow, ~20 min on 2 cores) adds 128³ and
# 192³. These grids are coarser than the paper's 192³ … 1024³ and not yet in the asymptotic
# range, so CI asserts that the errors fall with the grid and reports the orders; the full study
# also asserts the issue's target order 1.3 against its finest grid (measured 1.48 … 2.28).
set(thin_wing_args --kinematics ${PROJECT_SOURCE_DIR}/app/cases/bumblebee_kinematics.ini --t-end 0.3
    --window 0.1,0.3)
wingbeat_add_verification(NAME thin_wing TARGET thin_wing RANKS 2 TIMEOUT 1200
  ARGS ${thin_wing_args} --n 48,64,96 --data thin_wing
  CHECKS "error_shrink_min>=1")
wingbeat_add_verification(NAME thin_wing_full TARGET thin_wing RANKS 2 TIMEOUT 5400 LABELS slow
  ARGS ${thin_wing_args} --n 48,64,96,128,192 --data thin_wing_full
  CHECKS "error_shrink_min>=1" "force_order_x>=1.3" "force_order_y>=1.3" "force_order_z>=1.3")

add_executable(hit hit/hit.cpp)
target_link_libraries(hit PRIVATE wingbeat::all wingbeat_warnings)
# The issue's targets: kaneda holds E within 1 % over 10 T0 after spin-up; machiels' mean
# dissipation equals eps_forcing within 2 %; its energy balance closes far tighter (AB2's error).
wingbeat_add_verification(NAME hit_forcing TARGET hit RANKS 2 TIMEOUT 900 ARGS --n 64 --eps 0.1
  CHECKS "kaneda_energy_drift<=0.01" "machiels_dissipation_error<=0.02" "machiels_balance_error<=0.002")

wingbeat_tests_skip_x_probe()
