# SPDX-License-Identifier: MIT
# Tests of the recording area (readers, writer, bad input, streaming memory).
odomice_add_qtest(tst_recording_read SOURCES unit/tst_recording_read.cpp LABELS unit)
odomice_add_qtest(tst_recording_write SOURCES unit/tst_recording_write.cpp LABELS unit)
odomice_add_qtest(tst_recording_bad_input SOURCES unit/tst_recording_bad_input.cpp LABELS unit)
odomice_add_qtest(tst_recording_streaming SOURCES unit/tst_recording_streaming.cpp LABELS unit)
