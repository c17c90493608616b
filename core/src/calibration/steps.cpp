// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <numbers>

#include "odomice/calibration_export.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/calibration_steps.hpp"

namespace odomice {
namespace {
constexpr double kFallbackDpi = 1000.0;  // typical optical mouse when nothing better is known
// Live silent-mouse warning: as the solver's kSilentFraction (a lifted or
// unplugged mouse sends ~0), once the others moved enough to tell.
constexpr double kLiveSilentFraction = 0.05;
constexpr double kLiveSilentAfterM = 0.01;
}

const char* to_string(CalibrationStep step) noexcept {
  switch (step) {
    case CalibrationStep::choose_mice: return "choose mice";
    case CalibrationStep::forward: return "forward push";
    case CalibrationStep::spin: return "spin";
    case CalibrationStep::lateral: return "lateral push";
    case CalibrationStep::drive: return "free drive";
    case CalibrationStep::solve: return "solve";
    case CalibrationStep::review: return "review";
    case CalibrationStep::saved: return "saved";
    case CalibrationStep::cancelled: return "cancelled";
  }
  return "?";
}

CalibrationSteps::CalibrationSteps(std::vector<DeviceInfo> devices, std::optional<Calibration> previous,
                                   std::string save_path)
    : devices_(std::move(devices)), previous_(std::move(previous)), save_path_(std::move(save_path)) {}

Status CalibrationSteps::wrong_step(const char* what) const {
  return Error{Errc::invalid_argument, std::string("calibration: cannot ") + what + " in step '" +
                                           to_string(step_) + "'"};
}

bool CalibrationSteps::is_maneuver(CalibrationStep s) const noexcept { return maneuver_of(s).has_value(); }

std::optional<ManeuverKind> maneuver_of(CalibrationStep step) noexcept {
  switch (step) {
    case CalibrationStep::forward: return ManeuverKind::forward;
    case CalibrationStep::spin: return ManeuverKind::spin;
    case CalibrationStep::lateral: return ManeuverKind::lateral;
    case CalibrationStep::drive: return ManeuverKind::drive;
    default: return std::nullopt;
  }
}

CalibrationStep step_of(ManeuverKind kind) noexcept {
  switch (kind) {
    case ManeuverKind::forward: return CalibrationStep::forward;
    case ManeuverKind::spin: return CalibrationStep::spin;
    case ManeuverKind::lateral: return CalibrationStep::lateral;
    case ManeuverKind::drive: return CalibrationStep::drive;
  }
  return CalibrationStep::forward;
}

std::optional<Maneuver>& CalibrationSteps::slot(CalibrationStep s) {
  switch (s) {
    case CalibrationStep::spin: return spin_;
    case CalibrationStep::lateral: return lateral_;
    case CalibrationStep::drive: return drive_;
    default: return forward_;
  }
}

Status CalibrationSteps::choose_mice(const std::vector<std::size_t>& device_indices) {
  if (step_ != CalibrationStep::choose_mice) return wrong_step("choose mice");
  if (device_indices.empty()) return Error{Errc::invalid_argument, "calibration: choose at least one mouse"};
  std::vector<int> map(devices_.size(), -1);
  for (std::size_t i = 0; i < device_indices.size(); ++i) {
    const std::size_t d = device_indices[i];
    if (d >= devices_.size() || map[d] >= 0)
      return Error{Errc::invalid_argument, "calibration: device " + std::to_string(d) + " is unknown or chosen twice"};
    map[d] = static_cast<int>(i);
  }
  if (chosen_ != device_indices) forward_.reset(), spin_.reset(), lateral_.reset(), drive_.reset();
  chosen_ = device_indices;
  device_to_mouse_ = std::move(map);
  step_ = CalibrationStep::forward;
  return {};
}

Status CalibrationSteps::start() {
  if (!is_maneuver(step_) || recorder_) return wrong_step("start recording");
  recorder_.emplace(chosen_.size(), device_to_mouse_);
  return {};
}

void CalibrationSteps::push(const Frame& frame) {
  if (recorder_) recorder_->push(frame);
}

Status CalibrationSteps::stop(double value) {
  if (!recorder_) return wrong_step("stop recording");
  auto m = recorder_->finish(*maneuver_of(step_), value, to_string(step_));
  recorder_.reset();
  if (!m) return m.error();
  slot(step_) = std::move(*m);
  return {};
}

const std::optional<Maneuver>& CalibrationSteps::maneuver(CalibrationStep s) const {
  static const std::optional<Maneuver> none;
  if (!is_maneuver(s)) return none;
  return const_cast<CalibrationSteps*>(this)->slot(s);
}

bool CalibrationSteps::has_recording() const noexcept {
  switch (step_) {
    case CalibrationStep::forward: return forward_.has_value();
    case CalibrationStep::spin: return spin_.has_value();
    case CalibrationStep::lateral: return lateral_.has_value();
    case CalibrationStep::drive: return drive_.has_value();
    default: return false;
  }
}

Status CalibrationSteps::set_measured(double value) {
  if (!has_recording() || step_ == CalibrationStep::drive) return wrong_step("set the measured value");
  Maneuver& m = *slot(step_);
  if (m.kind == ManeuverKind::spin) m.turns = value;
  else m.distance_m = value;
  return {};
}

Status CalibrationSteps::redo() {
  if (!is_maneuver(step_)) return wrong_step("redo");
  recorder_.reset();
  slot(step_).reset();
  return {};
}

Status CalibrationSteps::next() {
  if (!is_maneuver(step_) || recorder_) return wrong_step("go on");
  if (!has_recording())
    return Error{Errc::invalid_argument, std::string("calibration: record the ") + to_string(step_) + " first"};
  step_ = static_cast<CalibrationStep>(static_cast<int>(step_) + 1);
  return {};
}

Status CalibrationSteps::skip() {
  if ((step_ != CalibrationStep::lateral && step_ != CalibrationStep::drive) || recorder_) return wrong_step("skip");
  slot(step_).reset();
  step_ = static_cast<CalibrationStep>(static_cast<int>(step_) + 1);
  return {};
}

Status CalibrationSteps::back_to(CalibrationStep earlier) {
  const bool allowed = earlier == CalibrationStep::choose_mice || is_maneuver(earlier);
  if (!allowed || step_ == CalibrationStep::saved || step_ == CalibrationStep::cancelled ||
      static_cast<int>(earlier) >= static_cast<int>(step_))
    return wrong_step("go back");
  recorder_.reset();
  result_.reset();
  step_ = earlier;
  return {};
}

double CalibrationSteps::seed_counts_per_m(std::size_t mouse) const {
  const DeviceInfo& d = devices_[chosen_[mouse]];
  if (previous_) {
    for (const MouseModel& m : previous_->mice)
      if (!m.device.port.empty() && m.device.port == d.port)
        return 0.5 * (m.counts_per_m.x + m.counts_per_m.y);
  }
  if (d.mouse_dpi && *d.mouse_dpi > 0) return *d.mouse_dpi / 0.0254;
  return kFallbackDpi / 0.0254;
}

LiveManeuver CalibrationSteps::live() const {
  LiveManeuver l;
  if (!recorder_) return l;
  l.recording = true;
  l.frames = recorder_->frames();
  l.duration_s = recorder_->duration_s();
  const auto& totals = recorder_->totals();
  double sum = 0.0, num = 0.0, den = 0.0;
  bool have_positions = previous_.has_value();
  for (std::size_t i = 0; i < totals.size(); ++i) {
    const double c = seed_counts_per_m(i);
    sum += std::hypot(totals[i].dx, totals[i].dy) / c;
  }
  l.distance_m = totals.empty() ? 0.0 : sum / double(totals.size());
  const auto& path = recorder_->path_counts();
  for (std::size_t i = 0; i < totals.size(); ++i)
    if (path[i] > 0) l.straightness = std::min(l.straightness, std::hypot(totals[i].dx, totals[i].dy) / path[i]);
  if (have_positions) {
    for (std::size_t i = 0; i < totals.size(); ++i) {
      const DeviceInfo& d = devices_[chosen_[i]];
      for (const MouseModel& pm : previous_->mice) {
        if (pm.device.port.empty() || pm.device.port != d.port) continue;
        const Vec2 disp = pm.displacement_m(totals[i].dx, totals[i].dy);
        num += pm.position_m.x * disp.y - pm.position_m.y * disp.x;
        den += pm.position_m.x * pm.position_m.x + pm.position_m.y * pm.position_m.y;
      }
    }
  }
  l.angle_rad = den > 0 ? num / den : std::nan("");
  for (std::size_t i = 0; i < path.size(); ++i) l.mouse_path_m.push_back(path[i] / seed_counts_per_m(i));
  for (std::size_t i = 0; i < l.mouse_path_m.size() && l.mouse_path_m.size() > 1; ++i) {
    std::vector<double> others;
    for (std::size_t o = 0; o < l.mouse_path_m.size(); ++o)
      if (o != i) others.push_back(l.mouse_path_m[o]);
    std::nth_element(others.begin(), others.begin() + others.size() / 2, others.end());
    const double typical = others[others.size() / 2];
    if (typical >= kLiveSilentAfterM && l.mouse_path_m[i] < kLiveSilentFraction * typical) l.silent_mice.push_back(i);
  }
  return l;
}

CalibrationInput CalibrationSteps::input_without_maneuvers() const {
  CalibrationInput in;
  for (std::size_t d : chosen_) {
    in.mice.push_back(DeviceRef{devices_[d].port, devices_[d].name, devices_[d].node});
    in.mouse_dpi.push_back(devices_[d].mouse_dpi);
  }
  in.reference = previous_;
  return in;
}

std::vector<CalibrationIssue> CalibrationSteps::tracking_issues(CalibrationStep s) const {
  const std::optional<Maneuver>& m = maneuver(s);
  if (!m) return {};
  return maneuver_tracking_issues(input_without_maneuvers(), *m);
}

std::optional<CountedValue> CalibrationSteps::counted_value(CalibrationStep s) const {
  const std::optional<Maneuver>& m = maneuver(s);
  if (!m) return std::nullopt;
  return odomice::counted_value(input_without_maneuvers(), *m);
}

std::optional<CalibrationIssue> CalibrationSteps::typed_value_issue(CalibrationStep s) const {
  const std::optional<Maneuver>& m = maneuver(s);
  if (!m) return std::nullopt;
  return check_typed_value(input_without_maneuvers(), *m);
}

Status CalibrationSteps::solve(CalibrationMethod method) {
  if (step_ != CalibrationStep::solve) return wrong_step("solve");
  input_ = input_without_maneuvers();
  for (const auto* m : {&forward_, &spin_, &lateral_, &drive_})
    if (*m) input_.maneuvers.push_back(**m);
  solve_error_ = check_calibration_input(input_);
  if (solve_error_) return Error{Errc::invalid_argument, solve_error_->message};
  auto r = solve_calibration(input_, method);
  if (!r) return r.error();
  result_ = std::move(*r);
  step_ = CalibrationStep::review;
  return {};
}

std::vector<MouseDifference> CalibrationSteps::differences() const {
  if (!result_ || !previous_) return {};
  return compare_calibrations(result_->calibration, *previous_);
}

Status CalibrationSteps::save(const std::string& surface) {
  if (step_ != CalibrationStep::review || !result_) return wrong_step("save");
  input_.surface = surface;
  CalibrationResult r = *result_;
  r.calibration.surface = surface;
  if (auto s = save_calibration(calibration_with_metadata(r, input_, iso8601_utc_now()), save_path_); !s) return s;
  step_ = CalibrationStep::saved;
  return {};
}

void CalibrationSteps::cancel() {
  recorder_.reset();
  step_ = CalibrationStep::cancelled;
}

}  // namespace odomice
