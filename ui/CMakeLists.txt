# odomice_ui: Qt 6 Widgets + QCustomPlot views binding to odomice_core.
add_library(odomice_ui STATIC
  main_window.cpp main_window.hpp
  tracking_session.cpp tracking_session.hpp)
set_target_properties(odomice_ui PROPERTIES AUTOMOC ON)
target_include_directories(odomice_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No QT_NO_FOREACH here: qcustomplot.h itself uses foreach in its templates.
target_compile_definitions(odomice_ui PUBLIC QT_NO_CAST_FROM_ASCII)
target_link_libraries(odomice_ui
  PUBLIC odomice::core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
  PRIVATE odomice_warnings)
