# SPDX-License-Identifier: MIT
odomice_add_qtest(tst_calibration_file SOURCES unit/tst_calibration_file.cpp LABELS unit)
odomice_add_qtest(tst_pose SOURCES unit/tst_pose.cpp LABELS unit)
odomice_add_qtest(tst_pose_csv SOURCES unit/tst_pose_csv.cpp LABELS unit)
