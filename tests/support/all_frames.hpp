// SPDX-License-Identifier: MIT
// all_frames.hpp — a finite source read to its end into memory: a recording
// file, or a simulated drive with its true path, for the tests that check
// every frame or sum them (tests/support is on every Qt test's include path).
#pragma once

#include <QtGlobal>

#include <memory>
#include <string>
#include <vector>

#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"
#include "odomice/source.hpp"

namespace odomice::test {

struct AllFrames {
  std::vector<DeviceInfo> devices;
  std::vector<Frame> frames;
  std::vector<TimedPose> truth;  // the simulator's true path; empty for a recording
  std::string error;             // the first open or read error, "" when read to the end
  bool at_end = false;           // the source's at_end() after its last read
};

// SOURCE's devices, then its frames up to the end or the first error (the
// frames before that error are kept: a cut recording's tests count them).
inline AllFrames read_all_frames(Source& source) {
  AllFrames r;
  r.devices = source.devices();
  const Status st = for_each_frame(source, [&](const Frame& f) { r.frames.push_back(f); });
  if (!st) r.error = st.error().message;
  r.at_end = source.at_end();
  r.truth = source.truth();
  return r;
}

// Every frame of the recording at PATH; `error` says why it could not be
// opened or read on.
inline AllFrames read_recording(const std::string& path) {
  auto src = open_recording(path);
  if (!src) {
    AllFrames r;
    r.error = src.error().message;
    return r;
  }
  return read_all_frames(**src);
}

// The whole simulated drive. The simulator only fails on a broken test
// setup (options it refuses), so that stops the test program.
inline AllFrames simulate_all(const SimulatedRobot& robot, const SimulationOptions& options) {
  const std::unique_ptr<Source> source = make_simulator(robot, options);
  AllFrames r = read_all_frames(*source);
  if (!r.error.empty()) qFatal("simulator: %s", r.error.c_str());
  return r;
}

// A robot of resources/mice/ (e.g. "five-general.json"); a file that does
// not load is a broken test setup and stops the test program.
inline SimulatedRobot load_mice_resource(const char* name) {
  auto robot = load_simulated_robot(std::string(ODOMICE_RESOURCES_DIR "/mice/") + name);
  if (!robot) qFatal("%s", robot.error().message.c_str());
  return std::move(robot).value();
}

}  // namespace odomice::test
