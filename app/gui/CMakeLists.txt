# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(odomice-gui main.cpp ${PROJECT_SOURCE_DIR}/resources/odomice.qrc)
set_target_properties(odomice-gui PROPERTIES AUTORCC ON)
target_link_libraries(odomice-gui PRIVATE odomice_ui odomice_warnings)
# `odomice-gui --version`: the project version (CMakeLists.txt, also the .deb's).
target_compile_definitions(odomice-gui PRIVATE ODOMICE_VERSION="${PROJECT_VERSION}")
install(TARGETS odomice-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
