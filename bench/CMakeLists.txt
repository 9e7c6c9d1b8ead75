# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)

# One Google Benchmark binary per bench/bench_*.cc; run them with tools/bench.sh.
file(GLOB ARMBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
foreach(src ${ARMBENCH_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE armbench_cli benchmark::benchmark)
endforeach()
# BM_ObserverUpdate/c_linear_plugin loads the C example the tests build (tests/CMakeLists.txt).
add_dependencies(bench_step example_c_linear)
target_compile_definitions(bench_step PRIVATE
  ARMBENCH_BENCH_C_LINEAR="${CMAKE_BINARY_DIR}/test_plugins/libexample_c_linear.so")
