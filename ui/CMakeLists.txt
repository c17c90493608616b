# SPDX-License-Identifier: GPL-3.0-or-later
# odomice_ui: Qt 6 Widgets + QCustomPlot views binding to odomice_core. One
# library; its folders show the roles (as PulseView's pv/views, pv/dialogs,
# pv/toolbars, pv/data). Headers are included from this directory, by folder:
# "model/track_history.hpp", "views/path_view.hpp", "main_window.hpp".
#
# Top level: the window and what it holds together — MainWindow, the
# TrackingSession (the GUI thread's side of a run, which views register
# with: QtCore only, no widgets), startup (the first source), AppSettings
# and the mice's colours shared by views/ and calibration_wizard/.
# Qt WebSockets: the "Connect to robot…" client (remote/); 6.4 for
# QWebSocketHandshakeOptions (the Foxglove subprotocol).
find_package(Qt6 6.4 REQUIRED COMPONENTS WebSockets)
add_library(odomice_ui STATIC
  tracking_session.cpp tracking_session.hpp
  startup.cpp startup.hpp
  app_settings.cpp app_settings.hpp
  mouse_colors.hpp
  health_style.cpp health_style.hpp
  main_window.cpp main_window.hpp)

# model/: the GUI's data without Qt — the acquisition thread and the batch it
# hands over, the history the views read, its decimated path, the per-mouse
# activity, opening a SourceSpec, and the A/B re-run. Compiled as an object
# library that sees odomice_core and nothing of Qt, so a Qt include here is a
# compile error, not a review finding; its objects are archived into
# libodomice_ui.a (still one library to link).
add_library(odomice_ui_model OBJECT
  model/source_opening.cpp model/source_opening.hpp
  model/simulator_faults.cpp model/simulator_faults.hpp
  model/step_batch.hpp model/step_buffer.hpp
  model/acquisition_worker.cpp model/acquisition_worker.hpp
  model/path_decimator.cpp model/path_decimator.hpp
  model/sleeve_simplifier.hpp
  model/mouse_activity.cpp model/mouse_activity.hpp
  model/track_history.cpp model/track_history.hpp
  model/health_spans.cpp model/health_spans.hpp
  model/rerun.cpp model/rerun.hpp)
target_include_directories(odomice_ui_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(odomice_ui_model PUBLIC odomice::core PRIVATE odomice_warnings)
target_link_libraries(odomice_ui PRIVATE odomice_ui_model)

# remote/: a robot's mice over the network, a Source like the core's five
# (Qt WebSockets on its own thread; its header is Qt-free, so model/'s
# source_opening can open one).
target_sources(odomice_ui PRIVATE
  remote/remote_source.cpp remote/remote_source.hpp)

# views/: what draws — the path, the plots over time, the mice table (its
# item model formats for display: colours, status lights), the status bar
# fields, the replay bar and the toolbar's source combo.
target_sources(odomice_ui PRIVATE
  views/mice_table_model.cpp views/mice_table_model.hpp
  views/feed_line.cpp views/feed_line.hpp
  views/cached_curve.cpp views/cached_curve.hpp
  views/path_view.cpp views/path_view.hpp
  views/time_plot.cpp views/time_plot.hpp
  views/residual_plot.cpp views/residual_plot.hpp
  views/health_timeline.cpp views/health_timeline.hpp
  views/speed_gauge.cpp views/speed_gauge.hpp
  views/twist_plot.cpp views/twist_plot.hpp
  views/replay_bar.cpp views/replay_bar.hpp
  views/source_combo.cpp views/source_combo.hpp
  views/status_line.cpp views/status_line.hpp
  views/live_status.cpp views/live_status.hpp)

# dialogs/: small modal questions — a robot's address, the measured end
# mark, the udev rule to copy or save.
target_sources(odomice_ui PRIVATE
  dialogs/connect_dialog.cpp dialogs/connect_dialog.hpp
  dialogs/end_mark_dialog.cpp dialogs/end_mark_dialog.hpp
  dialogs/udev_rule_dialog.cpp dialogs/udev_rule_dialog.hpp)

# actions/: what the menus and toolbars do — open a source (asking for its
# files), export, record, the A/B comparison, the Calibration menu — and
# build_window_actions, which places them all.
target_sources(odomice_ui PRIVATE
  actions/exporters.cpp actions/exporters.hpp
  actions/source_actions.cpp actions/source_actions.hpp
  actions/simulator_actions.cpp actions/simulator_actions.hpp
  actions/export_actions.cpp actions/export_actions.hpp
  actions/ab_compare_action.cpp actions/ab_compare_action.hpp
  actions/record_action.cpp actions/record_action.hpp
  actions/calibration_actions.cpp actions/calibration_actions.hpp
  actions/window_actions.cpp actions/window_actions.hpp)

# calibration_wizard/: the wizard (issue 6), one page per file.
include(calibration_wizard/sources.cmake)

set_target_properties(odomice_ui PROPERTIES AUTOMOC ON)
target_include_directories(odomice_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No QT_NO_FOREACH here: qcustomplot.h itself uses foreach in its templates.
target_compile_definitions(odomice_ui PUBLIC QT_NO_CAST_FROM_ASCII)
if(ODOMICE_PCH)  # qcustomplot.h (all of QtWidgets + QtPrintSupport) is ~8.7 s of each file's compile
  target_precompile_headers(odomice_ui PRIVATE <QtWidgets> <qcustomplot.h> <vector> <string>)
endif()
find_package(Threads REQUIRED)
target_link_libraries(odomice_ui
  PUBLIC odomice::core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6 Threads::Threads
  PRIVATE odomice_warnings Qt6::WebSockets)
