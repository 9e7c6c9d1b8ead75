# SPDX-License-Identifier: MIT
# The Python module `armbench`: the pure-Python package python/armbench/ plus the extension
# armbench._core, laid out together in <build>/python so that `PYTHONPATH=<build>/python`
# imports the build tree (docs/python.md). The extension links the same static layers as the
# armbench program, so those are compiled -fPIC when the module is built (Debian's default
# position-independent executable code cannot go into a shared object).
set_target_properties(armbench_engine armbench_figures armbench_video armbench_studies armbench_cli
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
file(GLOB ARMBENCH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(armbench_python_core MODULE ${ARMBENCH_PYTHON_SOURCES})
target_link_libraries(armbench_python_core PRIVATE armbench_cli)
set(ARMBENCH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/armbench)
set_target_properties(armbench_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${ARMBENCH_PYTHON_DIR})
# The pure-Python files, copied next to the extension at every build.
file(GLOB ARMBENCH_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/armbench/*.py)
add_custom_target(armbench_python ALL
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ARMBENCH_PYTHON_FILES}
                          ${ARMBENCH_PYTHON_DIR}
                  DEPENDS armbench_python_core)
add_dependencies(armbench_python_core armbench)  # the tests compare with the program's output

# The module's tests (tests/python/, pytest) and the notebook of examples/python/, executed,
# so that `ctest` covers both. One ctest per pytest file; the build tree's module first on the
# path.
set(ARMBENCH_PYTHON_ENV PYTHONPATH=${CMAKE_BINARY_DIR}/python ARMBENCH_EXE=$<TARGET_FILE:armbench>
    PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
file(GLOB ARMBENCH_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
foreach(f ${ARMBENCH_PYTEST_FILES})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${ARMBENCH_PYTHON_ENV}" TIMEOUT 180)
endforeach()
# jupyter nbconvert (Debian's jupyter-nbconvert) runs every cell; a cell that raises fails it.
add_test(NAME python_notebook
         COMMAND ${Python_EXECUTABLE} -m nbconvert --to notebook --execute
                 --ExecutePreprocessor.timeout=300 --output-dir ${CMAKE_BINARY_DIR}/notebook
                 ${CMAKE_SOURCE_DIR}/examples/python/armbench_tour.ipynb
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/python)
set_tests_properties(python_notebook PROPERTIES TIMEOUT 300 ENVIRONMENT
                     "${ARMBENCH_PYTHON_ENV};ARMBENCH_FIGURE_DIR=${CMAKE_BINARY_DIR}/notebook")
