add_executable(odomice-gui main.cpp)
target_link_libraries(odomice-gui PRIVATE odomice_ui odomice_warnings)
install(TARGETS odomice-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
