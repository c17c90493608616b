# CLI end-to-end tests (label cli): run the real odomice binary.
odomice_add_qtest(tst_cli SOURCES cli/tst_cli.cpp LABELS cli)
add_dependencies(tst_cli odomice)
