# SPDX-License-Identifier: MIT
# Benchmarks: label `bench`, excluded from CI (ctest -LE bench). Each compares
# against a baseline in the same run and prints the ratio.
#
# odomice_add_benchmark(NAME SOURCES a.cpp... [LIBS ...])
function(odomice_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE odomice::core odomice_warnings benchmark::benchmark ${B_LIBS})
  target_compile_definitions(${name} PRIVATE ODOMICE_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS bench TIMEOUT 3600)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/estimator_bench.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/recording_bench.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/track_bench.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/simulator_bench.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/live_bench.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/gui_bench.cmake OPTIONAL)
