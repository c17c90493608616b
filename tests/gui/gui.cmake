# SPDX-License-Identifier: GPL-3.0-or-later
# GUI tests (label gui), QT_QPA_PLATFORM=offscreen.
odomice_add_qtest(tst_tracking_session SOURCES gui/tst_tracking_session.cpp LABELS gui LIBS odomice_ui)
odomice_add_qtest(tst_path_decimator SOURCES gui/tst_path_decimator.cpp LABELS gui LIBS odomice_ui)
odomice_add_qtest(tst_seek_resets SOURCES gui/tst_seek_resets.cpp gui/gui_test_support.hpp LABELS gui LIBS odomice_ui)
odomice_add_qtest(tst_main_window SOURCES gui/tst_main_window.cpp gui/gui_test_support.hpp LABELS gui LIBS odomice_ui)
odomice_add_qtest(tst_calibration_wizard SOURCES gui/tst_calibration_wizard.cpp gui/gui_test_support.hpp gui/wizard_test_support.hpp LABELS gui LIBS odomice_ui TIMEOUT 120)
# "Connect to robot…" against a scripted Foxglove WebSocket server (interop area).
find_package(Qt6 6.4 REQUIRED COMPONENTS WebSockets)
odomice_add_qtest(tst_remote_source SOURCES gui/tst_remote_source.cpp gui/gui_test_support.hpp LABELS gui
                  LIBS odomice_ui Qt6::WebSockets TIMEOUT 120)
add_dependencies(tst_remote_source odomice)  # the MCAP export is compared with the CLI
# ...and end to end against the real `odomice serve` (tst_remote_serve_gui).
odomice_add_qtest(tst_remote_serve_gui SOURCES gui/tst_remote_serve_gui.cpp gui/gui_test_support.hpp LABELS gui
                  LIBS odomice_ui TIMEOUT 90)
add_dependencies(tst_remote_serve_gui odomice)
odomice_add_qtest(tst_wizard_guidance SOURCES gui/tst_wizard_guidance.cpp gui/wizard_test_support.hpp LABELS gui LIBS odomice_ui TIMEOUT 60)
odomice_add_qtest(tst_simulator_menu SOURCES gui/tst_simulator_menu.cpp LABELS gui LIBS odomice_ui TIMEOUT 120)
odomice_add_qtest(tst_health_views SOURCES gui/tst_health_views.cpp gui/gui_test_support.hpp LABELS gui LIBS odomice_ui TIMEOUT 120)
odomice_add_qtest(tst_mice_table_freshness SOURCES gui/tst_mice_table_freshness.cpp gui/gui_test_support.hpp LABELS gui LIBS odomice_ui TIMEOUT 90)
