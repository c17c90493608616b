// SPDX-License-Identifier: GPL-3.0-or-later
// CalibrationContext: what every wizard page shares — the core step machine
// (CalibrationSteps), where the frames come from (the simulator, one
// recording per step, or live mice), and each step's state as the side
// panel shows it (to do / in progress / done / needs redo / skipped).
// Pages call it and read it; it holds no maths of its own: frames go into
// CalibrationSteps (maneuvers) or an UmbmarkRunTracker (UMBmark squares).
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "odomice/calibration_steps.hpp"
#include "odomice/simulator.hpp"
#include "odomice/umbmark.hpp"

namespace odomice::ui {

class FrameFeed;

enum class WizardOrigin { simulator, recordings, live };
const char* to_string(WizardOrigin origin) noexcept;

enum class StepState { todo, in_progress, done, needs_redo, skipped };
QString stateText(StepState state);

struct CalibrationOptions {
  WizardOrigin origin = WizardOrigin::simulator;
  std::optional<Calibration> previous;  // the surface's current calibration
  std::string previous_path;
  std::string save_path;                // default target (the Save page may change it)
  SimulatedRobot robot = default_simulated_robot();
  std::uint64_t seed = 1;
  double simulator_speed = 4.0;         // stream s per wall s; <= 0: at once (tests)
  std::unique_ptr<Source> live;         // live origin: an open source (tests); empty = LiveSource::open
};

// One finished UMBmark square as odometry saw it (and the truth, when known).
struct UmbmarkRunEnd {
  UmbmarkDirection direction = UmbmarkDirection::cw;
  Vec2 estimated_end_m;
  std::optional<Vec2> true_end_m;  // the simulator knows it
};

class CalibrationContext : public QObject {
  Q_OBJECT
 public:
  explicit CalibrationContext(CalibrationOptions options, QObject* parent = nullptr);
  ~CalibrationContext() override;

  WizardOrigin origin() const { return origin_; }
  const SimulatedRobot& robot() const { return robot_; }
  const std::optional<Calibration>& previous() const { return previous_; }
  const std::string& previousPath() const { return previous_path_; }

  // The step machine exists once the devices are known: at once for the
  // simulator and live mice, after loadDevicesFrom() for recordings.
  bool hasSteps() const { return steps_ != nullptr; }
  CalibrationSteps& steps() { return *steps_; }
  const CalibrationSteps& steps() const { return *steps_; }
  QString devicesError() const { return devices_error_; }
  Status loadDevicesFrom(const std::string& recording);

  // Records the current maneuver step: `value` is its measured distance (m),
  // turns (spin) or, simulated drives only, the duration (s).
  Status simulate(double value);
  Status replay(const std::string& recording, double value);
  Status startLive();
  Status stopLive(double value);
  Status redo();
  bool busy() const { return busy_; }
  // What Cancel would throw away: the maneuvers recorded (a recording in
  // progress counts as one), 0 once saved.
  int unsavedManeuvers() const;
  // Abandons a recording or UMBmark run in progress (the user went Back):
  // its frames are discarded, the step is "to do" again.
  void abortRun();

  // The live panel's last reading of a step's recording (what it ended at).
  std::optional<LiveManeuver> lastLive(CalibrationStep step) const;

  StepState state(CalibrationStep step) const;
  QString note(CalibrationStep step) const;  // why it needs a redo, what it holds
  // The solver's issue that marked the step "needs redo" (none when the
  // recording itself did, or the state was set by setState()).
  std::optional<CalibrationIssue> cause(CalibrationStep step) const;
  void setState(CalibrationStep step, StepState state, const QString& note = {});
  // After a solve: each maneuver step that a warning asks to redo
  // (adviceFor(), from its code and maneuver) needs a redo, with the first
  // such warning as its note and cause.
  void markFromResult();
  // A solve that failed: Results needs a redo with `message` (the solver's
  // error) as its note, and so does the step `issue` (CalibrationSteps::
  // solve_error()) asks to redo. Returns that step, or nothing when the
  // issue asks for none.
  std::optional<CalibrationStep> markSolveError(const QString& message, const std::optional<CalibrationIssue>& issue);

  // Live mice: true when the device moved within the last half second
  // (wiggle a mouse on the Mice page to find it).
  bool movedRecently(std::size_t device) const;

  // UMBmark square with `calibration` (the one just saved).
  Status runUmbmark(UmbmarkDirection direction, double side_m, const Calibration& calibration,
                    const std::string& recording = {});
  Status stopLiveUmbmark();

 signals:
  void changed();
  void maneuverEnded(bool ok, const QString& message);
  void umbmarkEnded(bool ok, const QString& message, const odomice::ui::UmbmarkRunEnd& run);

 private:
  void makeSteps(std::vector<DeviceInfo> devices);
  Status runFinite(std::unique_ptr<Source> source, double value);
  void finishManeuver(const Status& feed_status);
  void onLiveFrames(std::span<const Frame> frames);
  std::vector<int> remap(const std::vector<DeviceInfo>& from) const;
  std::uint64_t nextSeed();

  WizardOrigin origin_;
  SimulatedRobot robot_;
  std::optional<Calibration> previous_;
  std::string previous_path_, save_path_;
  std::uint64_t seed_;
  double speed_;
  std::unique_ptr<CalibrationSteps> steps_;
  std::vector<DeviceInfo> devices_;
  QString devices_error_;
  QPointer<FrameFeed> live_feed_, run_feed_;
  std::vector<int> run_map_;
  bool busy_ = false;
  CalibrationStep recording_step_ = CalibrationStep::forward;
  double recording_value_ = 0.0;
  struct Mark {
    StepState state = StepState::todo;
    QString note;
    std::optional<CalibrationIssue> cause;
  };
  std::map<CalibrationStep, Mark> states_;
  std::map<CalibrationStep, LiveManeuver> last_live_;
  std::vector<qint64> last_motion_ms_;
  QElapsedTimer clock_;
  std::optional<UmbmarkRunTracker> umbmark_;
  UmbmarkRunEnd umbmark_run_;
  int runs_ = 0;
};

}  // namespace odomice::ui
