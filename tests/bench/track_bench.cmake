# SPDX-License-Identifier: MIT
# End-to-end tracking throughput and memory on 30 minutes of simulated mice.
odomice_add_benchmark(bench_track SOURCES bench/bench_track.cpp)
