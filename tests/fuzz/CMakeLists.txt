# libFuzzer targets (WINGBEAT_FUZZ=ON, the `fuzz` preset: clang, every layer instrumented with
# -fsanitize=fuzzer-no-link plus address and undefined). ci/fuzz.sh builds and runs them.
foreach(target ini kinematics time_series)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE wingbeat::io wingbeat::post)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
