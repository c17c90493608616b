add_executable(odomice
  main.cpp)
target_link_libraries(odomice PRIVATE odomice::core odomice_warnings CLI11::CLI11)
install(TARGETS odomice RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
