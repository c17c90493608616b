# SPDX-License-Identifier: MIT
# Source checks (no build): documentation links and code references to
# docs/ sections resolve (docs/design.md#testing); a fixture with broken
# links proves the check reports them.
add_test(NAME tst_doc_links
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/doc_links.cmake)
add_test(NAME tst_doc_links_fixture
         COMMAND ${CMAKE_COMMAND} -DCHECKER=${CMAKE_CURRENT_LIST_DIR}/doc_links.cmake
                 -DFIXTURE=${CMAKE_CURRENT_LIST_DIR}/fixtures/doc_links
                 -P ${CMAKE_CURRENT_LIST_DIR}/doc_links_fixture.cmake)
set_tests_properties(tst_doc_links tst_doc_links_fixture PROPERTIES LABELS unit)
