# SPDX-License-Identifier: MIT
# Every link of the documentation resolves, and so does every reference from
# the code to a documentation section (docs/design.md#testing):
#  - in README.md, CHANGELOG.md, SECURITY.md and docs/**/*.md, every relative
#    Markdown link `[text](path)` / `![alt](path)` / `[label]: path` names an
#    existing file or folder, and its `#anchor` (also a bare `(#anchor)` into
#    the same page) is a heading of the target Markdown file;
#  - in the code (core/, app/, ui/, remote/, examples/, tests/, scripts/,
#    packaging/, CMake files), every `docs/<page>.md` or `docs/<page>.md#anchor`
#    names an existing file and a heading in it, and nothing cites the
#    external DESIGN notes of the project's start (the fixture of the
#    negative test, fixtures/doc_links/, and its driver are not searched).
# Anchors follow GitHub's rules: the heading's text, lower case, Markdown
# markup and punctuation dropped, each space a '-', a repeated heading gets
# -1, -2, ... Fenced code blocks and `inline code` are not links.
#
#   cmake -DROOT=<source dir> -P doc_links.cmake
# Fails naming FILE:LINE and the broken reference.
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "pass -DROOT=<source dir>")
endif()

# Placeholders for the characters CMake lists treat specially.
string(ASCII 1 kSemi)
string(ASCII 2 kOpen)
string(ASCII 3 kClose)

# Reads `path` into `out_var` as a list of lines (;, [ and ] escaped).
function(read_lines path out_var)
  file(READ "${path}" text)
  string(REPLACE ";" "${kSemi}" text "${text}")
  string(REPLACE "[" "${kOpen}" text "${text}")
  string(REPLACE "]" "${kClose}" text "${text}")
  string(REPLACE "\r" "" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

function(unescape var)
  set(s "${${var}}")
  string(REPLACE "${kSemi}" ";" s "${s}")
  string(REPLACE "${kOpen}" "[" s "${s}")
  string(REPLACE "${kClose}" "]" s "${s}")
  set(${var} "${s}" PARENT_SCOPE)
endfunction()

# GitHub's anchor of a heading's text.
function(github_anchor text out_var)
  set(s "${text}")
  # [text](url) -> text; <tags> dropped.
  string(REGEX REPLACE "${kOpen}([^${kClose}]*)${kClose}\\([^)]*\\)" "\\1" s "${s}")
  string(REGEX REPLACE "<[^>]*>" "" s "${s}")
  string(STRIP "${s}" s)
  string(TOLOWER "${s}" s)
  string(REPLACE "${kSemi}" "" s "${s}")
  string(REPLACE "${kOpen}" "" s "${s}")
  string(REPLACE "${kClose}" "" s "${s}")
  # ASCII punctuation but '-' and '_' (word characters stay, as on GitHub).
  string(REGEX REPLACE "[!\"#$%&'()*+,./:<=>?@\\\\^`{|}~]" "" s "${s}")
  # Common non-ASCII punctuation and symbols.
  foreach(p "—" "–" "→" "←" "’" "‘" "“" "”" "…" "§" "·" "×" "≤" "≥" "±" "°")
    string(REPLACE "${p}" "" s "${s}")
  endforeach()
  string(REPLACE " " "-" s "${s}")
  set(${out_var} "${s}" PARENT_SCOPE)
endfunction()

# The anchors of a Markdown file, cached per file in the global property
# ANCHORS_<hash>.
function(anchors_of path out_var)
  string(MD5 key "${path}")
  get_property(known GLOBAL PROPERTY "ANCHORS_${key}" SET)
  if(known)
    get_property(list GLOBAL PROPERTY "ANCHORS_${key}")
    set(${out_var} "${list}" PARENT_SCOPE)
    return()
  endif()
  read_lines("${path}" lines)
  set(list "")
  set(fence "")
  foreach(line IN LISTS lines)
    if(fence)
      if(line MATCHES "^[ ]*(```+|~~~+)")
        set(fence "")
      endif()
      continue()
    endif()
    if(line MATCHES "^[ ]*(```+|~~~+)")
      set(fence 1)
      continue()
    endif()
    if(line MATCHES "^[ ]*#+[ \t]+(.*)$")
      set(text "${CMAKE_MATCH_1}")
      string(REGEX REPLACE "[ \t]+#+[ \t]*$" "" text "${text}")  # closing hashes
      github_anchor("${text}" a)
      # A repeated heading gets -1, -2, ...
      set(candidate "${a}")
      set(n 0)
      while("${candidate}" IN_LIST list)
        math(EXPR n "${n} + 1")
        set(candidate "${a}-${n}")
      endwhile()
      list(APPEND list "${candidate}")
    endif()
    # Explicit anchors: <a id="x"> / <a name="x">.
    set(rest "${line}")
    while(rest MATCHES "<a[ ]+(id|name)=\"([^\"]+)\"(.*)$")
      list(APPEND list "${CMAKE_MATCH_2}")
      set(rest "${CMAKE_MATCH_3}")
    endwhile()
  endforeach()
  set_property(GLOBAL PROPERTY "ANCHORS_${key}" "${list}")
  set(${out_var} "${list}" PARENT_SCOPE)
endfunction()

set(broken "")
set(checked 0)

# Checks one reference `target` (path[#anchor]) found in `where` (FILE:LINE),
# the path relative to `base_dir`.
function(check_reference where base_dir target)
  math(EXPR c "${checked} + 1")
  set(checked ${c} PARENT_SCOPE)
  set(path "${target}")
  set(anchor "")
  if(target MATCHES "^([^#]*)#(.*)$")
    set(path "${CMAKE_MATCH_1}")
    set(anchor "${CMAKE_MATCH_2}")
  endif()
  string(REGEX REPLACE "\\?.*$" "" path "${path}")  # ?query
  if(path STREQUAL "")
    set(file "${current_file}")  # (#anchor): the page itself
  elseif(IS_ABSOLUTE "${path}")
    set(file "${ROOT}${path}")
  else()
    get_filename_component(file "${base_dir}/${path}" ABSOLUTE)
  endif()
  if(NOT EXISTS "${file}")
    set(broken "${broken}\n  ${where}: ${target}: no such file" PARENT_SCOPE)
    return()
  endif()
  if(anchor STREQUAL "")
    return()
  endif()
  if(IS_DIRECTORY "${file}" OR NOT file MATCHES "\\.md$")
    set(broken "${broken}\n  ${where}: ${target}: an anchor into a file that is not Markdown" PARENT_SCOPE)
    return()
  endif()
  anchors_of("${file}" anchors)
  if(NOT "${anchor}" IN_LIST anchors)
    file(RELATIVE_PATH rel "${ROOT}" "${file}")
    set(broken "${broken}\n  ${where}: ${target}: no heading '#${anchor}' in ${rel}" PARENT_SCOPE)
  endif()
endfunction()

# --- Markdown pages ---------------------------------------------------------
file(GLOB_RECURSE pages RELATIVE "${ROOT}" "${ROOT}/docs/*.md")
foreach(top README.md CHANGELOG.md SECURITY.md)
  if(EXISTS "${ROOT}/${top}")
    list(APPEND pages "${top}")
  endif()
endforeach()
list(SORT pages)
foreach(page IN LISTS pages)
  set(current_file "${ROOT}/${page}")
  get_filename_component(base "${current_file}" DIRECTORY)
  read_lines("${current_file}" lines)
  set(n 0)
  set(fence "")
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(fence)
      if(line MATCHES "^[ ]*(```+|~~~+)")
        set(fence "")
      endif()
      continue()
    endif()
    if(line MATCHES "^[ ]*(```+|~~~+)")
      set(fence 1)
      continue()
    endif()
    string(REGEX REPLACE "`[^`]*`" "" line "${line}")  # inline code
    set(targets "")
    # Reference definitions: [label]: target
    if(line MATCHES "^[ ]*${kOpen}[^${kClose}]+${kClose}:[ ]+<?([^ >]+)")
      list(APPEND targets "${CMAKE_MATCH_1}")
    endif()
    # Inline links and images: ](target) or ](target "title")
    set(rest "${line}")
    while(rest MATCHES "${kClose}\\([ ]*<?([^) >]*)>?[^)]*\\)(.*)$")
      list(APPEND targets "${CMAKE_MATCH_1}")
      set(rest "${CMAKE_MATCH_2}")
    endwhile()
    foreach(t IN LISTS targets)
      unescape(t)
      if(t STREQUAL "" OR t MATCHES "^[A-Za-z][A-Za-z0-9+.-]*:")  # http:, mailto:, ...
        continue()
      endif()
      check_reference("${page}:${n}" "${base}" "${t}")
    endforeach()
  endforeach()
endforeach()

# --- References from the code -----------------------------------------------
set(code_globs "")
foreach(dir core app ui remote examples tests scripts packaging)
  foreach(ext cpp hpp h c in cmake txt sh py js mjs json xml yml yaml)
    list(APPEND code_globs "${ROOT}/${dir}/*.${ext}")
  endforeach()
endforeach()
file(GLOB_RECURSE code_files RELATIVE "${ROOT}" ${code_globs})
list(APPEND code_files CMakeLists.txt CMakePresets.json)
list(SORT code_files)
foreach(f IN LISTS code_files)
  if(f MATCHES "(^|/)node_modules/" OR f MATCHES "^tests/lint/(fixtures/|doc_links_fixture\\.cmake$)" OR NOT EXISTS "${ROOT}/${f}")
    continue()
  endif()
  file(READ "${ROOT}/${f}" text)
  if(NOT text MATCHES "docs/[A-Za-z0-9_./-]+\\.md" AND NOT text MATCHES "DESIGN\\.md")
    continue()
  endif()
  set(current_file "${ROOT}/${f}")
  read_lines("${ROOT}/${f}" lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "DESIGN\\.md")
      # The external design notes are not in the repository.
      string(APPEND broken "\n  ${f}:${n}: DESIGN" ".md: not in the repository, "
                           "name the docs/design.md#<section> instead")
    endif()
    if(NOT line MATCHES "docs/")
      continue()
    endif()
    unescape(line)
    # docs/<page>.md[#anchor], not inside a longer path or a URL.
    set(rest " ${line}")
    while(rest MATCHES "[^A-Za-z0-9_./-](docs/[A-Za-z0-9_./-]*[A-Za-z0-9_-]\\.md)(#[A-Za-z0-9_-]*)?(.*)$")
      set(ref "${CMAKE_MATCH_1}${CMAKE_MATCH_2}")
      set(rest "${CMAKE_MATCH_3}")
      string(REGEX REPLACE "#$" "" ref "${ref}")
      check_reference("${f}:${n}" "${ROOT}" "${ref}")
    endwhile()
  endforeach()
endforeach()

if(broken)
  message(FATAL_ERROR "broken documentation links and references "
                      "(a file that does not exist, or '#anchor' not a heading of it):${broken}")
endif()
message(STATUS "documentation links: ${checked} links and references resolve")
