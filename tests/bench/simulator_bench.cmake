# SPDX-License-Identifier: MIT
# Benchmarks of the simulator area.
odomice_add_benchmark(bench_simulator SOURCES bench/bench_simulator.cpp)
