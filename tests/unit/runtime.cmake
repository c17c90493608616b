# Tests of the robot runtime (odomice/odometer.hpp).
odomice_add_qtest(tst_odometer SOURCES unit/tst_odometer.cpp LABELS unit TIMEOUT 60)
