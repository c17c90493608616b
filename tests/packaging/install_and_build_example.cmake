# SPDX-License-Identifier: MIT
# The installed CMake package, end to end (cmake -P; tests/packaging/packaging.cmake):
#  1. `cmake --install` the build into a DESTDIR staging prefix, as the .deb would;
#  2. the installed odomice*.cmake files: a version file, no build or source paths;
#  3. configure + build examples/robot-runtime against it (CMAKE_PREFIX_PATH);
#  4. run it on the simulator for ~1.5 s (SIGINT, as Ctrl-C) and check its pose rows.
# Inputs: -DBUILD_DIR -DSOURCE_DIR -DWORK_DIR -DGENERATOR -DLIBDIR [-DLAUNCHER]
cmake_minimum_required(VERSION 3.20)
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR LIBDIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
set(stage ${WORK_DIR}/stage)
set(prefix ${stage}/usr)

# 1. Install, staged.
set(ENV{DESTDIR} ${stage})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix /usr
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
unset(ENV{DESTDIR})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()

# 2. The package files.
file(GLOB_RECURSE cmake_files ${prefix}/*/cmake/odomice/*.cmake)
set(names "")
foreach(f IN LISTS cmake_files)
  get_filename_component(n ${f} NAME)
  list(APPEND names ${n})
  file(READ ${f} text)
  foreach(bad ${BUILD_DIR} ${SOURCE_DIR} ${stage})
    string(FIND "${text}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} holds the absolute path ${bad}: the package is not relocatable")
    endif()
  endforeach()
endforeach()
foreach(needed odomiceConfig.cmake odomiceConfigVersion.cmake odomiceTargets.cmake)
  if(NOT needed IN_LIST names)
    message(FATAL_ERROR "installed CMake package lacks ${needed} (has: ${names})")
  endif()
endforeach()
foreach(f include/odomice/odometer.hpp lib/udev/rules.d/70-odomice.rules bin/odomice)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: /usr/${f}")
  endif()
endforeach()

# 3. The example, against the staged prefix only.
set(example_args -S ${SOURCE_DIR}/examples/robot-runtime -B ${WORK_DIR}/example -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(LAUNCHER)
  list(APPEND example_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${example_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example failed:\n${out}\n${err}")
endif()
file(READ ${WORK_DIR}/example/CMakeCache.txt cache)
string(REGEX MATCH "odomice_DIR:PATH=[^\n]*" found_dir "${cache}")
if(NOT found_dir STREQUAL "odomice_DIR:PATH=${prefix}/${LIBDIR}/cmake/odomice")
  message(FATAL_ERROR "the example found another odomice: ${found_dir}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/example RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the example failed:\n${out}\n${err}")
endif()

# 4. Run it: 1.5 s at 50 Hz is 75 rows; a loaded machine may start late, so
# 25 rows (one third) are enough to show the loop, and the simulated robot
# (arcs at 0.2 m/s after 0.2 s of idle) must have moved more than 1 cm.
execute_process(COMMAND timeout --preserve-status -s INT 1.5 ${WORK_DIR}/example/robot-runtime
                        ${SOURCE_DIR}/resources/mice/three-ideal-125hz.json --simulate
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "robot-runtime exited ${rc} (0 expected after SIGINT):\n${err}")
endif()
string(REGEX MATCHALL "[0-9.]+,-?[0-9.]+,-?[0-9.]+,-?[0-9.]+,[0-9]+/3\n" rows "${out}")
list(LENGTH rows n)
if(n LESS 25)
  message(FATAL_ERROR "robot-runtime printed ${n} pose rows in 1.5 s (>= 25 expected):\n${out}")
endif()
list(GET rows -1 last)
string(REPLACE "," ";" last "${last}")
list(GET last 1 x)
list(GET last 2 y)
if(x LESS 0.01 AND x GREATER -0.01 AND y LESS 0.01 AND y GREATER -0.01)
  message(FATAL_ERROR "the simulated robot did not move: last row ${last}")
endif()
message(STATUS "robot-runtime: ${n} pose rows, last x=${x} y=${y}")
