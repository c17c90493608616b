# SPDX-License-Identifier: MIT
# Fuzzing (docs/design.md#testing): the harness each libFuzzer target runs, the unit
# test that replays every committed reproducer through it under the normal
# build (label unit; under the asan preset it runs with the sanitizers), and
# with ODOMICE_BUILD_FUZZERS=ON (clang) the fuzz targets themselves.
option(ODOMICE_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs CMAKE_CXX_COMPILER=clang++)" OFF)

add_library(odomice_fuzz_harness STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_harness.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_harness_raw_frames.cpp)
target_link_libraries(odomice_fuzz_harness PUBLIC odomice::core PRIVATE odomice_warnings)
target_include_directories(odomice_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)

odomice_add_qtest(tst_fuzz_regressions SOURCES unit/tst_fuzz_regressions.cpp LABELS unit
  LIBS odomice_fuzz_harness)
target_compile_definitions(tst_fuzz_regressions PRIVATE
  ODOMICE_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")

if(ODOMICE_BUILD_FUZZERS)
  include(fuzz/fuzz.cmake)
endif()

# Faults with asserted outcomes (bad recordings, extreme counts, bad
# calibrations, RLIMIT_FSIZE during `odomice calibrate -o`, determinism soak).
odomice_add_qtest(tst_faults SOURCES unit/tst_faults.cpp LABELS unit TIMEOUT 600)
add_dependencies(tst_faults odomice)
# The soak for an hour of simulated time (label bench: not in CI).
add_test(NAME tst_faults_soak_hour COMMAND tst_faults soak_is_deterministic_finite_and_flat)
set_tests_properties(tst_faults_soak_hour PROPERTIES LABELS bench TIMEOUT 1800
  ENVIRONMENT "ODOMICE_SOAK_S=3600")

# `odomice record` killed with SIGKILL under umockdev (label device).
odomice_add_qtest(tst_faults_record SOURCES device/tst_faults_record.cpp LABELS device TIMEOUT 120
  LIBS odomice_fake_mice)
target_compile_definitions(tst_faults_record PRIVATE UMOCKDEV_RUN="${UMOCKDEV_RUN}")
# odomice runs under the umockdev preload: ASan's link-order check would refuse it.
set_tests_properties(tst_faults_record PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=verify_asan_link_order=0")
add_dependencies(tst_faults_record odomice)

# A recording larger than 2 GiB streamed in constant memory, in process and
# through `odomice info` / `odomice track` (label bench: writes ~2.4 GB to
# /tmp once, then reuses it).
if(ODOMICE_BUILD_BENCHMARKS)
  odomice_add_qtest(tst_big_recording SOURCES bench/tst_big_recording.cpp LABELS bench TIMEOUT 1800)
  add_dependencies(tst_big_recording odomice)
endif()

# Security properties: paths inside files never opened, udev-rule text
# never from a file's strings, bounded pose CSV lines (label unit).
odomice_add_qtest(tst_faults_security SOURCES unit/tst_faults_security.cpp LABELS unit TIMEOUT 120)
add_dependencies(tst_faults_security odomice)
