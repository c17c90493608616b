# SPDX-License-Identifier: MIT
# Benchmarks of the recording area: our streaming reader vs yaml-cpp's DOM.
find_package(yaml-cpp REQUIRED)
odomice_add_benchmark(bench_recording_load SOURCES bench/bench_recording_load.cpp LIBS yaml-cpp)
