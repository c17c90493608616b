add_executable(odomice-gui main.cpp ${PROJECT_SOURCE_DIR}/resources/odomice.qrc)
set_target_properties(odomice-gui PROPERTIES AUTORCC ON)
target_link_libraries(odomice-gui PRIVATE odomice_ui odomice_warnings)
install(TARGETS odomice-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
