# Tests of this area: odomice_add_qtest(...)
