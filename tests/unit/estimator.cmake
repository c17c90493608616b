# SPDX-License-Identifier: MIT
# Tests of the estimator area (label unit).
odomice_add_qtest(tst_estimator_fit SOURCES unit/tst_estimator_fit.cpp LABELS unit LIBS Eigen3::Eigen)
odomice_add_qtest(tst_estimator_stream SOURCES unit/tst_estimator_stream.cpp LABELS unit)
odomice_add_qtest(tst_tracking_accuracy SOURCES unit/tst_tracking_accuracy.cpp LABELS unit)
odomice_add_qtest(tst_mouse_failures SOURCES unit/tst_mouse_failures.cpp LABELS unit)
odomice_add_qtest(tst_failure_figures SOURCES unit/tst_failure_figures.cpp LABELS unit TIMEOUT 600)
