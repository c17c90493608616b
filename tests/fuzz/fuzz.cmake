# SPDX-License-Identifier: MIT
# libFuzzer targets (ODOMICE_BUILD_FUZZERS=ON, clang only; `cmake --preset
# fuzz`). One binary per parser; the work is in fuzz_harness.cpp, which the
# unit test tst_fuzz_regressions also links to replay the reproducers in
# fuzz/regressions/. Short runs of each target are tests with label `fuzz`
# (not part of the default CI: run them with `ctest -L fuzz` or
# scripts/fuzz.sh). The remote-stream (Foxglove) message parser's target is
# at the end.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ODOMICE_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
# Coverage feedback must reach the code under test, not only the entry points.
target_compile_options(odomice_core PRIVATE -fsanitize=fuzzer-no-link)

set(ODOMICE_FUZZ_SECONDS 20 CACHE STRING "Seconds per target in the `fuzz` CTest label")
set(ODOMICE_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
foreach(target fuzz_libinput_record fuzz_evemu fuzz_calibration fuzz_raw_frames)
  add_executable(${target} ${ODOMICE_FUZZ_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE odomice_fuzz_harness odomice_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # New inputs go to a scratch corpus in the build tree; the committed seed
  # corpus is only read.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${target})
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            $<TARGET_FILE:${target}> -max_total_time=${ODOMICE_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 ${work} ${ODOMICE_FUZZ_DIR}/corpus/${target} ${ODOMICE_FUZZ_DIR}/regressions/${target})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 600
    FIXTURES_REQUIRED fuzz_corpus_dirs)
endforeach()
add_test(NAME fuzz_corpus_dirs COMMAND ${CMAKE_COMMAND} -E make_directory
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/fuzz_libinput_record
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/fuzz_evemu
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/fuzz_calibration
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/fuzz_raw_frames)
set_tests_properties(fuzz_corpus_dirs PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_corpus_dirs)

# The remote stream's client-message parser (odomice_remote, H3): its own
# block because it links odomice_remote, not the shared harness; its corpus
# folder is corpus/fuzz_remote_message, its reproducers regressions/fuzz_remote_message
# (replayed by tst_remote_messages).
target_compile_options(odomice_remote PRIVATE -fsanitize=fuzzer-no-link)
add_executable(fuzz_remote_message ${ODOMICE_FUZZ_DIR}/fuzz_remote_message.cpp)
target_link_libraries(fuzz_remote_message PRIVATE odomice::remote odomice_warnings)
target_include_directories(fuzz_remote_message PRIVATE ${ODOMICE_FUZZ_DIR}/../remote)
target_compile_options(fuzz_remote_message PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_remote_message PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_remote_message
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
          $<TARGET_FILE:fuzz_remote_message> -max_total_time=${ODOMICE_FUZZ_SECONDS} -timeout=10
          -rss_limit_mb=2048 -max_len=70000 -print_final_stats=1
          ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/fuzz_remote_message
          ${ODOMICE_FUZZ_DIR}/corpus/fuzz_remote_message ${ODOMICE_FUZZ_DIR}/regressions/fuzz_remote_message)
set_tests_properties(fuzz_remote_message PROPERTIES LABELS fuzz TIMEOUT 600
  FIXTURES_REQUIRED fuzz_remote_corpus_dir)
add_test(NAME fuzz_remote_corpus_dir COMMAND ${CMAKE_COMMAND} -E make_directory
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/fuzz_remote_message)
set_tests_properties(fuzz_remote_corpus_dir PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_remote_corpus_dir)
