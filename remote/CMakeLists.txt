# SPDX-License-Identifier: MIT
# odomice_remote: the Foxglove WebSocket server behind `odomice serve`
# (docs/remote-protocol.md). Qt-free, and apart from odomice_core so a
# robot's runtime never needs the websocket dependencies.
find_package(Threads REQUIRED)
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp)
find_path(ASIO_INCLUDE_DIR asio.hpp)
if(NOT WEBSOCKETPP_INCLUDE_DIR OR NOT ASIO_INCLUDE_DIR)
  message(FATAL_ERROR "odomice_remote needs websocketpp and standalone asio "
                      "(Debian: libwebsocketpp-dev libasio-dev; scripts/install-deps.sh)")
endif()

# websocketpp 0.8 does not compile as C++20 (template-ids on constructors),
# so its one translation unit is C++17. It must not link odomice_core, whose
# cxx_std_20 requirement would propagate: it takes the include paths only.
add_library(odomice_remote_ws OBJECT src/foxglove_server.cpp)
set_target_properties(odomice_remote_ws PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                                                   CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(odomice_remote_ws PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  $<TARGET_PROPERTY:odomice_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(odomice_remote_ws SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_compile_definitions(odomice_remote_ws PRIVATE ASIO_STANDALONE)
target_link_libraries(odomice_remote_ws PRIVATE odomice_warnings nlohmann_json::nlohmann_json
                                                Threads::Threads)

add_library(odomice_remote STATIC
  src/client_message.cpp
  src/channels.cpp
  $<TARGET_OBJECTS:odomice_remote_ws>)
add_library(odomice::remote ALIAS odomice_remote)
set_target_properties(odomice_remote PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(odomice_remote PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The core holds the protocol's names and messages (odomice/foxglove_*.hpp);
# nlohmann for parsing the clients' messages.
target_link_libraries(odomice_remote
  PUBLIC odomice::core Threads::Threads
  PRIVATE odomice_warnings nlohmann_json::nlohmann_json)
