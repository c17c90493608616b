# SPDX-License-Identifier: MIT
# The newest release heading of CHANGELOG.md (`## X.Y.Z — date`) is the
# project's version (project(VERSION), which CPack gives the .deb), so a
# release cannot bump one and forget the other.
#
#   cmake -DROOT=<source dir> -DVERSION=<project version> -P changelog_version.cmake
file(STRINGS "${ROOT}/CHANGELOG.md" headings REGEX "^## [0-9]+\\.[0-9]+\\.[0-9]+")
if(NOT headings)
  message(FATAL_ERROR "CHANGELOG.md: no release heading '## X.Y.Z — date'")
endif()
list(GET headings 0 newest)
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" newest_version "${newest}")
if(NOT newest_version STREQUAL VERSION)
  message(FATAL_ERROR "CHANGELOG.md's newest release is ${newest_version}, the project's version "
                      "(CMakeLists.txt project(VERSION)) is ${VERSION}")
endif()
message(STATUS "CHANGELOG.md's newest release is the project's version ${VERSION}")
