# Tests of the calibration area: solver against the simulator (unit), export
# and the calibrate / export commands end to end (cli).
odomice_add_qtest(tst_calibration SOURCES unit/tst_calibration.cpp LABELS unit)
