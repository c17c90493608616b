// odomice/estimator.hpp — from a stream of mouse frames to the robot's path.
//
// DESIGN.md §3. Frames (in time order, from any Source) are pushed in; the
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
// Outliers (k >= 3 active mice): the worst residual above a noise-derived
// threshold gets the mouse left out and the step refitted (leave-one-out).
//
// Steps are delivered through the callback passed to push()/finish(); the
// Step reference is only valid during the call (its vectors are reused).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"

namespace odomice {

enum class Method { twist, paper };
const char* to_string(Method method) noexcept;

inline constexpr double kDefaultPeriodS = 0.010;
inline constexpr double kMinPeriodS = 0.001;
inline constexpr double kMaxPeriodS = 0.100;

struct EstimatorOptions {
  double period_s = kDefaultPeriodS;  // step length, 1–100 ms
  Method method = Method::twist;
  bool reject_outliers = true;
};

// Health of one mouse at one step, worst first in priority when several apply.
enum class MouseHealth : std::uint8_t {
  ok,
  outlier,   // rejected by leave-one-out in this step
  silent,    // no counts for a while although the others moved (lifted? unplugged?)
  dropped,   // the kernel dropped events recently (SYN_DROPPED)
  removed,   // the device is unplugged
};
const char* to_string(MouseHealth health) noexcept;

struct Step {
  double t_s = 0.0;       // end of the step, on the stream's clock
  Pose2 pose;             // world pose at t_s
  StepTwist twist;        // fitted body twist over the step
  double duration_s = 0.0;
  double threshold_m = 0.0;             // outlier threshold used for this step
  std::vector<double> residual_m;       // per calibrated mouse: |d_i − (V + Ω J m_i)|
  std::vector<std::uint8_t> outlier;    // per calibrated mouse: 1 when rejected
  std::vector<MouseHealth> health;      // per calibrated mouse
  std::vector<std::uint8_t> active;     // per calibrated mouse: 1 when it reported in the step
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
  Estimator& operator=(Estimator&&) noexcept;

  // Frames must come in non-decreasing time order. Completed steps are
  // passed to `on_step` before push() returns.
  void push(const Frame& frame, const StepCallback& on_step);

  // Ends the stream: emits the remaining steps up to the last frame's time.
  void finish(const StepCallback& on_step);

  Pose2 pose() const noexcept;
  void reset_pose(const Pose2& pose = {});

  const std::vector<MouseModel>& mice() const noexcept;
  const EstimatorOptions& options() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// --- The two per-step fits, exposed for tests and benchmarks. ---------------

// Twist fit: sensor positions m_i (robot frame) and their displacements d_i
// over one step, optional weights; returns (V, Ω) minimising
// Σ w_i |d_i − (V + Ω J m_i)|². Requires k >= 2 distinct positions.
StepTwist fit_twist(const Vec2* positions_m, const Vec2* displacements_m,
                    const double* weights, std::size_t k) noexcept;

// Lu–Milios point-pair fit of paper Eq. 3–5: rotation ω and translation T
// with Q_i ≈ R(ω) P_i + T.
struct RigidTransform2 {
  double omega_rad = 0.0;
  Vec2 t_m;
};
RigidTransform2 fit_point_pairs(const Vec2* p, const Vec2* q, std::size_t k) noexcept;

}  // namespace odomice
