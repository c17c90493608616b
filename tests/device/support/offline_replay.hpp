// SPDX-License-Identifier: MIT
// offline_replay.hpp — the estimator rerun offline on exactly the frames a
// live command had, in the order it had them, to check what it served or
// printed against.
//
// Why: under umockdev each fake mouse's events file is replayed by its own
// thread, and under load those threads drift apart by more than the live
// estimator's reorder window (one report period + kLiveReorderWindowS): a
// frame then reaches the estimator after a step it belongs to closed, its
// counts land in the next open step, and the pose ends a few mm off the
// push — which no kernel does. The stamps themselves are the events file's
// as umockdev parses it (tst_live_cli checks them), so the frames and their
// order are all the input there is (with live track's wall-clock advances:
// its ODOMICE_LIVE_TRACE): the live estimate must equal the estimator on
// them to rounding, whatever the drift. Options are the live commands'
// (10 ms steps, twist, outliers on, kLiveReorderWindowS).
#pragma once

#include <QFile>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "odomice/calibration_file.hpp"
#include "odomice/estimator.hpp"
#include "odomice/frame.hpp"
#include "odomice/mouse_model.hpp"

namespace odomice::test {

struct ReplayedStep {
  double t_s = 0.0;
  Pose2 pose;
};

inline EstimatorOptions live_estimator_options() {
  EstimatorOptions o;
  o.reorder_window_s = kLiveReorderWindowS;
  return o;
}

// Every step of the estimator over `frames` pushed in the given order, then
// finish(). Empty (and `error` set) when the calibration or the match fails.
inline std::vector<ReplayedStep> replay_frames(const QString& calibration_path,
                                               const std::vector<DeviceInfo>& devices,
                                               const std::vector<Frame>& frames, std::string* error = nullptr,
                                               const EstimatorOptions& options = live_estimator_options()) {
  std::vector<ReplayedStep> steps;
  auto calibration = load_calibration(calibration_path.toStdString());
  if (!calibration) {
    if (error) *error = calibration.error().message;
    return steps;
  }
  auto device_to_mouse = match_devices(*calibration, devices);
  if (!device_to_mouse) {
    if (error) *error = device_to_mouse.error().message;
    return steps;
  }
  Estimator estimator(calibration->mice, *device_to_mouse, options);
  const StepCallback on_step = [&steps](const Step& s) { steps.push_back({s.t_s, s.pose}); };
  for (const Frame& f : frames) estimator.push(f, on_step);
  estimator.finish(on_step);
  return steps;
}

// A live `odomice track` run's ODOMICE_LIVE_TRACE file (app/cli/live_trace.hpp)
// redone: every push / advance / finish in its order, so the steps are
// those the live run computed, to rounding.
struct TraceReplay {
  std::vector<DeviceInfo> devices;
  std::vector<Frame> frames;  // the pushed frames, in order
  std::vector<ReplayedStep> steps;
  bool finished = false;      // the trace ends with `finish`
  // The estimator's clock (µs: the newest of every stamp and advance so
  // far) at the first advance after the last push, when live track had read
  // every frame. Later than the last stamp when umockdev delivered frames
  // late: a stall of every mouse looks like standing still, the wall-clock
  // advances closed steps meanwhile, and the late counts land in the steps
  // open when they arrive. 0 without frames.
  std::int64_t all_read_us = 0;
  std::string error;          // set when the file, a line or the match is bad
};

inline TraceReplay replay_trace(const QString& calibration_path, const QString& trace_path) {
  TraceReplay r;
  QFile f(trace_path);
  if (!f.open(QIODevice::ReadOnly)) {
    r.error = trace_path.toStdString() + ": cannot read";
    return r;
  }
  struct Op {
    char kind;  // 'p' push, 'a' advance, 'f' finish
    Frame frame;
    std::int64_t t_us = 0;
  };
  std::vector<Op> ops;
  for (const QByteArray& raw : f.readAll().split('\n')) {
    const QStringList w = QString::fromUtf8(raw).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (w.isEmpty() || w[0].startsWith(QLatin1Char('#'))) continue;
    if (w[0] == QStringLiteral("device") && w.size() == 4) {
      DeviceInfo d;
      d.port = w[2] == QStringLiteral("-") ? std::string() : w[2].toStdString();
      d.node = w[3] == QStringLiteral("-") ? std::string() : w[3].toStdString();
      r.devices.push_back(d);
    } else if (w[0] == QStringLiteral("push") && w.size() == 6) {
      Op op{'p', {}, 0};
      op.frame.t_us = w[1].toLongLong();
      op.frame.device = static_cast<DeviceIndex>(w[2].toUInt());
      op.frame.kind = FrameKind::motion;
      for (FrameKind k : {FrameKind::dropped, FrameKind::device_added, FrameKind::device_removed})
        if (w[3] == QLatin1String(to_string(k))) op.frame.kind = k;
      op.frame.dx = w[4].toInt();
      op.frame.dy = w[5].toInt();
      r.frames.push_back(op.frame);
      ops.push_back(op);
    } else if (w[0] == QStringLiteral("advance") && w.size() == 2) {
      ops.push_back(Op{'a', {}, w[1].toLongLong()});
    } else if (w[0] == QStringLiteral("finish") && w.size() == 1) {
      ops.push_back(Op{'f', {}, 0});
    } else {
      r.error = "bad trace line: " + raw.toStdString();
      return r;
    }
  }
  auto calibration = load_calibration(calibration_path.toStdString());
  if (!calibration) {
    r.error = calibration.error().message;
    return r;
  }
  auto device_to_mouse = match_devices(*calibration, r.devices);
  if (!device_to_mouse) {
    r.error = device_to_mouse.error().message;
    return r;
  }
  std::size_t last_push = ops.size();
  for (std::size_t i = 0; i < ops.size(); ++i)
    if (ops[i].kind == 'p') last_push = i;
  for (std::size_t i = 0; i < ops.size() && last_push < ops.size(); ++i) {
    r.all_read_us = std::max(r.all_read_us, ops[i].kind == 'p' ? ops[i].frame.t_us : ops[i].t_us);
    if (i > last_push && ops[i].kind == 'a') break;
  }
  Estimator estimator(calibration->mice, *device_to_mouse, live_estimator_options());
  const StepCallback on_step = [&r](const Step& s) { r.steps.push_back({s.t_s, s.pose}); };
  for (const Op& op : ops) {
    if (op.kind == 'p') estimator.push(op.frame, on_step);
    else if (op.kind == 'a') estimator.advance(op.t_us, on_step);
    else {
      estimator.finish(on_step);
      r.finished = true;
    }
  }
  return r;
}

// The same frames in stamp order (stable: one mouse's frames keep theirs):
// what a drift-free delivery would have given.
inline std::vector<Frame> sorted_by_stamp(std::vector<Frame> frames) {
  std::stable_sort(frames.begin(), frames.end(), [](const Frame& a, const Frame& b) { return a.t_us < b.t_us; });
  return frames;
}

// How far behind the newest stamp already delivered the latest-delivered
// frame was (0 when the frames came in stamp order), in µs. Beyond one
// report period + the reorder window (8 + 5 ms here) a frame misses its step.
// The push's own stamps give 31.7 ms (umockdev reads 4 of each mouse's
// stamps back in time: tst_live_cli); more is the replay threads' drift.
inline std::int64_t max_lateness_us(const std::vector<Frame>& frames) {
  std::int64_t newest = 0, worst = 0;
  bool any = false;
  for (const Frame& f : frames) {
    if (any) worst = std::max(worst, newest - f.t_us);
    newest = any ? std::max(newest, f.t_us) : f.t_us;
    any = true;
  }
  return worst;
}

// The loose bound of a live pose against the push's truth (0.3 m straight
// ahead). The tight checks are elsewhere: the frames are the injected ones
// (counts and sums exact), the live pose is the estimator's on them in
// arrival order (to rounding), and the same frames in stamp order end on the
// push to 1e-9. What is left between the live pose and the truth is
// umockdev's delivery order alone: each replay thread sleeps every gap of
// its file, its wake-up delays add up, and a mouse falls behind the others
// — unbounded in principle. A mouse lagging a distance D = v·L behind makes
// the fit see the mice disagree by D, a false rotation of the order of
// D / 0.2 m (the mice are 0.2 m apart) that the late burst does not undo
// (it is rejected as an outlier). Seen on 2 cores at load 7 (20 runs of
// tst_remote_live): up to 23 mm and 0.184 rad, frames up to 284 ms late.
// 75 mm / 0.5 rad is about 3x that, and still half the smallest gross fault
// a straight push shows (a resolution read twice: 0.15 m; a mirrored or
// swapped axis: 0.3 m or more).
inline constexpr double kLivePushBoundM = 0.075;
inline constexpr double kLivePushBoundRad = 0.5;
inline constexpr double kPushLengthM = 0.3;

// Largest |Δx|, |Δy|, |Δφ| between two poses.
inline double pose_distance(const Pose2& a, const Pose2& b) {
  return std::max({std::abs(a.x_m - b.x_m), std::abs(a.y_m - b.y_m), std::abs(a.phi_rad - b.phi_rad)});
}

}  // namespace odomice::test
