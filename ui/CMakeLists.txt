# odomice_ui: Qt 6 Widgets + QCustomPlot views binding to odomice_core.
# One file per job: the acquisition thread and its buffer, the session the
# GUI thread drains, the history the views read, then one file per view.
# Qt WebSockets: the "Connect to robot…" client (remote_source); 6.4 for
# QWebSocketHandshakeOptions (the Foxglove subprotocol).
find_package(Qt6 6.4 REQUIRED COMPONENTS WebSockets)
add_library(odomice_ui STATIC
  source_factory.cpp source_factory.hpp
  step_batch.hpp step_buffer.hpp
  acquisition_worker.cpp acquisition_worker.hpp
  path_decimator.cpp path_decimator.hpp
  cached_curve.cpp cached_curve.hpp
  mouse_activity.cpp mouse_activity.hpp
  track_history.cpp track_history.hpp
  tracking_session.cpp tracking_session.hpp
  batch_run.cpp batch_run.hpp
  startup.cpp startup.hpp
  mouse_colors.hpp
  mice_table_model.cpp mice_table_model.hpp
  path_view.cpp path_view.hpp
  time_plot.cpp time_plot.hpp
  residual_plot.cpp residual_plot.hpp
  twist_plot.cpp twist_plot.hpp
  replay_bar.cpp replay_bar.hpp
  source_picker.cpp source_picker.hpp
  remote_source.cpp remote_source.hpp
  connect_dialog.cpp connect_dialog.hpp
  app_settings.cpp app_settings.hpp
  exporters.cpp exporters.hpp
  end_mark_dialog.cpp end_mark_dialog.hpp
  udev_rule_dialog.cpp udev_rule_dialog.hpp
  status_line.cpp status_line.hpp
  live_status.cpp live_status.hpp
  source_chooser.cpp source_chooser.hpp
  export_actions.cpp export_actions.hpp
  ab_runner.cpp ab_runner.hpp
  record_action.cpp record_action.hpp
  calibration_actions.cpp calibration_actions.hpp
  window_actions.cpp window_actions.hpp
  main_window.cpp main_window.hpp)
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
