# SPDX-License-Identifier: MIT
# Sources of the recording area; owned by that area (target_sources on odomice_core).
target_sources(odomice_core PRIVATE
  src/recording/line_reader.cpp
  src/recording/frame_assembler.cpp
  src/recording/merged_source.cpp
  src/recording/libinput_reader.cpp
  src/recording/evemu_reader.cpp
  src/recording/open_recording.cpp
  src/recording/recording_writer.cpp)
