# SPDX-License-Identifier: MIT
# Live-mice latency benchmark (label bench): fake umockdev mice, so the
# binary runs under umockdev-wrapper (odomice_fake_testbed: tests/device/device.cmake).
add_executable(bench_live_latency bench/bench_live_latency.cpp)
target_link_libraries(bench_live_latency PRIVATE odomice::core odomice_warnings benchmark::benchmark
                                                 odomice_fake_testbed)
add_test(NAME bench_live_latency COMMAND ${UMOCKDEV_WRAPPER} $<TARGET_FILE:bench_live_latency>)
set_tests_properties(bench_live_latency PROPERTIES LABELS bench TIMEOUT 600
  ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0")
# Scale of the one tracking run: 8 mice x 8 kHz through a live Tracker, and
# the Tracker against the Estimator directly on 4 mice x 1 kHz (in process).
odomice_add_benchmark(bench_tracker_scale SOURCES bench/bench_tracker_scale.cpp)
