# SPDX-License-Identifier: MIT
# Device tests (label device): the real libudev / libevdev code against fake
# mice made with umockdev (../shared/TESTING-DEVICES.md). In-process test beds
# need the umockdev preload, so those binaries run under umockdev-wrapper;
# the CLI tests start `umockdev-run ... -- odomice ...` themselves.
pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET umockdev-1.0)
find_program(UMOCKDEV_WRAPPER umockdev-wrapper REQUIRED)
find_program(UMOCKDEV_RUN umockdev-run REQUIRED)

# Fake devices as data (no umockdev dependency) and the test bed around them.
add_library(odomice_fake_mice STATIC device/support/fake_mouse.cpp)
target_link_libraries(odomice_fake_mice PUBLIC odomice::core PRIVATE odomice_warnings)
target_include_directories(odomice_fake_mice PUBLIC ${CMAKE_CURRENT_LIST_DIR}/support)
add_library(odomice_fake_testbed STATIC device/support/fake_testbed.cpp)
target_link_libraries(odomice_fake_testbed PUBLIC odomice_fake_mice PkgConfig::UMOCKDEV PRIVATE odomice_warnings)

# odomice_add_device_test(NAME SOURCES a.cpp... [LIBS ...]): like
# odomice_add_qtest, but the test command is `umockdev-wrapper NAME`.
function(odomice_add_device_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE odomice::core odomice_warnings Qt6::Core Qt6::Test
                                        odomice_fake_testbed ${T_LIBS})
  target_compile_definitions(${name} PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_FOREACH)
  add_test(NAME ${name} COMMAND ${UMOCKDEV_WRAPPER} $<TARGET_FILE:${name}>)
  # The preload can trip ASan's library-order check in sanitizer builds;
  # QtTest's watchdog thread leaks now and then at exit next to umockdev's
  # GLib thread (support/lsan-qtest.supp says why that one is suppressed).
  # Harmless in builds without sanitizers.
  set_tests_properties(${name} PROPERTIES LABELS device TIMEOUT 60
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=verify_asan_link_order=0:fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/device/support/lsan-qtest.supp")
endfunction()

odomice_add_device_test(tst_live_discovery SOURCES device/tst_live_discovery.cpp)
odomice_add_device_test(tst_live_source SOURCES device/tst_live_source.cpp)
odomice_add_device_test(tst_live_odometer SOURCES device/tst_live_odometer.cpp)  # robot runtime, live
odomice_add_qtest(tst_ps2_mouse SOURCES device/tst_ps2_mouse.cpp LABELS device TIMEOUT 60)
odomice_add_qtest(tst_live_cli SOURCES device/tst_live_cli.cpp LABELS device TIMEOUT 60
  LIBS odomice_fake_mice)
target_compile_definitions(tst_live_cli PRIVATE UMOCKDEV_RUN="${UMOCKDEV_RUN}")
add_dependencies(tst_live_cli odomice)

# Live `odomice track` keeps writing rows while the mice are still.
odomice_add_qtest(tst_live_track_idle SOURCES device/tst_live_track_idle.cpp LABELS device TIMEOUT 60
  LIBS odomice_fake_mice)
target_compile_definitions(tst_live_track_idle PRIVATE UMOCKDEV_RUN="${UMOCKDEV_RUN}")
add_dependencies(tst_live_track_idle odomice)
