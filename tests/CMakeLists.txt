find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per tests/test_*.cc, each discovered by ctest.
# Per-test timeout: 60 s for every case in a plain build (the long studies are split into one
# case per scenario, manifest entry or example command, and the examples' clip commands run
# shortened: tests/test_readme_examples.cc says how). A sanitizer build (ASan + UBSan at -O1)
# runs the same tests 3-5x slower, so it gets 5x the budget rather than a list of exclusions.
if(ARMBENCH_SANITIZE)
  set(ARMBENCH_TEST_TIMEOUT 300)
else()
  set(ARMBENCH_TEST_TIMEOUT 60)
endif()
file(GLOB ARMBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
foreach(src ${ARMBENCH_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # The engine's own test links the engine library alone: a link error here is an arrow from
  # the engine up to the studies, figures, video or CLI.
  set(layer armbench_cli)
  if(name STREQUAL "test_engine")
    set(layer armbench_engine)
  endif()
  target_link_libraries(${name} PRIVATE ${layer} GTest::gmock GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(name STREQUAL "test_fuzz_regressions")
    target_link_libraries(${name} PRIVATE armbench_fuzz_harness)  # replays through fuzz/
  endif()
  add_dependencies(${name} armbench)
  # NO_PRETTY_VALUES: a parameterised case is named by its generator's label, never by a
  # byte dump of its parameter (which holds heap pointers and changes from run to run).
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       NO_PRETTY_VALUES PROPERTIES TIMEOUT ${ARMBENCH_TEST_TIMEOUT})
endforeach()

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

# Plugin libraries the plugin tests load (tests/test_plugins.cc): the two examples built in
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
foreach(test test_plugins test_step_allocations)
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
