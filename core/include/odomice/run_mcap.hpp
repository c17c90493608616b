// SPDX-License-Identifier: MIT
// odomice/run_mcap.hpp — a tracked run as an MCAP file (Foxglove, Lichtblick,
// AdvantageScope open it). CSV (pose_csv.hpp) stays the simple export.
//
// JSON-encoded messages with JSON Schemas (schemaEncoding "jsonschema"), the
// same messages and schemas as the remote stream of `odomice serve`:
//   /odomice/pose          foxglove.PoseInFrame    one per estimator step
//   /tf                    foxglove.FrameTransform world → robot, one per step
//   /odomice/mice/<i>/pose foxglove.PoseInFrame    calibrated mouse i's sensor in
//                                                  the world, along its nose; one per step
//   /odomice/health        odomice.MouseHealth     status and its reason, residual, outlier
//                                                  flag, sensor speed and limit of every
//                                                  mouse, and the coasted flag; one per step
//                                                  (the live stream thins it to 10 Hz; a
//                                                  file keeps all)
//   /odomice/frames        odomice.RawFrames       the source's frames in batches of
//                                                  frames_batch_s of stream time
// Log and publish times are the steps' / frames' stream clock in ns (a
// recording's file time, CLOCK_MONOTONIC when live); negative times clamp to 0.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/estimator.hpp"
#include "odomice/frame.hpp"
#include "odomice/mcap_writer.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/source.hpp"
#include "odomice/tracker.hpp"

namespace odomice {

struct RunMcapOptions {
  double frames_batch_s = 0.010;  // one RawFrames message per this much stream time
  bool raw_frames = true;         // write /odomice/frames
  bool mouse_tracks = true;       // write /odomice/mice/<i>/pose
  McapWriterOptions mcap;
};

// How many messages went to each kind of channel.
struct RunMcapCounts {
  std::uint64_t steps = 0;           // = messages on /odomice/pose, /tf, /odomice/health
  std::uint64_t mouse_poses = 0;     // all /odomice/mice/<i>/pose messages together
  std::uint64_t frame_batches = 0;   // messages on /odomice/frames
  std::uint64_t frames = 0;          // frames inside them
};

// A StepSink: add it to a Tracker and it gets every frame and step.
class RunMcapExporter final : public StepSink {
 public:
  // `devices` are the source's (RawFrames' device list; a live source may
  // append: call set_devices()), `mice` the calibration (their max_speed_mps
  // is the limit the health messages name: with_speed_limits() of
  // odomice/speed_limit.hpp when the estimator overrides it), `device_to_mouse`
  // from match_devices() (dropped markers are counted per mouse through it).
  static Result<RunMcapExporter> create(const std::string& path, std::vector<DeviceInfo> devices,
                                        std::vector<MouseModel> mice,
                                        std::vector<int> device_to_mouse,
                                        RunMcapOptions options = {});
  // Same, onto an already made writer (tests write to memory).
  RunMcapExporter(McapWriter writer, std::vector<DeviceInfo> devices, std::vector<MouseModel> mice,
                  std::vector<int> device_to_mouse, RunMcapOptions options = {});

  RunMcapExporter(RunMcapExporter&&) noexcept;
  RunMcapExporter& operator=(RunMcapExporter&&) noexcept;
  ~RunMcapExporter();

  void set_devices(std::vector<DeviceInfo> devices, std::vector<int> device_to_mouse);
  void add_frame(const Frame& frame);  // every frame of the source, in stream order
  void add_step(const Step& step);     // every step the estimator emitted
  void on_frame(const Frame& frame) override { add_frame(frame); }
  void on_step(const Step& step) override { add_step(step); }
  // Writes the last frame batch, the MCAP summary; renames a file into place.
  Status finish();

  const RunMcapCounts& counts() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Tracks `source` to its end (or to the first step past `until_s` when
// until_s >= 0) with a fresh Estimator and writes the run to `path`.
Status export_run_mcap(const std::string& path, Source& source, const std::vector<MouseModel>& mice,
                       const std::vector<int>& device_to_mouse, const EstimatorOptions& estimator,
                       RunMcapOptions options = {}, double until_s = -1.0);

}  // namespace odomice
