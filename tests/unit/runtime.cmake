# SPDX-License-Identifier: MIT
# Tests of the robot runtime (odomice/odometer.hpp).
odomice_add_qtest(tst_odometer SOURCES unit/tst_odometer.cpp LABELS unit TIMEOUT 60)
# The one tracking run (odomice/tracker.hpp, tracking_run.hpp).
odomice_add_qtest(tst_tracker SOURCES unit/tst_tracker.cpp LABELS unit TIMEOUT 60)
# Only odomice::Tracker builds an Estimator (a source check, no build).
add_test(NAME tst_one_estimator_owner
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/../lint/one_estimator_owner.cmake)
set_tests_properties(tst_one_estimator_owner PROPERTIES LABELS unit)
