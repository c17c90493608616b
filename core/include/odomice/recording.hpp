// odomice/recording.hpp — reading and writing recordings of mouse events.
//
// Reads (streaming, constant memory in the recording's length):
//  - libinput-record YAML, version 1, as `libinput record` writes it: several
//    devices, comments, hid:/udev:/quirks:/libinput:/system: entries and
//    unknown keys ignored, `- evdev:` frames; SYN_DROPPED becomes a
//    FrameKind::dropped marker. A final frame cut off mid-way is dropped with
//    a warning (a recorder killed mid-write).
//  - evemu recordings: one `.evemu` file (format 1.3, description + events)
//    or an old-style `.events` file with its `.desc` beside it.
// Writes libinput-record YAML v1 (plus `phys:` under `evdev:`) that loads in
// `libinput replay` / `libinput analyze recording`; flushable while recording.
//
// Errors name the file and the line: "run.yaml:42: event value out of range".
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/source.hpp"

namespace odomice {

// Opens any supported recording, detecting the format from its contents and
// name. The returned Source reads lazily.
Result<std::unique_ptr<Source>> open_recording(const std::string& path);

class RecordingWriter {
 public:
  // Creates (truncates) `path` and writes the header for `devices`.
  static Result<std::unique_ptr<RecordingWriter>> create(const std::string& path,
                                                         const std::vector<DeviceInfo>& devices);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  Status write(const Frame& frame);
  Status flush();   // hands buffered data to the OS (fflush)
  Status close();   // flush + fsync + close; also done by the destructor

 private:
  RecordingWriter() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace odomice
