// SPDX-License-Identifier: GPL-3.0-or-later
// StepBatch: what the acquisition thread hands to the GUI thread in one go —
// the estimator's steps (flattened: per-mouse values in mouse-major rows of
// `mouse_count`), per-mouse frame activity, and the stream's progress.
// Plain data, no Qt: filled under StepBuffer's mutex, swapped out whole.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/pose.hpp"
#include "model/source_opening.hpp"

namespace odomice::ui {

struct StepRow {
  double t_s = 0.0;
  Pose2 pose;
  StepTwist twist;
  double duration_s = 0.0;
  double threshold_m = 0.0;
  bool coasted = false;  // no mouse trusted: the pose continued the last motion
};

struct StepBatch {
  std::size_t mouse_count = 0;
  std::vector<StepRow> steps;
  std::vector<double> residual_m;       // steps.size() × mouse_count
  std::vector<MouseHealth> health;      // steps.size() × mouse_count
  std::vector<std::uint8_t> outlier;    // steps.size() × mouse_count
  std::vector<double> sensor_speed_mps; // steps.size() × mouse_count
  // Per calibrated mouse, over the frames read since the previous batch.
  std::vector<std::uint64_t> frames;
  std::vector<double> abs_counts;       // Σ |dx| + |dy|
  std::uint64_t frames_total = 0;       // every frame read (all devices), this batch
  std::int64_t stream_us = -1;          // time of the last frame read (-1: none yet)
  std::int64_t first_us = -1;           // time of the first frame of the stream
  bool finished = false;                // the source ended and the estimator flushed
  // Pose resets. The producer marks its round's one reset in reset_at: steps
  // from this index on follow it (== steps.size(): a reset no step followed
  // yet). merge() folds every reset into resets_at (ascending, same meaning),
  // so a drained batch carries all of them, however many rounds it holds.
  long reset_at = -1;
  std::vector<long> resets_at;
  // The run's step index of steps[0], and the pose resets of the run before
  // this batch's own (kept by the consumer's side: StepBuffer and merge()).
  // A backward seek that resumed from a checkpoint sets truncate_to: the run
  // keeps its first truncate_to steps and truncate_resets pose resets, then
  // these steps follow.
  std::size_t first_step = 0;
  std::size_t first_resets = 0;
  long truncate_to = -1;
  std::size_t truncate_resets = 0;
  std::vector<std::string> errors;      // one line each, for the status bar
  std::optional<LiveCounters> live;     // live sources: the reader's counters (totals so far)

  explicit StepBatch(std::size_t mice = 0) { reset(mice); }

  void reset(std::size_t mice) {
    mouse_count = mice;
    steps.clear();
    residual_m.clear();
    health.clear();
    outlier.clear();
    sensor_speed_mps.clear();
    frames.assign(mice, 0);
    abs_counts.assign(mice, 0.0);
    frames_total = 0;
    finished = false;
    reset_at = -1;
    resets_at.clear();
    first_resets = 0;
    truncate_to = -1;
    truncate_resets = 0;
    errors.clear();
    live.reset();
  }

  // Every reset of this batch, ascending (resets_at and a producer's reset_at).
  std::vector<long> reset_positions() const {
    std::vector<long> all = resets_at;
    if (reset_at >= 0) all.insert(std::upper_bound(all.begin(), all.end(), reset_at), reset_at);
    return all;
  }

  // Appends `more` (produced later) to this batch.
  void merge(const StepBatch& more) {
    resets_at = reset_positions();
    reset_at = -1;
    if (steps.empty() && resets_at.empty() && truncate_to < 0) first_step = more.first_step;
    if (more.truncate_to >= 0) {
      // Undo this batch's steps from run index more.truncate_to on.
      const long kept = std::clamp(more.truncate_to - long(first_step), 0L, long(steps.size()));
      steps.resize(std::size_t(kept));
      residual_m.resize(std::size_t(kept) * mouse_count);
      health.resize(std::size_t(kept) * mouse_count);
      outlier.resize(std::size_t(kept) * mouse_count);
      sensor_speed_mps.resize(std::size_t(kept) * mouse_count);
      // The checkpoint holds the resets before step `kept` for sure, one
      // exactly at it only if it was taken after that reset: its reset count
      // says which (dropping such a reset left the path unrestarted while
      // the estimator had been reset).
      const long included = long(more.truncate_resets) - long(first_resets);
      resets_at.erase(std::upper_bound(resets_at.begin(), resets_at.end(), kept), resets_at.end());
      if (long(resets_at.size()) > included) resets_at.resize(std::size_t(std::max(included, 0L)));
      // Steps before this batch are undone too (or resets at its start): pass
      // it on; the consumer's truncate() restores a reset at the cut itself.
      if (more.truncate_to <= long(first_step)) {
        truncate_to = more.truncate_to;
        truncate_resets = more.truncate_resets;
        first_step = std::size_t(more.truncate_to);
        first_resets = more.truncate_resets;
        resets_at.clear();
      }
    }
    for (const long at : more.reset_positions()) resets_at.push_back(long(steps.size()) + at);
    // Hand-made batches (tests, benchmarks) may leave the speeds out: pad
    // with 0 so every step's speeds stay at their step.
    sensor_speed_mps.resize(steps.size() * mouse_count);
    sensor_speed_mps.insert(sensor_speed_mps.end(), more.sensor_speed_mps.begin(), more.sensor_speed_mps.end());
    sensor_speed_mps.resize((steps.size() + more.steps.size()) * mouse_count);
    steps.insert(steps.end(), more.steps.begin(), more.steps.end());
    residual_m.insert(residual_m.end(), more.residual_m.begin(), more.residual_m.end());
    health.insert(health.end(), more.health.begin(), more.health.end());
    outlier.insert(outlier.end(), more.outlier.begin(), more.outlier.end());
    for (std::size_t i = 0; i < mouse_count && i < more.frames.size(); ++i) {
      frames[i] += more.frames[i];
      abs_counts[i] += more.abs_counts[i];
    }
    frames_total += more.frames_total;
    if (more.stream_us >= 0) stream_us = more.stream_us;
    if (first_us < 0) first_us = more.first_us;
    finished = finished || more.finished;
    errors.insert(errors.end(), more.errors.begin(), more.errors.end());
    if (more.live) live = more.live;  // totals: the newest wins
  }

  void append(const Step& step) {
    steps.push_back({step.t_s, step.pose, step.twist, step.duration_s, step.threshold_m, step.coasted});
    for (std::size_t i = 0; i < mouse_count; ++i) {
      residual_m.push_back(i < step.residual_m.size() ? step.residual_m[i] : 0.0);
      health.push_back(i < step.health.size() ? step.health[i] : MouseHealth::ok);
      outlier.push_back(i < step.outlier.size() ? step.outlier[i] : 0);
      sensor_speed_mps.push_back(i < step.sensor_speed_mps.size() ? step.sensor_speed_mps[i] : 0.0);
    }
  }
};

}  // namespace odomice::ui
