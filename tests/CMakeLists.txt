# SPDX-License-Identifier: MIT
# Test tiers are CTest labels (docs/design.md#testing): unit, cli, gui, device, bench.
#
# odomice_add_qtest(NAME SOURCES a.cpp... LABELS unit... [LIBS ...] [TIMEOUT s])
# builds one Qt Test executable linked to odomice_core and registers it.

# Each test is one source (plus its moc): a unity build gains nothing.
set(CMAKE_UNITY_BUILD OFF)

function(odomice_add_qtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE odomice::core odomice_warnings Qt6::Core Qt6::Test ${T_LIBS})
  if(NOT odomice_ui IN_LIST T_LIBS)  # qcustomplot.h itself uses foreach
    target_compile_definitions(${name} PRIVATE QT_NO_FOREACH)
  endif()
  target_compile_definitions(${name} PRIVATE
    QT_NO_CAST_FROM_ASCII
    ODOMICE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ODOMICE_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
    ODOMICE_CLI="$<TARGET_FILE:odomice>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  if(odomice_ui IN_LIST T_LIBS)
    # Every GUI test sees the Qt modules of the shared GUI-test PCH: a test
    # with one more module's QT_*_LIB macro cannot use it (GCC: "not used
    # because QT_NETWORK_LIB is defined") and parsed it all again (~14 s).
    target_link_libraries(${name} PRIVATE Qt6::WebSockets)
  endif()
  if(ODOMICE_PCH)
    if(odomice_ui IN_LIST T_LIBS)
      target_precompile_headers(${name} REUSE_FROM odomice_gui_test_pch)
    else()
      target_precompile_headers(${name} REUSE_FROM odomice_test_pch)
    endif()
    # AUTOMOC's mocs_compilation.cpp is empty (each test includes its own
    # .moc), but with the PCH it loaded the 100-240 MB header image: ~1.3 s
    # per test for nothing.
    set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
      TARGET_DIRECTORY ${name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

if(ODOMICE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS WebSockets)  # every GUI test links it (odomice_add_qtest)
endif()

# Precompiled headers shared by every Qt Test executable (REUSE_FROM: one
# .gch per kind, built once). <QTest> alone is ~3.3 s of a test's ~10 s
# compile, qcustomplot.h + QtWidgets ~8.7 s; with ~50 test executables that
# was a third of a cold CI build. Two kinds, because Widgets tests see
# QT_WIDGETS_LIB (it changes what <QTest> declares) and no QT_NO_FOREACH.
if(ODOMICE_PCH)
  function(odomice_test_pch name)
    cmake_parse_arguments(P "" "" "LIBS;HEADERS;DEFS" ${ARGN})
    add_library(${name} OBJECT support/pch_anchor.cpp)
    target_link_libraries(${name} PRIVATE odomice::core odomice_warnings Qt6::Core Qt6::Test ${P_LIBS})
    target_compile_definitions(${name} PRIVATE ${P_DEFS}
      QT_NO_CAST_FROM_ASCII
      ODOMICE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      ODOMICE_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
      ODOMICE_CLI="$<TARGET_FILE:odomice>")
    target_precompile_headers(${name} PRIVATE ${P_HEADERS})
  endfunction()
  odomice_test_pch(odomice_test_pch DEFS QT_NO_FOREACH
    HEADERS <QTest> <QtCore> <vector> <string> <cmath> <algorithm>)
  if(ODOMICE_BUILD_GUI)
    odomice_test_pch(odomice_gui_test_pch LIBS odomice_ui Qt6::WebSockets
      HEADERS <QTest> <QtCore> <QtWidgets> <qcustomplot.h> <vector> <string> <cmath> <algorithm>)
  endif()
endif()

# One file per area, so parallel work does not collide here.
include(unit/base.cmake)
include(unit/estimator.cmake)
include(unit/simulator.cmake)
include(unit/recording.cmake)
include(unit/calibration.cmake)
include(unit/runtime.cmake)
include(unit/live.cmake)  # StreamClock
include(cli/cli.cmake)
include(remote/remote.cmake)
include(packaging/packaging.cmake)  # CMake package + example, .desktop, metainfo, udev-rule
include(interop/interop.cmake)  # MCAP export (writer bytes; @mcap/core read-back)
include(device/device.cmake)
include(unit/fuzz_regressions.cmake)  # reliability: fuzz, faults (after device: uses its test bed)
include(lint/lint.cmake)  # source checks: documentation links, SPDX lines
if(ODOMICE_BUILD_GUI)
  include(gui/gui.cmake)
endif()
if(ODOMICE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  include(bench/bench.cmake)
endif()

# umockdev replays each fake mouse on its own thread in real time; starved of
# CPU by tests running beside it, it delivers events late and in short reads,
# which no kernel does. The device tier is short (~15 s): run it alone.
get_property(odomice_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS odomice_tests)
  get_test_property(${t} LABELS labels)
  if("device" IN_LIST labels)
    set_tests_properties(${t} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()
