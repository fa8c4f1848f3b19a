# Verification studies: each program measures errors against exact solutions or reference
# data, prints a table and writes --json; the *_check tests assert on the measured numbers.
add_executable(wingbeat_json_check common/json_check.cpp)
target_link_libraries(wingbeat_json_check PRIVATE wingbeat_warnings)

set(WINGBEAT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The shared/ folder beside the checkout (reference data, read in place)")

add_executable(taylor_green taylor_green/taylor_green.cpp)
target_link_libraries(taylor_green PRIVATE wingbeat::all wingbeat_warnings)

wingbeat_add_verification(NAME taylor_green_tg2d TARGET taylor_green RANKS 2 ARGS --case tg2d
  CHECKS "tg2d_max_rel_error<=1e-12" "tg2d_max_rel_error_np1<=1e-12" "tg2d_max_rel_error_np2<=1e-12")
wingbeat_add_verification(NAME taylor_green_ab2 TARGET taylor_green RANKS 2 ARGS --case ab2
  CHECKS "ab2_order=2.0+-0.1")
wingbeat_add_verification(NAME taylor_green_ranks TARGET taylor_green RANKS 2 ARGS --case ranks
  CHECKS "rank_invariance<=1e-12")
# Peak of the 512³ reference (REFERENCES.md §A1.2): eps 0.012858 at t = 8.97; targets at 128³:
# 3 % on the value, ±0.15 on the time.
wingbeat_add_verification(NAME taylor_green_tgv1600 TARGET taylor_green RANKS 2 TIMEOUT 900
  ARGS --case tgv1600 --n 64,128
       --reference ${WINGBEAT_SHARED_DIR}/data/reference/tgv_re1600_512.csv
  CHECKS "tgv1600_128_peak_eps=0.012858+-0.000386" "tgv1600_128_peak_t=8.97+-0.15")
