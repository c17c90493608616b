// SPDX-License-Identifier: MIT
// odomice/calibration_solver.hpp — from recorded maneuvers to a calibration.
//
// docs/design.md#calibration. A maneuver is what the mice counted during one recorded
// motion of known kind: a forward push of measured length, a lateral push, a
// spin of N turns about the robot origin, or a free drive. Its summed counts
// per mouse obey, over ANY motion in between (each mouse integrates in its
// own rotating frame, docs/design.md#estimation),
//     d_i(θ_i, c_i; counts) = V + Ω·J·m_i
// with (V, Ω) the integrated body twist: ((d, 0), 0) for a push, ((0, d), 0)
// for a lateral push, ((0, 0), 2πN) for a spin. A free drive's twist is not
// known, but it is one twist for all mice in each step (a rigid body), so
// each time-aligned step adds the constraint that the mice agree.
//
//  - CalibrationMethod::paper: Eq. 6–9 of the paper in our conventions: θ and
//    ONE resolution per mouse from the first forward push, the position from
//    the first spin. Other maneuvers are only scored (residuals).
//  - CalibrationMethod::joint: weighted nonlinear least squares
//    (Levenberg–Marquardt) over every maneuver for every mouse's
//    (θ, mx, my, c_x, c_y), free drives through variable projection (each
//    step's twist fitted in closed form). Without a lateral push c_x = c_y is
//    enforced: a common stretch of the lateral axis is then (nearly)
//    unobservable, docs/design.md#why-a-lateral-push. Weights follow the count-noise model of the
//    simulator and estimator: σ² = (5e-4 m/√m)²·path + (1 count)².
// Both report a 1σ uncertainty per parameter (the noise model's (JᵀWJ)⁻¹,
// scaled by the residual variance when the residuals' χ² exceeds its 99 %
// quantile; with c_x = c_y enforced it includes the unknown axis ratio,
// taken to be within 2 %) and the residual of each maneuver, and warn
// (CalibrationResult::warnings, typed as odomice/calibration_issue.hpp; each
// message also goes to log_warning()) about 2 mice, a collinear layout,
// silent mice, crooked pushes and a typed distance or turns that disagree
// with the counts (check_typed_value() below). A maneuver in which a mouse
// lifted off or went past its tracking speed is left out
// (maneuver_tracking_issues() below).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "odomice/calibration_issue.hpp"
#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/maneuver_kind.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/source.hpp"

namespace odomice {

enum class CalibrationMethod { joint, paper };
const char* to_string(CalibrationMethod method) noexcept;
Result<CalibrationMethod> parse_calibration_method(const std::string& name);

// Step length used to cut free drives into rigid-body constraints: long
// enough that quantisation (±1 count per boundary) is small against the
// motion, short enough that a minute of driving gives hundreds of steps.
inline constexpr double kCalibrationStepS = 0.1;

struct CountSum {
  double dx = 0.0;  // REL_X counts
  double dy = 0.0;  // REL_Y counts
};

// A stretch of a maneuver in which one mouse sent nothing although the
// other mice kept reporting and their motion says it moved: lifted off (a
// seam, a bump) or past its tracking speed. Found by ManeuverRecorder
// from the mice's own reports (their positions are not known yet): only
// silences longer than max(50 ms, 10 of its report periods) in which at
// least 8 counts and half of what it should have counted are missing
// (after its last report also 0.1 % of its path: USB may still hold counts
// when the recording ends).
struct TrackingGap {
  std::size_t mouse = 0;
  double begin_s = 0.0;          // its last report before, seconds after the maneuver's first frame
  double duration_s = 0.0;       // to its first report after (or the maneuver's end)
  double expected_counts = 0.0;  // what it should have counted meanwhile (the others' motion)
  double reported_counts = 0.0;  // what its first report after the silence held
};

struct Maneuver {
  ManeuverKind kind = ManeuverKind::forward;
  double distance_m = 0.0;  // forward (> 0 ahead) / lateral (> 0 to the left)
  double turns = 0.0;       // spin: signed full turns, > 0 counter-clockwise
  std::string origin;       // where it came from, for messages ("push.yaml")
  std::vector<CountSum> total;               // per mouse: summed counts
  std::vector<double> path_counts;           // per mouse: Σ hypot(dx, dy) over its frames
  std::vector<std::vector<CountSum>> steps;  // [step][mouse], time-aligned
  double duration_s = 0.0;
  // Evidence that a mouse did not track (resolution-free: counts, seconds;
  // the solver judges it with the best resolution and limit it knows).
  std::vector<TrackingGap> gaps;  // in time order
  // [step][mouse] on the grid of `steps`: the mouse's highest own count rate
  // (path counts per second over kSpeedWindowReports consecutive reports,
  // over at least that many report periods) in windows starting in the step.
  std::vector<std::vector<double>> peak_counts_per_s;
  double steps_begin_s = 0.0;  // where step 0 begins, seconds after the first frame (≤ 0)
  double step_s = kCalibrationStepS;  // length of each step
};

// A mouse's own speed counts as over its limit only when sustained over
// this many reports (one fast report is a USB burst, not a lost sensor).
inline constexpr int kSpeedWindowReports = 5;

// Collects frames of one maneuver. Frames of devices mapped to -1 and
// markers other than `dropped` are ignored; a dropped marker makes finish()
// fail (counts were lost, so the sums are wrong). Time alignment as the
// estimator's: a frame's counts accrued over (t − p, t] (p the mouse's
// median report gap, clamped to 1–8.5 ms) and not before its previous frame.
class ManeuverRecorder {
 public:
  ManeuverRecorder(std::size_t mouse_count, std::vector<int> device_to_mouse,
                   double step_s = kCalibrationStepS);
  void push(const Frame& frame);
  // Live sums so far, per mouse (what a wizard shows while recording).
  const std::vector<CountSum>& totals() const noexcept { return totals_; }
  const std::vector<double>& path_counts() const noexcept { return path_counts_; }
  double duration_s() const noexcept;
  std::size_t frames() const noexcept { return frames_.size(); }
  // Builds the maneuver; `value` is distance_m (forward/lateral) or turns (spin).
  Result<Maneuver> finish(ManeuverKind kind, double value, const std::string& origin) const;

 private:
  std::size_t mouse_count_;
  std::vector<int> device_to_mouse_;
  double step_s_;
  std::vector<Frame> frames_;  // motion frames, mouse index in Frame::device
  std::vector<CountSum> totals_;
  std::vector<double> path_counts_;
  std::int64_t dropped_at_us_ = -1;
};

// Reads a whole source into a maneuver (batch: recordings, the simulator).
Result<Maneuver> record_maneuver(Source& source, const std::vector<int>& device_to_mouse,
                                 std::size_t mouse_count, ManeuverKind kind, double value,
                                 const std::string& origin);

struct CalibrationInput {
  std::vector<DeviceRef> mice;                // one per calibrated mouse
  std::vector<std::optional<int>> mouse_dpi;  // udev MOUSE_DPI per mouse (may be empty)
  std::vector<Maneuver> maneuvers;            // at least one forward and one spin
  std::string surface = "unnamed surface";
  // A previous calibration of the same mice, when there is one: used to
  // check the spin's angle (its own counts cannot tell, see solver.cpp).
  std::optional<Calibration> reference;
};

// 1σ uncertainty of one mouse's parameters.
struct MouseSigma {
  double theta_rad = 0.0;
  Vec2 position_m;
  Vec2 counts_per_m;
};

struct ManeuverResidual {
  ManeuverKind kind = ManeuverKind::forward;
  std::string origin;
  double rms_m = 0.0;              // RMS over mice (drives: over mice and steps)
  std::vector<double> per_mouse_m; // RMS per mouse
  bool used = true;                // false: rejected (a mouse lifted or too fast), not fitted
};

struct CalibrationResult {
  Calibration calibration;
  CalibrationMethod method = CalibrationMethod::joint;
  std::vector<MouseSigma> sigma;
  std::vector<ManeuverResidual> residuals;
  std::vector<CalibrationIssue> warnings;  // codes of the warning group, in the order found
  bool axes_tied = false;  // c_x = c_y was enforced
  int iterations = 0;      // Levenberg–Marquardt iterations (0 for paper)
};

// Why `maneuver` cannot be used (codes lifted_mouse / over_speed_mouse, one
// issue per faulty mouse, its first fault, naming the mouse and the moment):
// a mouse sent nothing while the others' motion says it moved (a TrackingGap;
// over_speed_mouse when the speed it was moved at exceeded its limit), or
// its own speed exceeded its limit over kSpeedWindowReports reports. Speeds
// use each mouse's resolution and max_speed_mps from input.reference
// (matched by port), else udev's MOUSE_DPI and kDefaultMaxSensorSpeedMps,
// else 1000 dpi. solve_calibration leaves such a maneuver out (its residual
// has used = false) and warns; when it was the only forward push or spin
// the solve fails (lifted_in_required / over_speed_in_required).
std::vector<CalibrationIssue> maneuver_tracking_issues(const CalibrationInput& input, const Maneuver& maneuver);

// What a maneuver's counts say about the value typed for it, at the
// resolutions known before calibrating (each mouse's previous calibration,
// by port, else udev's MOUSE_DPI; mice with neither are left out — a
// 1000-dpi guess is no check): a push's distance (median of the mice's
// displacements, m: a lifted mouse does not pull it down), a spin's signed turns (previous calibration only:
// without the mice's positions the angle is unknown). None for a drive or
// when no mouse's resolution (spin: position) is known.
struct CountedValue {
  double value = 0.0;
  bool from_previous = false;  // a previous calibration gave (some of) the resolutions
};
std::optional<CountedValue> counted_value(const CalibrationInput& input, const Maneuver& maneuver);

// A typed value further than this from counted_value() is reported: the
// DPI of a real sensor on its surface is a few per cent off, a misread tape
// (0.65 for 0.55 m) or a miscounted turn is more.
inline constexpr double kTypedValueTolerance = 0.05;

// The typed value's disagreement with counted_value(), beyond
// kTypedValueTolerance (a spin: and 10°): distance_mismatch for a push,
// spin_turns_mismatch for a spin, naming the maneuver and the per cent.
// solve_calibration reports it as a warning; a wizard asks before using it.
std::optional<CalibrationIssue> check_typed_value(const CalibrationInput& input, const Maneuver& maneuver);

// The first reason solve_calibration refuses `input` (a code of the solve
// error group: missing forward or spin, zero distance / turns, a mouse
// silent during the forward push, every forward push or spin rejected by
// maneuver_tracking_issues(), count vectors of the wrong size), or none.
std::optional<CalibrationIssue> check_calibration_input(const CalibrationInput& input);

// Fails exactly when check_calibration_input() names an issue: then with
// Errc::invalid_argument and that issue's message.
Result<CalibrationResult> solve_calibration(const CalibrationInput& input,
                                            CalibrationMethod method = CalibrationMethod::joint);

// Per-parameter difference new − old for mice matched by port (then order).
struct MouseDifference {
  std::size_t mouse = 0;   // index in `now`
  int previous = -1;       // index in `before`, -1 when it has no match
  double theta_rad = 0.0;
  Vec2 position_m;
  Vec2 counts_per_m_rel;   // (new − old) / old
};
std::vector<MouseDifference> compare_calibrations(const Calibration& now, const Calibration& before);

}  // namespace odomice
