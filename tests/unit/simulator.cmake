# SPDX-License-Identifier: MIT
# Tests of the simulator area.
odomice_add_qtest(tst_simulator SOURCES unit/tst_simulator.cpp LABELS unit)
odomice_add_qtest(tst_simulator_faults SOURCES unit/tst_simulator_faults.cpp LABELS unit)
