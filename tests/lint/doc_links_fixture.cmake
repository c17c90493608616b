# SPDX-License-Identifier: MIT
# The link check finds what it must: run doc_links.cmake on a fixture
# (fixtures/doc_links/) with five broken references (one a DESIGN.md
# citation) among good links, fenced and inline code and URLs, and expect
# exactly those five, each named with its file and line.
#
#   cmake -DCHECKER=<doc_links.cmake> -DFIXTURE=<fixtures/doc_links> -P doc_links_fixture.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT CHECKER OR NOT FIXTURE)
  message(FATAL_ERROR "pass -DCHECKER=<doc_links.cmake> -DFIXTURE=<fixture dir>")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -DROOT=${FIXTURE} -P "${CHECKER}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the link check passed a fixture with broken links:\n${all}")
endif()
set(expected
  "README.md:6: docs/missing.md: no such file"
  "README.md:7: docs/page.md#no-such-heading: no heading '#no-such-heading' in docs/page.md"
  "docs/page.md:9: #not-here: no heading '#not-here' in docs/page.md"
  "core/refs.cpp:3: docs/page.md#gone: no heading '#gone' in docs/page.md"
  "core/refs.cpp:4: DESIGN.md: not in the repository, name the docs/design.md#<section> instead")
foreach(e IN LISTS expected)
  string(FIND "${all}" "${e}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the link check did not report\n  ${e}\nIt said:\n${all}")
  endif()
endforeach()
string(REGEX MATCHALL "\n  [^\n]+: [^\n]+" reported "${all}")
list(LENGTH reported n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "expected 5 broken references, the link check reported ${n}:\n${all}")
endif()
message(STATUS "the link check reports the fixture's 5 broken references, nothing else")
