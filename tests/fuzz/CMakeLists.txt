# libFuzzer targets (clang only; see the "fuzz" preset and scripts/fuzz.sh). The whole build is
# compiled with -fsanitize=fuzzer-no-link,address,undefined by the preset; the targets link the
# fuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "QUATVIZ_BUILD_FUZZERS needs clang (use: cmake --preset fuzz)")
endif()
foreach(name scene rotation sample_csv)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE quatviz::core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  quatviz_target_options(fuzz_${name})
endforeach()
