// SPDX-License-Identifier: GPL-3.0-or-later
// source_opening: from "what the user picked" (SourceSpec) to an open Source,
// the calibrated mice and the device → mouse map, ready for an Estimator.
//
// Qt-free on purpose: the A/B re-run and the tests use it without widgets.
// Errors are one line naming the file (calibration, recording) concerned.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/estimator.hpp"
#include "odomice/simulator.hpp"
#include "odomice/source.hpp"
#include "model/simulator_faults.hpp"

namespace odomice::ui {

enum class SourceKind { simulator, recording, live, remote };  // remote: a robot's `odomice serve`
const char* to_string(SourceKind kind) noexcept;

struct SourceSpec {
  SourceKind kind = SourceKind::simulator;
  std::string recording_path;     // kind == recording
  std::string calibration_path;   // required for recording/live/remote; simulator: empty = its true mice
  std::string simulator_mice_path;  // simulator: empty = default_simulated_robot()
  std::string remote_address = "127.0.0.1:8765";  // kind == remote: HOST:PORT of `odomice serve`
  SimulationOptions simulation = default_gui_simulation();
  SimulatorFaults simulator_faults;  // simulator: the Simulator menu's faults, applied to its robot
  EstimatorOptions estimator;

  static SimulationOptions default_gui_simulation() {
    SimulationOptions o;
    o.scenario = Scenario::arcs;
    o.duration_s = 3600.0;  // an hour of driving: the window stays alive
    return o;
  }
};

// What a live reader lost or delivered out of order so far (LiveSource's
// overflowed_frames() / late_frames()); shown in the status bar when live.
struct LiveCounters {
  std::uint64_t overflowed_frames = 0;
  std::uint64_t late_frames = 0;
};

struct OpenedSource {
  std::unique_ptr<Source> source;
  std::vector<MouseModel> mice;
  std::vector<int> device_to_mouse;
  std::string description;        // e.g. "recording run1.yaml"
  std::string calibration_label;  // file name, or "true mice (simulator)"
  bool real_time = false;         // live: frames arrive in real time, no pacing
  // Live sources: reads the reader's counters (thread-safe; called on the
  // acquisition thread). Empty for recordings and the simulator.
  std::function<LiveCounters()> live_counters;
};

Result<OpenedSource> open_source(const SourceSpec& spec);

// The robot a simulator spec drives: its mice file (or the built-in robot)
// with the spec's simulator_faults applied.
Result<SimulatedRobot> simulated_robot(const SourceSpec& spec);

// True when at least one mouse is plugged in (discovery errors: false).
bool live_mice_present();

}  // namespace odomice::ui
