// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/wizard_context.hpp"

#include "calibration_wizard/frame_feed.hpp"
#include "calibration_wizard/issue_advice.hpp"
#include "odomice/live_source.hpp"
#include "odomice/recording.hpp"

namespace odomice::ui {
namespace {

// A push whose mice's net counts are below this fraction of their path
// turned a lot: rotating the direction of motion uniformly by α over the
// push gives sin(α/2)/(α/2) ≈ 1 − α²/24, so 0.98 is ~40°: surely crooked
// (the solver's own check after the solve is far stricter, 1°).
constexpr double kStraightEnough = 0.98;
constexpr qint64 kMovedRecentlyMs = 500;

Result<std::unique_ptr<Source>> open_live() {
  LiveOptions o;
  o.read_timeout = std::chrono::milliseconds(0);  // the feed drains on the GUI timer, never waits
  auto live = LiveSource::open({}, o);
  if (!live) return std::move(live).error();
  return std::unique_ptr<Source>(std::move(*live));
}

}  // namespace

const char* to_string(WizardOrigin origin) noexcept {
  switch (origin) {
    case WizardOrigin::simulator: return "simulator";
    case WizardOrigin::recordings: return "recordings";
    case WizardOrigin::live: return "live mice";
  }
  return "?";
}

QString stateText(StepState state) {
  switch (state) {
    case StepState::todo: return QObject::tr("to do");
    case StepState::in_progress: return QObject::tr("in progress");
    case StepState::done: return QObject::tr("done");
    case StepState::needs_redo: return QObject::tr("needs redo");
    case StepState::skipped: return QObject::tr("skipped");
  }
  return {};
}

CalibrationContext::CalibrationContext(CalibrationOptions options, QObject* parent)
    : QObject(parent),
      origin_(options.origin),
      robot_(std::move(options.robot)),
      previous_(std::move(options.previous)),
      previous_path_(std::move(options.previous_path)),
      save_path_(std::move(options.save_path)),
      seed_(options.seed),
      speed_(options.simulator_speed) {
  clock_.start();
  if (origin_ == WizardOrigin::simulator) {
    makeSteps(make_simulator(robot_, SimulationOptions{})->devices());
  } else if (origin_ == WizardOrigin::live) {
    Result<std::unique_ptr<Source>> live =
        options.live ? Result<std::unique_ptr<Source>>(std::move(options.live)) : open_live();
    if (!live) {
      devices_error_ = QString::fromStdString(live.error().message);
      return;
    }
    live_feed_ = new FrameFeed(std::move(*live), true, 1.0, this);
    live_feed_->setOnFrames([this](std::span<const Frame> f) { onLiveFrames(f); });
    live_feed_->setOnEnd([this](const Status& st) {
      devices_error_ = st ? tr("the live mice are gone") : QString::fromStdString(st.error().message);
      emit changed();
    });
    makeSteps(live_feed_->devices());
    live_feed_->start();
  }
}

CalibrationContext::~CalibrationContext() = default;

void CalibrationContext::makeSteps(std::vector<DeviceInfo> devices) {
  devices_ = devices;
  last_motion_ms_.assign(devices_.size(), -1'000'000);
  steps_ = std::make_unique<CalibrationSteps>(std::move(devices), previous_, save_path_);
  states_.clear();
}

Status CalibrationContext::loadDevicesFrom(const std::string& recording) {
  if (busy_) return Error{Errc::invalid_argument, "wait for the current recording to finish"};
  auto source = open_recording(recording);
  if (!source) return std::move(source).error();
  auto devices = (*source)->devices();
  if (devices.empty()) return Error{Errc::invalid_argument, recording + ": holds no mice"};
  makeSteps(std::move(devices));
  devices_error_.clear();
  emit changed();
  return {};
}

std::vector<int> CalibrationContext::remap(const std::vector<DeviceInfo>& from) const {
  std::vector<int> map(from.size(), -1);
  for (std::size_t i = 0; i < from.size(); ++i) {
    for (std::size_t j = 0; j < devices_.size() && map[i] < 0; ++j)
      if (!from[i].port.empty() && from[i].port == devices_[j].port) map[i] = int(j);
    for (std::size_t j = 0; j < devices_.size() && map[i] < 0; ++j)
      if (from[i].port.empty() && !from[i].node.empty() && from[i].node == devices_[j].node) map[i] = int(j);
    if (map[i] < 0 && from[i].port.empty() && i < devices_.size()) map[i] = int(i);
  }
  return map;
}

std::uint64_t CalibrationContext::nextSeed() { return seed_ * 1000 + std::uint64_t(++runs_); }

Status CalibrationContext::simulate(double value) {
  if (!steps_) return Error{Errc::invalid_argument, "no mice yet"};
  SimulationOptions o;
  o.seed = nextSeed();
  switch (steps_->step()) {
    case CalibrationStep::forward: o.scenario = Scenario::forward; o.distance_m = value; break;
    case CalibrationStep::lateral: o.scenario = Scenario::lateral; o.distance_m = value; break;
    case CalibrationStep::spin: o.scenario = Scenario::spin; o.turns = value; break;
    case CalibrationStep::drive: o.scenario = Scenario::arcs; o.duration_s = value; value = 0; break;
    default: return Error{Errc::invalid_argument, "nothing to simulate in this step"};
  }
  return runFinite(make_simulator(robot_, o), value);
}

Status CalibrationContext::replay(const std::string& recording, double value) {
  if (!steps_) return Error{Errc::invalid_argument, "no mice yet"};
  auto source = open_recording(recording);
  if (!source) return std::move(source).error();
  return runFinite(std::move(*source), value);
}

Status CalibrationContext::runFinite(std::unique_ptr<Source> source, double value) {
  if (busy_) return Error{Errc::invalid_argument, "a maneuver is being recorded"};
  if (Status st = steps_->start(); !st) return st;
  busy_ = true;
  recording_step_ = steps_->step();
  recording_value_ = value;
  run_map_ = remap(source->devices());
  setState(recording_step_, StepState::in_progress);
  auto* feed = new FrameFeed(std::move(source), false, speed_, this);
  run_feed_ = feed;
  feed->setOnFrames([this](std::span<const Frame> frames) {
    for (Frame f : frames) {
      const int d = f.device < run_map_.size() ? run_map_[f.device] : -1;
      if (d < 0) continue;
      f.device = DeviceIndex(d);
      steps_->push(f);
    }
    emit changed();
  });
  feed->setOnEnd([this](const Status& st) { finishManeuver(st); });
  feed->start();
  return {};
}

Status CalibrationContext::startLive() {
  if (!steps_ || !live_feed_) return Error{Errc::invalid_argument, "no live mice"};
  if (busy_) return Error{Errc::invalid_argument, "already recording"};
  if (Status st = steps_->start(); !st) return st;
  busy_ = true;
  recording_step_ = steps_->step();
  setState(recording_step_, StepState::in_progress);
  return {};
}

Status CalibrationContext::stopLive(double value) {
  if (!busy_ || run_feed_ || umbmark_) return Error{Errc::invalid_argument, "not recording"};
  recording_value_ = value;
  finishManeuver(Status{});
  return {};
}

void CalibrationContext::finishManeuver(const Status& feed_status) {
  busy_ = false;
  if (run_feed_) run_feed_->deleteLater();
  run_feed_ = nullptr;
  const CalibrationStep step = recording_step_;
  if (!feed_status) {
    (void)steps_->redo();
    const QString message = QString::fromStdString(feed_status.error().message);
    setState(step, StepState::needs_redo, message);
    emit maneuverEnded(false, message);
    return;
  }
  const LiveManeuver l = steps_->live();
  last_live_[step] = l;
  if (Status st = steps_->stop(recording_value_); !st) {
    const QString message = QString::fromStdString(st.error().message);
    setState(step, StepState::needs_redo, message);
    emit maneuverEnded(false, message);
    return;
  }
  QStringList problems;
  // A mouse that lifted off or went too fast: the solve would not use
  // this maneuver (the first such issue is the step's cause).
  const std::vector<CalibrationIssue> tracking = steps_->tracking_issues(step);
  for (const CalibrationIssue& issue : tracking) problems << QString::fromStdString(issue.message);
  for (std::size_t m : l.silent_mice) problems << tr("mouse %1 was silent (lifted? unplugged?)").arg(m + 1);
  const bool push = step == CalibrationStep::forward || step == CalibrationStep::lateral;
  if (push && l.straightness < kStraightEnough)
    problems << tr("the push was not straight (straightness %1): push along a ruler").arg(l.straightness, 0, 'f', 3);
  const QString summary = tr("%1 frames, %2 s").arg(l.frames).arg(l.duration_s, 0, 'f', 1);
  if (problems.isEmpty())
    setState(step, StepState::done, summary);
  else {
    states_[step] = {StepState::needs_redo, problems.join(QStringLiteral("; ")),
                     tracking.empty() ? std::nullopt : std::optional<CalibrationIssue>(tracking.front())};
    emit changed();
  }
  emit maneuverEnded(problems.isEmpty(), problems.isEmpty() ? tr("Recorded. Go on with Next, or Redo it.")
                                                            : tr("Redo this step: %1").arg(problems.join(QStringLiteral("; "))));
}

Status CalibrationContext::redo() {
  if (busy_) return Error{Errc::invalid_argument, "a maneuver is being recorded"};
  const CalibrationStep step = steps_->step();
  if (Status st = steps_->redo(); !st) return st;
  last_live_.erase(step);
  setState(step, StepState::todo);
  return {};
}

std::optional<LiveManeuver> CalibrationContext::lastLive(CalibrationStep step) const {
  auto it = last_live_.find(step);
  if (it == last_live_.end()) return std::nullopt;
  return it->second;
}

void CalibrationContext::abortRun() {
  if (!busy_) return;
  if (run_feed_) {
    run_feed_->stop();
    run_feed_->deleteLater();
    run_feed_ = nullptr;
  }
  busy_ = false;
  if (umbmark_) {
    umbmark_.reset();
  } else if (steps_) {
    (void)steps_->redo();
    setState(recording_step_, StepState::todo);
  }
  emit changed();
}

StepState CalibrationContext::state(CalibrationStep step) const {
  auto it = states_.find(step);
  return it == states_.end() ? StepState::todo : it->second.state;
}

QString CalibrationContext::note(CalibrationStep step) const {
  auto it = states_.find(step);
  return it == states_.end() ? QString() : it->second.note;
}

std::optional<CalibrationIssue> CalibrationContext::cause(CalibrationStep step) const {
  auto it = states_.find(step);
  return it == states_.end() ? std::nullopt : it->second.cause;
}

void CalibrationContext::setState(CalibrationStep step, StepState state, const QString& note) {
  states_[step] = {state, note, std::nullopt};
  emit changed();
}

void CalibrationContext::markFromResult() {
  if (!steps_ || !steps_->result()) return;
  states_[CalibrationStep::review] = {StepState::done, {}, std::nullopt};
  for (const CalibrationIssue& w : steps_->result()->warnings) {
    const IssueAdvice advice = adviceFor(w);
    // Only a step accepted as done is re-marked: a skipped or already
    // flagged one keeps what it says.
    if (advice.needsRedo() && state(*advice.step) == StepState::done)
      states_[*advice.step] = {StepState::needs_redo, QString::fromStdString(w.message), w};
  }
  emit changed();
}

std::optional<CalibrationStep> CalibrationContext::markSolveError(const QString& message,
                                                                  const std::optional<CalibrationIssue>& issue) {
  std::optional<CalibrationStep> named;
  if (issue) {
    if (const IssueAdvice advice = adviceFor(*issue); advice.needsRedo()) named = advice.step;
  }
  // A maneuver already marked by its recording (silent mouse, crooked push)
  // keeps that note: it says what the recording showed.
  if (named && state(*named) != StepState::needs_redo) states_[*named] = {StepState::needs_redo, message, issue};
  states_[CalibrationStep::review] = {StepState::needs_redo, message, issue};
  emit changed();
  return named;
}

int CalibrationContext::unsavedManeuvers() const {
  if (!steps_ || steps_->step() == CalibrationStep::saved || steps_->step() == CalibrationStep::cancelled) return 0;
  int n = busy_ ? 1 : 0;  // before saving, busy is a maneuver being recorded
  for (CalibrationStep s : {CalibrationStep::forward, CalibrationStep::spin, CalibrationStep::lateral, CalibrationStep::drive})
    n += steps_->maneuver(s).has_value() ? 1 : 0;
  return n;
}

bool CalibrationContext::movedRecently(std::size_t device) const {
  return device < last_motion_ms_.size() && clock_.elapsed() - last_motion_ms_[device] < kMovedRecentlyMs;
}

void CalibrationContext::onLiveFrames(std::span<const Frame> frames) {
  for (const Frame& f : frames) {
    if (f.kind == FrameKind::motion && f.device < last_motion_ms_.size()) last_motion_ms_[f.device] = clock_.elapsed();
    if (steps_) steps_->push(f);
    if (umbmark_) umbmark_->push(f);
  }
  emit changed();
}

Status CalibrationContext::runUmbmark(UmbmarkDirection direction, double side_m, const Calibration& calibration,
                                      const std::string& recording) {
  if (busy_) return Error{Errc::invalid_argument, "a run is being recorded"};
  std::unique_ptr<Source> source;
  umbmark_run_ = UmbmarkRunEnd{direction, {}, std::nullopt};
  if (origin_ == WizardOrigin::live) {
    if (!live_feed_) return Error{Errc::invalid_argument, "no live mice"};
    auto tracker = UmbmarkRunTracker::create(calibration, live_feed_->devices());
    if (!tracker) return std::move(tracker).error();
    umbmark_ = std::move(*tracker);
    busy_ = true;
    return {};
  }
  if (origin_ == WizardOrigin::simulator) {
    SimulationOptions o;
    o.scenario = direction == UmbmarkDirection::cw ? Scenario::umbmark_cw : Scenario::umbmark_ccw;
    o.side_m = side_m;
    o.seed = nextSeed();
    source = make_simulator(robot_, o);
    const auto truth = source->truth();
    if (!truth.empty()) umbmark_run_.true_end_m = Vec2{truth.back().pose.x_m, truth.back().pose.y_m};
  } else {
    auto rec = open_recording(recording);
    if (!rec) return std::move(rec).error();
    source = std::move(*rec);
  }
  auto tracker = UmbmarkRunTracker::create(calibration, source->devices());
  if (!tracker) return std::move(tracker).error();
  umbmark_ = std::move(*tracker);
  busy_ = true;
  auto* feed = new FrameFeed(std::move(source), false, speed_, this);
  run_feed_ = feed;
  feed->setOnFrames([this](std::span<const Frame> frames) {
    for (const Frame& f : frames) umbmark_->push(f);
    emit changed();
  });
  feed->setOnEnd([this](const Status& st) {
    run_feed_->deleteLater();
    run_feed_ = nullptr;
    if (!st) {
      busy_ = false;
      umbmark_.reset();
      emit umbmarkEnded(false, QString::fromStdString(st.error().message), umbmark_run_);
      return;
    }
    (void)stopLiveUmbmark();
  });
  feed->start();
  return {};
}

Status CalibrationContext::stopLiveUmbmark() {
  if (!umbmark_) return Error{Errc::invalid_argument, "no UMBmark run is going"};
  const Pose2 end = umbmark_->finish();
  umbmark_.reset();
  busy_ = false;
  umbmark_run_.estimated_end_m = {end.x_m, end.y_m};
  emit umbmarkEnded(true, {}, umbmark_run_);
  emit changed();
  return {};
}

}  // namespace odomice::ui
