# SPDX-License-Identifier: MIT
# CLI end-to-end tests (label cli): run the real odomice binary.
odomice_add_qtest(tst_cli SOURCES cli/tst_cli.cpp LABELS cli)
add_dependencies(tst_cli odomice)

# --version, `odomice` alone = --help (issue 15).
odomice_add_qtest(tst_cli_conventions SOURCES cli/tst_cli_conventions.cpp LABELS cli TIMEOUT 60)
target_compile_definitions(tst_cli_conventions PRIVATE ODOMICE_EXPECTED_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_cli_conventions odomice)
