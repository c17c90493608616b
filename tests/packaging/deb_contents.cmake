# SPDX-License-Identifier: MIT
# The .deb, built from a staged install (cmake -P; tests/packaging/packaging.cmake):
#  1. `cmake --install` the build into WORK_DIR/stage, as CPack's own install
#     step would (CPack's would first build every target, tests included);
#  2. cpack -G DEB with that tree as its input and the build's CPackConfig
#     otherwise unchanged (control fields, shlibdeps, maintainer scripts);
#  3. check the package: its version is the project version, the DEP-5
#     copyright file names both licences, the metainfo's project_license
#     and newest release, the bash completion and the gzipped man pages.
# Inputs: -DBUILD_DIR -DWORK_DIR -DVERSION
cmake_minimum_required(VERSION 3.20)
foreach(v BUILD_DIR WORK_DIR VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(stage ${WORK_DIR}/stage)

# 1. Install, staged.
set(ENV{DESTDIR} ${stage})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix /usr)
unset(ENV{DESTDIR})

# 2. Package the staged tree: the build's CPack configuration, its CMake
# install step replaced by the staged directory (laid out from the package
# root: ./usr/...).
file(WRITE ${WORK_DIR}/CPackStaged.cmake
  "include(\"${BUILD_DIR}/CPackConfig.cmake\")\n"
  "set(CPACK_INSTALL_CMAKE_PROJECTS \"\")\n"
  "set(CPACK_INSTALLED_DIRECTORIES \"${stage};.\")\n")
run(${CMAKE_CPACK_COMMAND} -G DEB --config ${WORK_DIR}/CPackStaged.cmake -B ${WORK_DIR}/deb)
file(GLOB debs ${WORK_DIR}/deb/odomice_*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "cpack wrote ${n} packages (${debs}), 1 expected")
endif()

# 3. The package.
run(dpkg-deb -f ${debs} Version)
string(STRIP "${out}" deb_version)
if(NOT deb_version STREQUAL VERSION)
  message(FATAL_ERROR "the .deb's Version is '${deb_version}', the project's ${VERSION}")
endif()
set(root ${WORK_DIR}/root)
run(dpkg-deb -x ${debs} ${root})

set(copyright ${root}/usr/share/doc/odomice/copyright)
if(NOT EXISTS ${copyright})
  message(FATAL_ERROR "the .deb lacks /usr/share/doc/odomice/copyright")
endif()
file(READ ${copyright} text)
foreach(needed
    "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"
    "\nFiles: *\nCopyright: 2026 The odomice authors\nLicense: MIT\n"
    "\nFiles: ui/* app/gui/* tests/gui/*\nCopyright: 2026 The odomice authors\nLicense: GPL-3.0-or-later\n"
    "\nLicense: MIT\n Permission is hereby granted"
    "\nLicense: GPL-3.0-or-later\n This program is free software"
    "/usr/share/common-licenses/GPL-3")
  string(FIND "${text}" "${needed}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the .deb's copyright file lacks '${needed}':\n${text}")
  endif()
endforeach()

set(metainfo ${root}/usr/share/metainfo/io.github.odomice.odomice.metainfo.xml)
if(EXISTS ${metainfo})  # with the GUI
  file(READ ${metainfo} text)
  string(REGEX MATCH "<project_license>[^<]*</project_license>" license "${text}")
  if(NOT license STREQUAL "<project_license>MIT AND GPL-3.0-or-later</project_license>")
    message(FATAL_ERROR "the metainfo's licence is '${license}'")
  endif()
  # Its newest release (listed first) is the project version.
  string(REGEX MATCH "<release version=\"([^\"]*)\"" release "${text}")
  if(NOT CMAKE_MATCH_1 STREQUAL VERSION)
    message(FATAL_ERROR "the metainfo's newest release is '${CMAKE_MATCH_1}', the project's ${VERSION}")
  endif()
endif()

set(files usr/share/bash-completion/completions/odomice usr/share/man/man1/odomice.1.gz)
if(EXISTS ${root}/usr/bin/odomice-gui)
  list(APPEND files usr/share/man/man1/odomice-gui.1.gz)
endif()
foreach(f IN LISTS files)
  if(NOT EXISTS ${root}/${f})
    message(FATAL_ERROR "the .deb lacks /${f}")
  endif()
  if(f MATCHES "[.]gz$")
    run(gzip -t ${root}/${f})
  endif()
endforeach()
set(checked "${files}")
message(STATUS "${debs}: version ${deb_version}, copyright, metainfo, ${checked}")
