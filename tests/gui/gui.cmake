# GUI tests (label gui), QT_QPA_PLATFORM=offscreen.
odomice_add_qtest(tst_tracking_session SOURCES gui/tst_tracking_session.cpp LABELS gui LIBS odomice_ui)
odomice_add_qtest(tst_path_decimator SOURCES gui/tst_path_decimator.cpp LABELS gui LIBS odomice_ui)
