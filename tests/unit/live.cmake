# SPDX-License-Identifier: MIT
# Live-mice helpers that need no devices (the device tier has the rest).
odomice_add_qtest(tst_stream_clock SOURCES unit/tst_stream_clock.cpp LABELS unit TIMEOUT 30)
