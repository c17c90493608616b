# SPDX-License-Identifier: MIT
# Remote stream (odomice serve, docs/remote-protocol.md).
#  - tst_remote_messages (unit): the client-message parser, the encoders, the
#    documented schemas, the fuzz corpus + reproducers; no sockets.
#  - tst_remote_frames (unit): the client side (odomice/foxglove_decode.hpp):
#    RawFrames decode against the encoder, errors, bounds, framing.
#  - tst_remote_serve (cli): `odomice serve` end to end with an independent
#    Node.js client (@foxglove/ws-protocol, tests/remote/node: `npm ci` by
#    scripts/install-deps.sh) and a raw socket client; loopback, port 0.
odomice_add_qtest(tst_remote_messages SOURCES remote/tst_remote_messages.cpp LABELS unit
  LIBS odomice::remote nlohmann_json::nlohmann_json TIMEOUT 60)
target_include_directories(tst_remote_messages PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/remote)
target_compile_definitions(tst_remote_messages PRIVATE
  ODOMICE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  ODOMICE_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")

odomice_add_qtest(tst_remote_frames SOURCES remote/tst_remote_frames.cpp LABELS unit
  LIBS odomice::remote TIMEOUT 60)

odomice_add_qtest(tst_remote_serve SOURCES remote/tst_remote_serve.cpp LABELS cli TIMEOUT 180)
add_dependencies(tst_remote_serve odomice)
target_include_directories(tst_remote_serve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/remote)
target_compile_definitions(tst_remote_serve PRIVATE
  ODOMICE_REMOTE_NODE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/remote/node")

# Live (fake) mice served to the Node.js client: label device, under
# umockdev-run like tst_live_cli (device.cmake defines odomice_fake_mice).
find_program(UMOCKDEV_RUN umockdev-run REQUIRED)
odomice_add_qtest(tst_remote_live SOURCES remote/tst_remote_live.cpp LABELS device TIMEOUT 60
  LIBS odomice_fake_mice)
add_dependencies(tst_remote_live odomice)
target_include_directories(tst_remote_live PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/device/support)
target_compile_definitions(tst_remote_live PRIVATE UMOCKDEV_RUN="${UMOCKDEV_RUN}"
  ODOMICE_REMOTE_NODE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/remote/node")
