# SPDX-License-Identifier: MIT
# The fuzz harness (fuzz_harness.*: input format, sandbox, target bodies) is built in every
# tree, so tests/cli/test_fuzz_regressions.cc replays saved inputs through the same code. The
# libFuzzer executables need -DARMBENCH_FUZZ=ON (clang; tools/fuzz.sh): every library is then
# compiled with -fsanitize=fuzzer-no-link (cmake/sanitizers.cmake) and they link libFuzzer.
add_library(armbench_fuzz_harness STATIC fuzz_harness.cc)
target_link_libraries(armbench_fuzz_harness PUBLIC armbench_studies)
target_include_directories(armbench_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

if(ARMBENCH_FUZZ)
  foreach(name fuzz_scenario fuzz_run)
    add_executable(${name} ${name}.cc)
    target_link_libraries(${name} PRIVATE armbench_fuzz_harness)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_executable(fuzz_dict fuzz_dict.cc)  # prints the dictionary tools/fuzz.sh passes
  target_link_libraries(fuzz_dict PRIVATE armbench_fuzz_harness)  # ExtremeNumbers()
endif()
