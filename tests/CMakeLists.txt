find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per tests/test_*.cc, each discovered by ctest.
file(GLOB ARMBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
foreach(src ${ARMBENCH_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE armbench_cli GTest::gmock GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(name STREQUAL "test_fuzz_regressions")
    target_link_libraries(${name} PRIVATE armbench_fuzz_harness)  # replays through fuzz/
  endif()
  add_dependencies(${name} armbench)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endforeach()
