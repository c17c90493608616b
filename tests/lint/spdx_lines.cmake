# SPDX-License-Identifier: MIT
# Every source file names its licence on its first line (the line after a
# shebang): `SPDX-License-Identifier: GPL-3.0-or-later` in ui/, app/gui/ and
# tests/gui/, which link QCustomPlot (GPL-3.0); MIT everywhere else (the
# core library, the CLI, the remote server, examples, the other tests,
# scripts, CMake files). `//` comments in C, C++ and JavaScript, `#` in
# CMake, shell and Python.
#
# The files are the tracked ones (git ls-files) in a git checkout, all of
# them otherwise: C/C++ sources and headers, *.cpp.in, *.cmake(.in),
# CMakeLists.txt, *.sh, *.py, *.js under core/ app/ remote/ examples/ tests/
# scripts/ ui/ packaging/, and the top-level CMakeLists.txt; not test data,
# node_modules or the link check's fixture.
#
#   cmake -DROOT=<source dir> -P spdx_lines.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "pass -DROOT=<source dir>")
endif()

set(files "")
find_program(GIT git)
if(GIT AND EXISTS "${ROOT}/.git")
  execute_process(COMMAND "${GIT}" -C "${ROOT}" ls-files
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET)
  if(rc EQUAL 0)
    string(REPLACE "\n" ";" files "${out}")
  endif()
endif()
if(NOT files)
  set(globs "")
  foreach(dir core app remote examples tests scripts ui packaging)
    foreach(ext cpp hpp h c cpp.in cmake cmake.in txt sh py js)
      list(APPEND globs "${ROOT}/${dir}/*.${ext}")
    endforeach()
  endforeach()
  file(GLOB_RECURSE files RELATIVE "${ROOT}" ${globs})
  list(APPEND files CMakeLists.txt)
endif()

set(slash_re "\\.(cpp|hpp|h|c|js|cpp\\.in)$")
set(hash_re "(\\.(cmake|sh|py|cmake\\.in)|(^|/)CMakeLists\\.txt)$")
set(bad "")
set(checked 0)
foreach(f IN LISTS files)
  if(NOT f STREQUAL "CMakeLists.txt")
    if(NOT f MATCHES "^(core|app|remote|examples|tests|scripts|ui|packaging)/"
       OR f MATCHES "(^|/)node_modules/" OR f MATCHES "^tests/data/" OR f MATCHES "^tests/lint/fixtures/")
      continue()
    endif()
  endif()
  if(f MATCHES "${slash_re}")
    set(comment "//")
  elseif(f MATCHES "${hash_re}")
    set(comment "#")
  else()
    continue()
  endif()
  if(NOT EXISTS "${ROOT}/${f}")
    continue()  # deleted in the working tree
  endif()
  if(f MATCHES "^(ui|app/gui|tests/gui)/")
    set(licence "GPL-3.0-or-later")
  else()
    set(licence "MIT")
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS "${ROOT}/${f}" head LIMIT_COUNT 2 ENCODING UTF-8)
  list(LENGTH head n)
  set(first "")
  if(n GREATER 0)
    list(GET head 0 first)
  endif()
  if(first MATCHES "^#!" AND n GREATER 1)
    list(GET head 1 first)
    set(where "${f}:2")
  else()
    set(where "${f}:1")
  endif()
  set(want "${comment} SPDX-License-Identifier: ${licence}")
  if(NOT first STREQUAL want)
    string(APPEND bad "\n  ${where}: want '${want}', found '${first}'")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "source files without their SPDX licence line (first line, or after a "
                      "shebang; GPL-3.0-or-later in ui/, app/gui/, tests/gui/, MIT elsewhere):${bad}")
endif()
message(STATUS "SPDX lines: ${checked} source files name the right licence")
