// SPDX-License-Identifier: MIT
// synthetic_mice.hpp — frames generated analytically from a known constant
// twist, for the estimator's stream tests: mice at known positions and
// polling phases, exact integer counts with the remainder carried, and a
// hook to drop frames (lifted mouse, lost events).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "odomice/estimator.hpp"

namespace odomice::test {

constexpr std::int64_t kStartUs = 1'000'000;   // first poll
constexpr double kIdleS = 0.2;                  // still before and after the motion

struct SynthMouse {
  MouseModel model;
  double poll_hz = 125.0;
  double phase = 0.0;       // fraction of a period
  double scale = 1.0;       // faulty: counts multiplied
};

// Three mice like the paper's Table 1, per-axis resolutions, at 125 / 500 /
// 1000 Hz and different polling phases.
inline std::vector<SynthMouse> three_mice() {
  std::vector<SynthMouse> v(3);
  v[0].model.theta_rad = 3.1363567;
  v[0].model.position_m = {0.0782, -0.1294};
  v[0].model.counts_per_m = {63300.0, 64200.0};
  v[0].poll_hz = 125;
  v[0].phase = 0.1;
  v[1].model.theta_rad = 3.1346113;
  v[1].model.position_m = {-0.0803, -0.1298};
  v[1].model.counts_per_m = {67400.0, 66300.0};
  v[1].poll_hz = 500;
  v[1].phase = 0.77;
  v[2].model.theta_rad = 3.1381020;
  v[2].model.position_m = {-0.0846, 0.1910};
  v[2].model.counts_per_m = {67000.0, 68200.0};
  v[2].poll_hz = 1000;
  v[2].phase = 0.4;
  return v;
}

struct Synth {
  std::vector<Frame> frames;  // time ordered
  Pose2 truth;                // final pose
  std::int64_t t_end_us = 0;
};

// Constant body twist `rate` (per second) for `motion_s`, between idles.
// Mouse i is polled at kStartUs + (phase + k) / poll_hz; each report holds
// the rounded cumulative counts minus those already sent; no frame when
// nothing changed. `keep(i, t_us)` can drop frames (lifted mouse, lost events).
template <class Keep>
Synth synthesize(const std::vector<SynthMouse>& mice, const StepTwist& rate, double motion_s,
                 Keep keep) {
  Synth s;
  const double t_move = kStartUs * 1e-6 + kIdleS;
  const double t_end = t_move + motion_s + kIdleS;
  s.t_end_us = static_cast<std::int64_t>(t_end * 1e6);
  for (std::size_t i = 0; i < mice.size(); ++i) {
    const SynthMouse& sm = mice[i];
    const Vec2& m = sm.model.position_m;
    const Vec2 vel{rate.vx_m - rate.omega_rad * m.y, rate.vy_m + rate.omega_rad * m.x};
    long sent_x = 0, sent_y = 0;
    for (long k = 0;; ++k) {
      const double t = kStartUs * 1e-6 + (sm.phase + static_cast<double>(k)) / sm.poll_hz;
      if (t > t_end) break;
      const double tau = std::clamp(t - t_move, 0.0, motion_s);
      const Vec2 c = sm.model.counts_for(Vec2{vel.x * tau, vel.y * tau});
      const long cx = std::lround(c.x * sm.scale), cy = std::lround(c.y * sm.scale);
      const auto t_us = static_cast<std::int64_t>(std::llround(t * 1e6));
      if ((cx != sent_x || cy != sent_y) && keep(i, t_us))
        s.frames.push_back(Frame{t_us, static_cast<DeviceIndex>(i), FrameKind::motion,
                                 static_cast<std::int32_t>(cx - sent_x),
                                 static_cast<std::int32_t>(cy - sent_y)});
      sent_x = cx;  // a lost report loses its counts; a lifted mouse sees nothing
      sent_y = cy;
    }
  }
  std::stable_sort(s.frames.begin(), s.frames.end(),
                   [](const Frame& a, const Frame& b) { return a.t_us < b.t_us; });
  s.truth = integrate_se2(Pose2{}, StepTwist{rate.vx_m * motion_s, rate.vy_m * motion_s,
                                             rate.omega_rad * motion_s});
  return s;
}
inline Synth synthesize(const std::vector<SynthMouse>& mice, const StepTwist& rate, double motion_s) {
  return synthesize(mice, rate, motion_s, [](std::size_t, std::int64_t) { return true; });
}

inline std::vector<MouseModel> models(const std::vector<SynthMouse>& mice) {
  std::vector<MouseModel> v;
  for (const auto& m : mice) v.push_back(m.model);
  return v;
}

inline void insert_sorted(std::vector<Frame>& frames, const Frame& f) {
  auto it = std::upper_bound(frames.begin(), frames.end(), f,
                             [](const Frame& a, const Frame& b) { return a.t_us < b.t_us; });
  frames.insert(it, f);
}

struct Tracked {
  Pose2 pose;
  std::vector<Step> steps;  // copies
};

inline Tracked track(const std::vector<SynthMouse>& mice, const std::vector<Frame>& frames,
              EstimatorOptions o, std::vector<int> device_to_mouse = {}) {
  if (device_to_mouse.empty())
    for (std::size_t i = 0; i < mice.size(); ++i) device_to_mouse.push_back(static_cast<int>(i));
  Estimator est(models(mice), device_to_mouse, o);
  Tracked r;
  const StepCallback cb = [&](const Step& s) { r.steps.push_back(s); };
  for (const Frame& f : frames) est.push(f, cb);
  est.finish(cb);
  r.pose = est.pose();
  return r;
}

inline double position_error(const Pose2& a, const Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

}  // namespace odomice::test
