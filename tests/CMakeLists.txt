# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# Per-test timeout: 60 s for every case in a plain build (the long studies are split into one
# case per scenario, manifest entry or example command, and the examples' clip commands run
# shortened: tests/cli/test_readme_examples.cc says how). A sanitizer build (ASan + UBSan at -O1)
# runs the same tests 3-5x slower, so it gets 5x the budget rather than a list of exclusions.
if(ARMBENCH_SANITIZE)
  set(ARMBENCH_TEST_TIMEOUT 300)
else()
  set(ARMBENCH_TEST_TIMEOUT 60)
endif()
# One gtest executable per folder of tests/, the folders mirroring src/ (tests/runner/ tests
# src/runner/, ...), named test_<folder>; every case discovered by ctest.
# A folder whose tests include nothing above the engine (no studies/, figures/, stats/, video/,
# cli/, fuzz harness) links the engine library alone: a link error there is an arrow from the
# engine up to a higher layer. tests/engine/ is always such a folder.
file(GLOB ARMBENCH_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${ARMBENCH_TEST_DIRS})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/test_*.cc)
  if(NOT IS_DIRECTORY ${dir} OR NOT sources)
    continue()
  endif()
  get_filename_component(folder ${dir} NAME)
  set(name test_${folder})
  add_executable(${name} ${sources})
  set(layer armbench_engine)
  foreach(src ${sources})
    file(STRINGS ${src} upward REGEX "^#include \"(studies|figures|stats|video|cli)/|fuzz_harness")
    if(upward)
      set(layer armbench_cli)
    endif()
  endforeach()
  if(folder STREQUAL "engine" AND NOT layer STREQUAL "armbench_engine")
    message(FATAL_ERROR "tests/engine/ includes a header above the engine")
  endif()
  target_link_libraries(${name} PRIVATE ${layer} GTest::gmock GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The tests' own code at -O1 in a Release tree; the code under test (the libraries) keeps
  # -O3. A gtest-heavy file compiles in about 70 % of its -O3 time (tests/cli/test_cli_runs.cc:
  # 5.6 s against 7.9 s CPU), and no -O level changes a floating-point result (ISO C++ mode
  # contracts nothing into FMAs; nothing is reassociated without -ffast-math).
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  add_dependencies(${name} armbench)
  # NO_PRETTY_VALUES: a parameterised case is named by its generator's label, never by a
  # byte dump of its parameter (which holds heap pointers and changes from run to run).
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       NO_PRETTY_VALUES PROPERTIES TIMEOUT ${ARMBENCH_TEST_TIMEOUT})
endforeach()
target_link_libraries(test_cli PRIVATE armbench_fuzz_harness)  # test_fuzz_regressions replays through fuzz/

# tools/slurm/ on a real one-node Slurm cluster started on localhost (needs root, slurm-wlm and
# munge; skipped with a message otherwise). RESOURCE_LOCK: one private cluster at a time.
add_test(NAME slurm_job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm.sh $<TARGET_FILE:armbench>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180
                     RESOURCE_LOCK slurm_cluster)

# The GNU parallel flow of docs/many-machines.md (shards with --resume, then merge) == a local --jobs 2 run;
# skipped with a message when GNU parallel (Debian package `parallel`) is not installed.
add_test(NAME gnu_parallel_shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gnu_parallel/test_gnu_parallel.sh
                 $<TARGET_FILE:armbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(gnu_parallel_shards PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# Every command that writes, on a full file system (a small tmpfs filled to the last byte):
# exit 3 naming the file, nothing left behind. Needs root to mount; skipped otherwise.
add_test(NAME full_disk_every_command
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk/test_full_disk.sh
                 $<TARGET_FILE:armbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(full_disk_every_command PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)

# Code checks (a second): no function over 80 lines beyond the pending list, no tracker ids.
add_test(NAME code_checks COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_function_size.sh)
# Every source file names its licence in its first lines (tools/check_spdx.sh --fix adds it).
add_test(NAME spdx_headers COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_spdx.sh ${CMAKE_SOURCE_DIR})
# Every test case: a name of at most 32 characters and its claim in a comment above it.
add_test(NAME test_names COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_test_names.sh)
# The files of every target can share a unity batch: no file-local name met twice in a target.
add_test(NAME unity_names COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/check_unity_names.py)

# Plugin libraries the plugin tests load (tests/plugin_host/test_plugins.cc): the two examples built in
# tree, and one misbehaving fixture per rule the loader enforces.
add_library(example_c_linear MODULE ${CMAKE_SOURCE_DIR}/examples/plugins/c_linear_observer/c_linear.c)
add_library(example_my_pd MODULE ${CMAKE_SOURCE_DIR}/examples/plugins/cpp_pd_controller/my_pd.cc)
set(ARMBENCH_TEST_PLUGINS example_c_linear example_my_pd)
foreach(fixture FAILS_AT_RUN NAN CLASH OTHER_ABI NO_ENTRY CREATE_FAILS)
  string(TOLOWER fixture_${fixture} target)
  add_library(${target} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/plugins/fixture_plugin.c)
  target_compile_definitions(${target} PRIVATE FIXTURE_${fixture})
  list(APPEND ARMBENCH_TEST_PLUGINS ${target})
endforeach()
foreach(target ${ARMBENCH_TEST_PLUGINS})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  # As armbench_add_plugin builds them (cmake/package/armbenchConfig.cmake.in): ISO C/C++.
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
endforeach()
foreach(test test_plugin_host test_runner)  # test_plugins.cc, test_step_allocations.cc
  add_dependencies(${test} ${ARMBENCH_TEST_PLUGINS})
  target_compile_definitions(${test} PRIVATE
                             ARMBENCH_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
endforeach()

# The installed SDK end to end: cmake --install into a temporary prefix, both examples built
# out of tree against it, run by the installed program (tests/plugin_sdk/test_installed_sdk.sh).
add_test(NAME installed_plugin_sdk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_sdk/test_installed_sdk.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
# Two CMake projects configured and built: minutes on a loaded machine, not seconds.
set_tests_properties(installed_plugin_sdk PROPERTIES TIMEOUT 300)
