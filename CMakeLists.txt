cmake_minimum_required(VERSION 3.18)
project(armbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# Every dependency is a Debian 12 package (see tools/setup.sh); nothing is downloaded.
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

# Version string baked into every scenario.json a run writes.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE ARMBENCH_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT ARMBENCH_GIT_DESCRIBE)
  set(ARMBENCH_GIT_DESCRIBE "unknown")
endif()

# Core engine: everything under src/ except the CLI entry point and video.
file(GLOB_RECURSE ARMBENCH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cc)
list(FILTER ARMBENCH_CORE_SOURCES EXCLUDE REGEX "/src/(cli/|video/|main.cc)")
add_library(armbench_core STATIC ${ARMBENCH_CORE_SOURCES})
target_include_directories(armbench_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(armbench_core PUBLIC mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(armbench_core PUBLIC
  ARMBENCH_VERSION="${ARMBENCH_GIT_DESCRIBE}"
  ARMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(armbench_core PUBLIC Threads::Threads)

# Headless rendering and encoding (OSMesa + FFmpeg), kept apart so the engine never needs GL.
file(GLOB ARMBENCH_VIDEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/video/*.cc)
add_library(armbench_video STATIC ${ARMBENCH_VIDEO_SOURCES})
target_link_libraries(armbench_video PUBLIC armbench_core PkgConfig::OSMESA PkgConfig::FFMPEG
                      PkgConfig::LIBPNG)

file(GLOB ARMBENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cc)
add_library(armbench_cli STATIC ${ARMBENCH_CLI_SOURCES})
target_link_libraries(armbench_cli PUBLIC armbench_core armbench_video CLI11::CLI11)
add_executable(armbench ${CMAKE_SOURCE_DIR}/src/main.cc)
target_link_libraries(armbench PRIVATE armbench_cli)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
