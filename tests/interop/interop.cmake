# SPDX-License-Identifier: MIT
# Interop area: MCAP export. tst_mcap_writer checks the writer's bytes
# (unit); tst_mcap_interop reads `odomice track -o RUN.mcap` back with the
# npm package @mcap/core under Node.js (tests/interop/node, `npm ci` in
# scripts/install-deps.sh) and compares it with the CSV of the same run.
# libzstd: the test decompresses the writer's chunks itself (mcap_layout.hpp).
odomice_add_qtest(tst_mcap_writer SOURCES unit/tst_mcap_writer.cpp LABELS unit TIMEOUT 60
  LIBS PkgConfig::LIBZSTD)
target_compile_definitions(tst_mcap_writer PRIVATE
  ODOMICE_INTEROP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/interop/data"
  ODOMICE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

odomice_add_qtest(tst_mcap_interop SOURCES interop/tst_mcap_interop.cpp LABELS cli TIMEOUT 120)
target_compile_definitions(tst_mcap_interop PRIVATE
  ODOMICE_INTEROP_NODE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/interop/node")
add_dependencies(tst_mcap_interop odomice)
