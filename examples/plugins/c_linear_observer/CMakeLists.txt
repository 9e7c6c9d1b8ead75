# SPDX-License-Identifier: MIT
# A pure-C observer against an installed armbench:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<armbench prefix> && cmake --build build
#   armbench run er3_table2 --plugin build/libc_linear.so --set 'observers[+]={"kind":"c_linear"}'
cmake_minimum_required(VERSION 3.18)
project(c_linear_observer LANGUAGES C)
find_package(armbench REQUIRED)
armbench_add_plugin(c_linear c_linear.c)
