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
# Every source file's first line names its licence; the fixture has a
# missing line and a wrong licence that the check must name.
add_test(NAME tst_spdx_lines
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/spdx_lines.cmake)
add_test(NAME tst_spdx_lines_fixture
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_LIST_DIR}/fixtures/spdx
                 -P ${CMAKE_CURRENT_LIST_DIR}/spdx_lines.cmake)
# Passes when the check names both bad files (its exit code is then 1).
set_tests_properties(tst_spdx_lines_fixture PROPERTIES PASS_REGULAR_EXPRESSION
  "core/no_line\\.hpp:1: want '// SPDX-License-Identifier: MIT'.*ui/wrong_licence\\.cpp:1: want '// SPDX-License-Identifier: GPL-3\\.0-or-later', found '// SPDX-License-Identifier: MIT'")
set_tests_properties(tst_spdx_lines tst_spdx_lines_fixture PROPERTIES LABELS unit)
# The `default` preset is what scripts/build.sh configures.
add_test(NAME tst_default_preset
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/default_preset.cmake)
set_tests_properties(tst_default_preset PROPERTIES LABELS unit)
# CHANGELOG.md's newest release is the project's version.
add_test(NAME tst_changelog_version
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_LIST_DIR}/changelog_version.cmake)
set_tests_properties(tst_changelog_version PROPERTIES LABELS unit)
