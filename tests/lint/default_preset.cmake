# SPDX-License-Identifier: MIT
# CMakePresets.json's `default` configure preset is what scripts/build.sh
# configures (docs/development.md#build): the same build directory,
# generator, build type and flags, so `cmake --preset default` and the
# README's commands build the same thing.
#
#   cmake -DROOT=<source dir> -P default_preset.cmake
file(READ "${ROOT}/CMakePresets.json" presets)
file(READ "${ROOT}/scripts/build.sh" build_sh)
string(JSON count LENGTH "${presets}" configurePresets)
math(EXPR last "${count} - 1")
set(found OFF)
foreach(i RANGE ${last})
  string(JSON name GET "${presets}" configurePresets ${i} name)
  if(name STREQUAL "default")
    set(found ON)
    string(JSON dir GET "${presets}" configurePresets ${i} binaryDir)
    string(JSON generator GET "${presets}" configurePresets ${i} generator)
    string(JSON type GET "${presets}" configurePresets ${i} cacheVariables CMAKE_BUILD_TYPE)
    string(JSON cxx GET "${presets}" configurePresets ${i} cacheVariables CMAKE_CXX_FLAGS_RELWITHDEBINFO)
    string(JSON c GET "${presets}" configurePresets ${i} cacheVariables CMAKE_C_FLAGS_RELWITHDEBINFO)
  endif()
endforeach()
if(NOT found)
  message(FATAL_ERROR "CMakePresets.json: no configure preset named \"default\"")
endif()
set(bad "")
foreach(want "-B build " "-G ${generator} " "-DCMAKE_BUILD_TYPE=${type} "
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=\"${cxx}\"" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=\"${c}\"")
  string(FIND "${build_sh}" "${want}" at)
  if(at EQUAL -1)
    string(APPEND bad "\n  scripts/build.sh has no '${want}' (the default preset's)")
  endif()
endforeach()
if(NOT dir STREQUAL "\${sourceDir}/build")
  string(APPEND bad "\n  the default preset builds into '${dir}', scripts/build.sh into build/")
endif()
if(bad)
  message(FATAL_ERROR "CMakePresets.json's default preset differs from scripts/build.sh:${bad}")
endif()
message(STATUS "default preset = scripts/build.sh (${generator}, ${type}, ${cxx})")
