# SPDX-License-Identifier: MIT
# Exactly one place outside the estimator's own files builds an Estimator:
# odomice::Tracker (core/include/odomice/tracker.hpp). Every program drives
# the estimator through it, so a timing or health rule lands in one place
# (docs/design.md#one-tracking-run). Tests may build their reference
# estimators; they are not searched.
#
#   cmake -DROOT=<source dir> -P one_estimator_owner.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "pass -DROOT=<source dir>")
endif()
file(GLOB_RECURSE files RELATIVE "${ROOT}"
  "${ROOT}/core/*.cpp" "${ROOT}/core/*.hpp" "${ROOT}/core/*.h"
  "${ROOT}/app/*.cpp" "${ROOT}/app/*.hpp"
  "${ROOT}/ui/*.cpp" "${ROOT}/ui/*.hpp"
  "${ROOT}/remote/*.cpp" "${ROOT}/remote/*.hpp"
  "${ROOT}/examples/*.cpp" "${ROOT}/examples/*.hpp" "${ROOT}/examples/*.c")
set(allowed
  core/include/odomice/estimator.hpp
  core/include/odomice/tracker.hpp
  core/src/runtime/tracker.cpp)
# A declaration `Estimator name(...)`, `Estimator name;`, a temporary
# `Estimator(...)` / `Estimator{...}`, or make_unique<Estimator>.
set(construction "(^|[^A-Za-z_:<])Estimator([ ]*[({]|[ ]+[A-Za-z_][A-Za-z_0-9]*[ ]*[({;=])|make_(unique|shared)<Estimator>")
set(found "")
foreach(f IN LISTS files)
  if(f IN_LIST allowed OR f MATCHES "^core/src/estimator/")
    continue()
  endif()
  file(STRINGS "${ROOT}/${f}" lines REGEX "Estimator")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*//")
      continue()
    endif()
    if(line MATCHES "${construction}")
      string(STRIP "${line}" line)
      string(APPEND found "\n  ${f}: ${line}")
    endif()
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "an Estimator is built outside odomice::Tracker "
                      "(use a Tracker and a StepSink, odomice/tracker.hpp):${found}")
endif()
message(STATUS "one Estimator owner: only odomice::Tracker builds one")
