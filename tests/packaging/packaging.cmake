# SPDX-License-Identifier: MIT
# Packaging tests (label packaging; CI runs them: `ctest -LE bench`).
#  - the installed CMake package builds and runs examples/robot-runtime;
#  - the .desktop entry and the AppStream metainfo pass their validators;
#  - `odomice udev-rule` (label cli).
add_test(NAME tst_packaging_example
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging-example -DGENERATOR=${CMAKE_GENERATOR}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/install_and_build_example.cmake)
# The first run compiles the example (~15 s on a busy 2-core machine; ccache then).
set_tests_properties(tst_packaging_example PROPERTIES LABELS packaging TIMEOUT 120)

add_test(NAME tst_packaging_desktop
  COMMAND desktop-file-validate ${PROJECT_SOURCE_DIR}/packaging/io.github.odomice.odomice.desktop)
add_test(NAME tst_packaging_metainfo
  COMMAND appstreamcli validate --no-net --pedantic
          ${PROJECT_SOURCE_DIR}/packaging/io.github.odomice.odomice.metainfo.xml)
# The validators print warnings but exit 0 on some of them: fail on any output line
# that is not the success message.
set_tests_properties(tst_packaging_desktop tst_packaging_metainfo PROPERTIES LABELS packaging TIMEOUT 30)
set_tests_properties(tst_packaging_desktop PROPERTIES FAIL_REGULAR_EXPRESSION "error|warning|hint")
set_tests_properties(tst_packaging_metainfo PROPERTIES FAIL_REGULAR_EXPRESSION "^[EWI]:|error|warning")

odomice_add_qtest(tst_cli_udev_rule SOURCES cli/tst_cli_udev_rule.cpp LABELS cli TIMEOUT 60)
add_dependencies(tst_cli_udev_rule odomice)

if(ODOMICE_BUILD_GUI)
  # The GUI's udev-rule action (label gui, offscreen).
  odomice_add_qtest(tst_udev_rule_dialog SOURCES packaging/tst_udev_rule_dialog.cpp LABELS gui LIBS odomice_ui
                    TIMEOUT 60)
  # `odomice-gui --help` and `--version` with no display at all (a headless
  # robot, ssh) print instead of aborting for want of a platform plugin.
  odomice_add_qtest(tst_gui_without_display SOURCES packaging/tst_gui_without_display.cpp LABELS packaging
                    TIMEOUT 60)
  target_compile_definitions(tst_gui_without_display PRIVATE ODOMICE_GUI="$<TARGET_FILE:odomice-gui>"
                             ODOMICE_EXPECTED_VERSION="${PROJECT_VERSION}")
  add_dependencies(tst_gui_without_display odomice-gui)
endif()

# The bash completion offers exactly the subcommands, options and option
# values that `odomice [SUB] --help` lists.
add_test(NAME tst_packaging_completion
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/completion_matches_help.sh $<TARGET_FILE:odomice>
          ${PROJECT_SOURCE_DIR}/packaging/bash-completion/odomice)
set_tests_properties(tst_packaging_completion PROPERTIES LABELS packaging TIMEOUT 30)

# The .deb: its version, copyright (MIT + GPL-3.0-or-later), metainfo licence,
# bash completion and man pages (deb_contents.cmake). Like tst_packaging_example, it
# installs what the build holds: odomice and (with the GUI) odomice-gui must
# be built.
add_test(NAME tst_packaging_deb
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging-deb
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_contents.cmake)
# Both install into the build's install_manifest.txt: one at a time.
set_tests_properties(tst_packaging_deb PROPERTIES LABELS packaging TIMEOUT 120)
set_tests_properties(tst_packaging_example tst_packaging_deb PROPERTIES RESOURCE_LOCK odomice_install)

# The man pages (as installed: version filled in, gzipped) render with
# `man -l` and, like docs/cli.md, describe every subcommand and option of
# `odomice [SUB] --help` and `odomice-gui --help`.
set(man_gui "")
if(ODOMICE_BUILD_GUI)
  set(man_gui $<TARGET_FILE:odomice-gui>)
endif()
add_test(NAME tst_packaging_man
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/man_pages_match_help.sh ${PROJECT_VERSION}
          $<TARGET_FILE:odomice> ${PROJECT_BINARY_DIR}/packaging/man ${PROJECT_SOURCE_DIR}/docs/cli.md ${man_gui})
set_tests_properties(tst_packaging_man PROPERTIES LABELS packaging TIMEOUT 30)
