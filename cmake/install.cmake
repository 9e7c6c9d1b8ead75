# SPDX-License-Identifier: MIT
# `cmake --install build --prefix P`: the program, the plugin SDK headers, the CMake package
# (armbenchConfig.cmake with armbench_add_plugin), a pkg-config file, and the models, scenarios
# and docs under P/share/armbench (an installed armbench finds its scenarios there by name).
# `cpack -G DEB` in the build directory packs the same tree.
# Installing (and cpack) packs what `cmake --build build` built, without first building every
# test and benchmark of the tree ("all").
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ARMBENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/armbench)
file(STRINGS ${CMAKE_SOURCE_DIR}/include/armbench/plugin.h ARMBENCH_ABI_LINE
     REGEX "^#define ARMBENCH_PLUGIN_ABI_VERSION [0-9]+")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" ARMBENCH_PLUGIN_ABI_VERSION "${ARMBENCH_ABI_LINE}")

install(TARGETS armbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/include/armbench/plugin.h
              ${CMAKE_SOURCE_DIR}/include/armbench/plugin.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/armbench)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/models ${CMAKE_SOURCE_DIR}/scenarios
        DESTINATION ${ARMBENCH_INSTALL_DATADIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs DESTINATION ${ARMBENCH_INSTALL_DATADIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples DESTINATION ${ARMBENCH_INSTALL_DATADIR})

# Header-only SDK: arch-independent, under share/ (found by find_package and pkg-config).
set(ARMBENCH_PACKAGE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/armbench)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/package/armbenchConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/armbenchConfig.cmake
                              INSTALL_DESTINATION ${ARMBENCH_PACKAGE_DIR}
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR
                                        ARMBENCH_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/armbenchConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/armbenchConfig.cmake
              ${CMAKE_BINARY_DIR}/package/armbenchConfigVersion.cmake
        DESTINATION ${ARMBENCH_PACKAGE_DIR})
# The pkg-config file finds its prefix from where it lies (${pcfiledir}), so the tree may move.
configure_file(${CMAKE_SOURCE_DIR}/cmake/package/armbench.pc.in ${CMAKE_BINARY_DIR}/package/armbench.pc
               @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/package/armbench.pc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

set(CPACK_PACKAGE_NAME armbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "armbench maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Benchmarks for robot-arm joint-torque observers and position controllers on MuJoCo")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libmujoco2.2.2 | libmujoco-dev, libosmesa6, libavcodec59, libavformat59, libswscale6, libpng16-16, libssl3, gnuplot-nox")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
