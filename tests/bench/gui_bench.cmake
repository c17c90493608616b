# Benchmarks of the desktop application (need Qt Widgets + QCustomPlot).
if(ODOMICE_BUILD_GUI)
  odomice_add_benchmark(bench_gui_replot SOURCES bench/bench_gui_replot.cpp LIBS odomice_ui)
  set_target_properties(bench_gui_replot PROPERTIES AUTOMOC ON)
  set_tests_properties(bench_gui_replot PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
