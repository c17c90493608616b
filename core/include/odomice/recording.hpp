// SPDX-License-Identifier: MIT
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
//
// Multi-device layout (as libinput's own): each device has its own `events:`
// section. The reader pre-scans the headers once, then streams every
// section with its own cursor and merges them by timestamp (ties: lower
// device index first); memory is bounded by kMaxDevices buffers, never by
// the file's length. The writer streams device 0 straight into the file and
// spools devices 1.. to sidecar files `PATH.devN.part` (flushed with the main
// file) that close() appends. After a crash (SIGKILL, power loss) the main
// file lists fewer devices than its `ndevices`: open_recording() then reads
// devices 1.. from the spools beside it, with a warning, so nothing flushed
// is lost (`cat PATH PATH.dev1.part PATH.dev2.part ...` makes it one file). device_added / device_removed markers are written
// as comments `# odomice: device_removed at SEC.USEC` that libinput's tools
// ignore and our reader turns back into markers.
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/source.hpp"

namespace odomice {

// Bounds that keep a hostile or corrupt file from sizing any allocation.
inline constexpr std::size_t kRecordingMaxLineBytes = 64 * 1024;  // longer line: parse_error
inline constexpr std::size_t kRecordingMaxDevices = 64;           // more devices: parse_error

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
