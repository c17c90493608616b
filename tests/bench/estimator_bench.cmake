# SPDX-License-Identifier: MIT
# Benchmarks of the estimator area: the closed-form fits vs Eigen's Umeyama.
odomice_add_benchmark(bench_estimator_fit SOURCES bench/bench_estimator_fit.cpp LIBS Eigen3::Eigen)
