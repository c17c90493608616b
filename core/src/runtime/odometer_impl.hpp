// SPDX-License-Identifier: MIT
// The state behind odomice::Odometer (odometer.hpp), shared by the worker
// (odometer.cpp) and the factories (open_odometer.cpp).
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "odomice/odometer.hpp"
#include "odomice/tracker.hpp"

namespace odomice {

struct Odometer::Impl final : StepSink {
  Impl(Calibration cal, std::unique_ptr<Source> src, std::vector<int> map, OdometerOptions opts, bool live_clock);

  void run();  // the worker thread's body: a TrackingRun of `tracker`
  // StepSink, called by the tracker with engine_mutex held.
  void on_frame(const Frame& frame) override;
  void on_step(const Step& step) override;
  void finish(Status status);

  const Calibration calibration;
  const std::unique_ptr<Source> source;
  const std::vector<int> device_to_mouse;
  const OdometerOptions options;
  const bool live;
  const std::vector<DeviceInfo> device_list;
  const std::string source_description;

  // The engine: touched by the worker under engine_mutex (and by reset_pose).
  mutable std::mutex engine_mutex;
  Tracker tracker;
  OdometryUpdate current;  // the worker's copy, built per step
  UpdateCallback on_update;

  // What latest() copies; its own lock, so polling never waits for a fit.
  mutable std::mutex latest_mutex;
  OdometryUpdate latest;

  // Worker life cycle.
  std::thread worker;
  std::mutex join_mutex;
  std::atomic<std::thread::id> worker_id{};
  std::mutex control_mutex;
  std::condition_variable control_cv;
  bool stop_requested = false;    // control_mutex
  std::atomic<bool> is_running{false};
  bool started = false;           // control_mutex
  mutable std::mutex status_mutex;
  Status end_status;              // status_mutex
};

}  // namespace odomice
