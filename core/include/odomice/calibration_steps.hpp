// SPDX-License-Identifier: MIT
// odomice/calibration_steps.hpp — the guided calibration as a GUI-free step
// machine (the wizard's pages only bind to it; cf. QGroundControl's
// SensorCalibrationStateMachineBase, kept apart from its widgets).
//
// Steps: choose mice → forward push → spin → lateral push (optional) →
// free drive (optional) → solve → review → saved. Frames from any Source are
// pushed in; while a maneuver step is recording they are collected, and
// live() reports what the user watches (distance from raw counts and
// straightness during a push, the angle during a spin). Every operation
// returns an error (Errc::invalid_argument) when it does not apply to the
// current step, and changes nothing then. A maneuver step can be redone
// (redo()), an accepted one revisited (back_to()); cancel() ends the
// procedure and never writes: the previous calibration file is untouched
// unless save() succeeds (atomic write).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "odomice/calibration_issue.hpp"
#include "odomice/calibration_solver.hpp"
#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice {

enum class CalibrationStep { choose_mice, forward, spin, lateral, drive, solve, review, saved, cancelled };
const char* to_string(CalibrationStep step) noexcept;

// The one step <-> maneuver map: each maneuver kind is recorded in one
// step; steps that record nothing have no maneuver.
std::optional<ManeuverKind> maneuver_of(CalibrationStep step) noexcept;
CalibrationStep step_of(ManeuverKind kind) noexcept;

struct LiveManeuver {
  bool recording = false;
  std::size_t frames = 0;
  double duration_s = 0.0;
  // Mean sensor path from raw counts, with the best resolution known so far
  // (previous calibration, else udev MOUSE_DPI, else 1000 dpi).
  double distance_m = 0.0;
  // Worst mouse's |Σ counts| / Σ|counts|: 1 for a straight push; a robot
  // that turns rotates every mouse's direction of motion, lowering it.
  double straightness = 1.0;
  // Spin angle measured with the previous calibration's mice; NaN without.
  double angle_rad = 0.0;
  // Per chosen mouse: its sensor path so far from raw counts (resolution as
  // distance_m's), and the mice that are silent: path below 5 % of the
  // others' median once the others moved 1 cm (lifted? unplugged?).
  std::vector<double> mouse_path_m;
  std::vector<std::size_t> silent_mice;
};

class CalibrationSteps {
 public:
  CalibrationSteps(std::vector<DeviceInfo> devices, std::optional<Calibration> previous,
                   std::string save_path);

  CalibrationStep step() const noexcept { return step_; }
  Status choose_mice(const std::vector<std::size_t>& device_indices);  // choose_mice → forward

  Status start();                 // begin recording the current maneuver
  void push(const Frame& frame);  // ignored unless recording
  Status stop(double value = 0);  // distance_m (pushes), turns (spin); drive: unused
  bool has_recording() const noexcept;  // the current step holds a finished maneuver
  // Corrects the current step's recorded distance_m / turns: a tape measure
  // reads after the push, so the value typed after stop() is the one kept.
  Status set_measured(double value);
  Status redo();                  // discard the current step's maneuver
  Status next();                  // accept the current step (solve: needs solve())
  Status skip();                  // lateral / drive only
  Status back_to(CalibrationStep earlier);  // revisit an accepted maneuver step or choose_mice

  Status solve(CalibrationMethod method = CalibrationMethod::joint);  // solve → review
  const std::optional<CalibrationResult>& result() const noexcept { return result_; }
  // Why the last solve() that ran refused the maneuvers (a solve error code
  // and the maneuver concerned); none after a successful one.
  const std::optional<CalibrationIssue>& solve_error() const noexcept { return solve_error_; }
  std::vector<MouseDifference> differences() const;  // vs the previous calibration
  Status save(const std::string& surface = "unnamed surface");  // review → saved
  void cancel();  // → cancelled, nothing written

  LiveManeuver live() const;

  // What the wizard shows: the devices offered, the chosen ones (device
  // indices, one per mouse), a step's recorded maneuver, the previous
  // calibration, and where save() writes (changeable until it succeeded).
  const std::vector<DeviceInfo>& devices() const noexcept { return devices_; }
  const std::vector<std::size_t>& chosen() const noexcept { return chosen_; }
  const std::optional<Maneuver>& maneuver(CalibrationStep s) const;
  // Why a step's recorded maneuver cannot be used: a mouse lifted off or
  // went past its tracking speed (maneuver_tracking_issues(), with the
  // previous calibration's resolutions and limits, else udev's DPI); empty
  // when it is fine or nothing is recorded. solve() leaves such a maneuver
  // out, and fails when it is the forward push or the spin.
  std::vector<CalibrationIssue> tracking_issues(CalibrationStep s) const;
  // What a step's recorded counts say about the value typed for it
  // (counted_value(): a push's distance, a spin's turns with a previous
  // calibration) and the typed value's disagreement with it beyond 5 %
  // (check_typed_value()), at the chosen mice's previous calibration or
  // udev DPI; none when nothing is recorded or nothing is known to compare.
  std::optional<CountedValue> counted_value(CalibrationStep s) const;
  std::optional<CalibrationIssue> typed_value_issue(CalibrationStep s) const;
  const std::optional<Calibration>& previous() const noexcept { return previous_; }
  const std::string& save_path() const noexcept { return save_path_; }
  void set_save_path(std::string path) { save_path_ = std::move(path); }

 private:
  std::optional<Maneuver>& slot(CalibrationStep s);
  bool is_maneuver(CalibrationStep s) const noexcept;
  Status wrong_step(const char* what) const;
  double seed_counts_per_m(std::size_t mouse) const;
  CalibrationInput input_without_maneuvers() const;  // the chosen mice, their DPI, the previous calibration

  std::vector<DeviceInfo> devices_;
  std::optional<Calibration> previous_;
  std::string save_path_;
  CalibrationStep step_ = CalibrationStep::choose_mice;
  std::vector<std::size_t> chosen_;         // device indices, one per mouse
  std::vector<int> device_to_mouse_;
  std::optional<ManeuverRecorder> recorder_;
  std::optional<Maneuver> forward_, spin_, lateral_, drive_;
  std::optional<CalibrationResult> result_;
  std::optional<CalibrationIssue> solve_error_;
  CalibrationInput input_;
};

}  // namespace odomice
