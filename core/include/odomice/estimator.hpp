// SPDX-License-Identifier: MIT
// odomice/estimator.hpp — from a stream of mouse frames to the robot's path.
//
// docs/design.md#estimation. Frames (in time order, from any Source) are pushed in; the
// estimator spreads each mouse's counts over the polling interval that ends
// at the frame's timestamp, cuts all mice at common step boundaries every
// `period_s`, fits the body twist of each step and advances the pose.
//
//  - Method::twist (default): linear least-squares twist fit (closed form,
//    O(k), no allocation per step) + SE(2) exponential from the heading at
//    the START of the step.
//  - Method::paper: Lu–Milios point-pair rigid fit (paper Eq. 3–5) + Eq. 1
//    (translation rotated by the heading at the END of the step), kept for
//    comparison.
// Outliers (k >= 3 active mice): when a mouse disagrees with the twist the
// others fit by more than a noise-derived threshold, the mouse that leaves
// the most consistent rest is left out and the step refitted (leave-one-out,
// paper §3.2). See EstimatorOptions for how the threshold is built.
//
// Time alignment (twist): a frame's counts accrued over (t − p, t], p the
// mouse's report period (estimated from its inter-frame gaps, 1–8.5 ms), and
// never before its previous frame. A step (s0, s1] is therefore only complete
// once the stream passed s1 + max p; push() closes steps that late, finish()
// flushes the rest. Steps lie on the grid t_first + n·period_s. The paper's
// method sums each frame into the step containing its timestamp, as the
// paper's "reading period" did (no alignment, no latency).
//
// Health (docs/design.md#mouse-health): a mouse is left out of a step's fit
// while it is removed (between device_removed and device_added), for the
// frames around a dropped marker (its counts there are incomplete), and
//  - silent (lifted): it sent nothing while the fit of the mice that moved
//    says it should have counted kLiftCounts, and it has been quiet for two
//    of its report periods — at once, not after a delay; with fewer than two
//    moving others, after kSilentAfterS and kSilentCounts of fitted motion.
//    The step it comes back in is left out too (it holds only the part after
//    its return); its first counts are not spread back over the gap;
//  - saturated: the step's twist moves its sensor faster than
//    kSaturationFraction of its max_speed_mps, or its latest report did and
//    it fell quiet (lost track); the step is refitted without it;
//  - noisy: its residual against the fit of the others stays well above
//    theirs, without a bias (a biased mouse — a wrong scale — stays an
//    outlier); trusted again when it is near theirs.
// When fewer than two trusted mice remain, saturated mice that still report
// are kept (flagged); with none, the step is `coasted`: the last twist goes
// on for at most kCoastS (one remaining mouse gives the translation).
// A report that would mean the sensor moved faster than kMaxSensorSpeedMps
// (a glitching sensor, e.g. ±32767 counts) is discarded like a SYN_DROPPED:
// the mouse is left out around it and shows `dropped`.
//
// Steps are delivered through the callback passed to push()/finish(); the
// Step reference is only valid during the call (its vectors are reused).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"

namespace odomice {

enum class Method { twist, paper };
const char* to_string(Method method) noexcept;
// "twist" or "paper" (the inverse of to_string); anything else is
// invalid_argument naming the accepted words.
Result<Method> parse_method(std::string_view text);

inline constexpr double kDefaultPeriodS = 0.010;
inline constexpr double kMinPeriodS = 0.001;
inline constexpr double kMaxPeriodS = 0.100;

struct EstimatorOptions {
  double period_s = kDefaultPeriodS;  // step length, 1–100 ms
  Method method = Method::twist;
  bool reject_outliers = true;

  // Outlier threshold of a step whose median sensor displacement is l:
  //   outlier_fraction · l + g · (outlier_min_counts / c_min + 4 · σ(l)),
  //   σ(l) = count_noise_m_per_sqrt_m · sqrt(l · 1 m), g below.
  //  - outlier_min_counts: quantisation. Each cumulative count is within 1
  //    count per axis of the truth at a step boundary, so a healthy mouse's
  //    step displacement is within 2 counts per axis (2.8 counts in length);
  //    3 counts of the coarsest fitted mouse cover it.
  //  - outlier_fraction: resolutions of healthy, calibrated mice still differ
  //    by a few per cent (surface, height; paper Tables 1 and 3 vary by
  //    ±3 %): disagreement below 5 % of the motion is not a fault.
  //  - count noise: optical sensors' error grows like a random walk with the
  //    path (std-dev per axis σ after a path L: c·sqrt(L), c = 0.5 mm/√m
  //    here, the simulator's healthy mice); 4σ of a 2-D residual is exceeded
  //    by chance in 0.03 % of steps.
  // The comparison uses the residual of each mouse against the fit of the
  // OTHERS (a deleted residual), which a bad mouse cannot pull toward itself;
  // the others' fit extrapolated to the mouse adds their quantisation and
  // noise, so those terms are scaled by g = sqrt(1 + 1/k' + |m_j − m̄'|² /
  // Σ'|m − m̄'|²), the std-dev of a deleted residual in units of one mouse's
  // error (Step::threshold_m is the value with g = 1). Counts whose timing is
  // unsure (the count rate changed inside a report, e.g. starting from rest)
  // add to it: they may lie on either side of a step boundary.
  // The same test runs on each mouse's displacement summed over the last
  // outlier_window_s (l and the path then are the window's): sums obey the
  // rigid model exactly and quantisation does not add up, so a scale fault
  // hidden below quantisation in short or slow steps still shows (0: off).
  double outlier_min_counts = 3.0;
  double outlier_fraction = 0.05;
  double count_noise_m_per_sqrt_m = 5e-4;
  double outlier_window_s = 0.5;
  // How late (beyond its report period) a mouse's frame may arrive and still
  // count in the step it belongs to: a step closes this long after every
  // mouse could have reported for it. Recordings and the simulator are in
  // time order, so the default only absorbs stamp jitter; a live source reads
  // mice in rounds and may hand a frame over after a later one of another
  // mouse — live tracking uses kLiveReorderWindowS (latency for correctness).
  double reorder_window_s = 0.0005;
  // > 0: every mouse's tracking speed limit, m/s, instead of the
  // calibration's max_speed_mps (the CLI's --max-sensor-speed).
  double max_sensor_speed_mps = 0.0;
};

inline constexpr double kLiveReorderWindowS = 0.005;

// When no mouse can be trusted, the last twist goes on for at most this long.
inline constexpr double kCoastS = 0.5;

// Health timing (docs/design.md#mouse-health).
inline constexpr double kSilentAfterS = 0.3;    // no counts for this long ...
inline constexpr double kSilentCounts = 10.0;   // ... while it should have moved this many
inline constexpr double kDroppedHealthS = 1.0;  // a dropped marker shows this long
// Lift-off: a mouse that sent nothing while the fit of the mice that moved
// says it should have counted kLiftCounts (a healthy mouse lags its true
// motion by under one count per axis: it reports every whole count) and that
// has not reported for two of its report periods is left out at once.
inline constexpr double kLiftCounts = 4.0;
// Saturation: from this fraction of its max_speed_mps a sensor is left out
// (real sensors start to under-read a little below their rated limit).
inline constexpr double kSaturationFraction = 0.9;
// Noise: the median, over the last ~kNoiseWindowS of its moving steps, of a
// mouse's deleted residual (against the fit of the other trusted mice) is
// kNoisyRatio times the others' median and above kNoisyMinCounts of its own
// counts (quantisation), without a bias; it is trusted again below
// kNoisyClearRatio. The median needs half a window of data.
inline constexpr double kNoiseWindowS = 1.0;
inline constexpr double kNoisyRatio = 3.0;
inline constexpr double kNoisyClearRatio = 2.0;
inline constexpr double kNoisyMinCounts = 3.0;
inline constexpr double kNoisyMaxBias2 = 0.25;  // mean² / mean square: above, a bias, not noise
// No optical mouse tracks faster (fast gaming sensors: 6 m/s; office mice
// ~1 m/s) and no EUROBOT robot drives faster than ~2 m/s. A report's counts
// accrued over at most the time since the mouse's previous report, taken
// as 8.5 ms (one 125 Hz poll) to 50 ms (a USB hiccup; also the bound after
// a silence, when only the last poll's counts are new).
inline constexpr double kMaxSensorSpeedMps = 5.0;

// Health of one mouse at one step. The numeric values are stable (appended
// only); when several apply, the step reports the most severe:
// removed > dropped > silent > saturated > noisy > outlier > ok.
enum class MouseHealth : std::uint8_t {
  ok,
  outlier,    // rejected by leave-one-out in this step
  silent,     // lifted: no counts although the others say it moved
  dropped,    // the kernel dropped events recently (SYN_DROPPED)
  removed,    // the device is unplugged
  saturated,  // its sensor moved faster than it can track (max_speed_mps)
  noisy,      // its residual stays well above the other mice's (wrong height?)
};
const char* to_string(MouseHealth health) noexcept;
// One plain sentence for a tooltip or a log: what the state means for the
// user and what to check.
const char* explain(MouseHealth health) noexcept;
// Whether the state leaves the mouse out of the step's fit (all but ok).
inline bool excluded(MouseHealth health) noexcept { return health != MouseHealth::ok; }

struct Step {
  double t_s = 0.0;       // end of the step, on the stream's clock
  Pose2 pose;             // world pose at t_s
  StepTwist twist;        // fitted body twist over the step
  double duration_s = 0.0;
  double threshold_m = 0.0;             // outlier threshold used for this step
  std::vector<double> residual_m;       // per calibrated mouse: |d_i − (V + Ω J m_i)|
  std::vector<std::uint8_t> outlier;    // per calibrated mouse: 1 when rejected
  std::vector<MouseHealth> health;      // per calibrated mouse
  // Per calibrated mouse: 1 when its displacement was a measurement of the
  // step (present, not removed/dropped/silent/saturated/noisy) — also when it
  // sent nothing, which means it did not move. An outlier is active and rejected.
  std::vector<std::uint8_t> active;
  // Per calibrated mouse: the speed of its sensor over the surface that the
  // step's twist implies, m/s (compare with MouseModel::max_speed_mps).
  std::vector<double> sensor_speed_mps;
  std::size_t fitted_mice = 0;          // mice the final fit used
  // No mouse was trustworthy in this step (all lifted, saturated, removed):
  // the twist continues the last fitted one (for at most kCoastS, then the
  // robot is taken as still). The pose is a guess here; say so.
  bool coasted = false;
  // The steps before this one were refitted (a mouse was found lifted since
  // its last report): `pose` includes a correction of the past, up to a few
  // steps' motion of that mouse's share.
  bool corrected = false;
};

using StepCallback = std::function<void(const Step&)>;

class Estimator {
 public:
  // `device_to_mouse` maps Frame::device to an index into `mice` (or -1 to
  // ignore the device), as returned by match_devices().
  Estimator(std::vector<MouseModel> mice, std::vector<int> device_to_mouse,
            EstimatorOptions options = {});
  ~Estimator();
  Estimator(Estimator&&) noexcept;
  // A copy continues exactly as the original would (a checkpoint to resume
  // from: the GUI's backward seek restores one instead of re-running).
  Estimator(const Estimator& other);
  Estimator& operator=(const Estimator& other);
  Estimator& operator=(Estimator&&) noexcept;

  // Frames must come in non-decreasing time order. Completed steps are
  // passed to `on_step` before push() returns.
  void push(const Frame& frame, const StepCallback& on_step);

  // Ends the stream: emits the remaining steps up to the last frame's time.
  void finish(const StepCallback& on_step);

  // Tells the estimator the stream's clock reached `t_us` without frames
  // (a live source whose mice are still): closes the steps that are due.
  void advance(std::int64_t t_us, const StepCallback& on_step);

  Pose2 pose() const noexcept;
  void reset_pose(const Pose2& pose = {});

  // The newest pose, including every frame pushed so far, for a consumer
  // that wants it at once (a robot's controller): pose() — the last closed
  // step — composed with ONE twist fitted to the counts still pending (the
  // steps not closed yet), each mouse's counts extrapolated at its current
  // count rate from its latest report to the newest frame's stamp (at most
  // one report period: a mouse that sends nothing did not move), over the
  // mice the last step trusted (not removed, dropped, silent or outlier).
  // PROVISIONAL: it is not cut at common step boundaries, has no outlier
  // test of its own, and is never fed back: the time-aligned step poses
  // delivered through the callback replace it. t_s is the newest frame's
  // stamp (0 and pose() before the first frame). O(k + pending frames), no
  // allocation; call it from the thread that pushes.
  TimedPose provisional_pose() const noexcept;

  const std::vector<MouseModel>& mice() const noexcept;
  const EstimatorOptions& options() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// --- The two per-step fits, exposed for tests and benchmarks. ---------------

// Twist fit: sensor positions m_i (robot frame) and their displacements d_i
// over one step, optional weights; returns (V, Ω) minimising
// Σ w_i |d_i − (V + Ω J m_i)|². `weights` may be null (all 1). Degenerate
// input: with fewer than 2 distinct positions (or k = 1) Ω = 0 and V is the
// weighted mean displacement; with no weight at all, the zero twist.
StepTwist fit_twist(const Vec2* positions_m, const Vec2* displacements_m,
                    const double* weights, std::size_t k) noexcept;

// Lu–Milios point-pair fit of paper Eq. 3–5: rotation ω and translation T
// with Q_i ≈ R(ω) P_i + T (least squares, unweighted). k = 1: ω = 0,
// T = Q − P; k = 0: identity.
struct RigidTransform2 {
  double omega_rad = 0.0;
  Vec2 t_m;
};
RigidTransform2 fit_point_pairs(const Vec2* p, const Vec2* q, std::size_t k) noexcept;

}  // namespace odomice
