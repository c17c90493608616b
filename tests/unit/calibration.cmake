# SPDX-License-Identifier: MIT
# Tests of the calibration area: solver against the simulator (unit), export
# and the calibrate / export commands end to end (cli).
odomice_add_qtest(tst_calibration SOURCES unit/tst_calibration.cpp LABELS unit)
odomice_add_qtest(tst_calibration_steps SOURCES unit/tst_calibration_steps.cpp LABELS unit)
odomice_add_qtest(tst_calibration_export SOURCES unit/tst_calibration_export.cpp LABELS unit)
odomice_add_qtest(tst_cli_calibrate SOURCES cli/tst_cli_calibrate.cpp LABELS cli)
add_dependencies(tst_cli_calibrate odomice)
odomice_add_qtest(tst_umbmark SOURCES unit/tst_umbmark.cpp LABELS unit)
odomice_add_qtest(tst_calibration_tracking SOURCES unit/tst_calibration_tracking.cpp LABELS unit)
odomice_add_qtest(tst_calibration_rejects SOURCES unit/tst_calibration_rejects.cpp LABELS unit)
