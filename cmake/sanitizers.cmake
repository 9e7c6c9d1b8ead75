# SPDX-License-Identifier: MIT
# Sanitizer and fuzzing builds (tools/test.sh --sanitize, tools/fuzz.sh). Included before any
# target is defined, so the flags reach every library, test and executable of the tree.
#   -DARMBENCH_SANITIZE=address,undefined   ASan + UBSan (any -fsanitize= list)
#   -DARMBENCH_FUZZ=ON                      libFuzzer targets in fuzz/ (clang only)
set(ARMBENCH_SANITIZE "" CACHE STRING
    "comma-separated -fsanitize= list for every target, e.g. address,undefined (empty: none)")
option(ARMBENCH_FUZZ "build the libFuzzer targets in fuzz/ (clang; use with ARMBENCH_SANITIZE)"
       OFF)

if(ARMBENCH_SANITIZE)
  string(REPLACE "," ";" ARMBENCH_SANITIZE_LIST "${ARMBENCH_SANITIZE}")
  # Frame pointers for readable stacks; every UB report is fatal, so ctest sees it as a failure.
  # _GLIBCXX_ASSERTIONS bounds-checks std::vector/string operator[], which ASan cannot see
  # inside a vector's capacity.
  add_compile_options(-fsanitize=${ARMBENCH_SANITIZE} -fno-omit-frame-pointer
                      -D_GLIBCXX_ASSERTIONS)
  if("undefined" IN_LIST ARMBENCH_SANITIZE_LIST)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  add_link_options(-fsanitize=${ARMBENCH_SANITIZE})
  # RelWithDebInfo here is -O1 with line tables, the sanitizers' usual choice: about half the
  # build time of -O2 -g on this code (Eigen, nlohmann::json), and every report still names
  # file and line.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only -DNDEBUG")
  else()
    set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  endif()
endif()

if(ARMBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARMBENCH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; only the fuzz executables link libFuzzer's main().
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
