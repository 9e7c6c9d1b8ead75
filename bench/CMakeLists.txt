find_package(benchmark REQUIRED)

# One Google Benchmark binary per bench/bench_*.cc; run them with tools/bench.sh.
file(GLOB ARMBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
foreach(src ${ARMBENCH_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE armbench_cli benchmark::benchmark)
endforeach()
