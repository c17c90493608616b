# SPDX-License-Identifier: MIT
# A robot's runtime using odomice: a standalone project built against the
# installed package (the .deb, or `cmake --install` into any prefix):
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=/where/odomice/is] && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(robot_runtime LANGUAGES CXX)

find_package(odomice 1.0 REQUIRED)  # -> odomice::core (C++20, headers, libodomice_core.so)

add_executable(robot-runtime main.cpp)
target_link_libraries(robot-runtime PRIVATE odomice::core)
