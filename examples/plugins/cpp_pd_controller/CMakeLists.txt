# SPDX-License-Identifier: MIT
# A C++ controller against an installed armbench:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<armbench prefix> && cmake --build build
#   armbench run arm3_sim1 --plugin build/libmy_pd.so --set 'controller={"kind":"my_pd"}'
cmake_minimum_required(VERSION 3.18)
project(cpp_pd_controller LANGUAGES CXX)
find_package(armbench REQUIRED)
armbench_add_plugin(my_pd my_pd.cc)
