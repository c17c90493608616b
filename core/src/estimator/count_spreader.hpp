// SPDX-License-Identifier: MIT
// count_spreader.hpp — one mouse's counts as a cumulative function of time.
//
// Each frame's counts are spread linearly over the interval (begin, end] in
// which they accrued; cutting at a step boundary s takes the part of every
// interval before s. Intervals of one mouse never overlap and arrive in time
// order, so only the oldest pending one can be partly consumed: cutting is
// O(frames + steps), and the counts are conserved exactly (fractions of an
// interval telescope to 1). A zero-length interval is a point mass at `end`
// (the paper's method: a frame belongs to the step containing its stamp).
#pragma once

#include <cstddef>
#include <vector>

namespace odomice::est {

class CountSpreader {
 public:
  // Interval times in µs (double: step boundaries need not be whole µs).
  // `unsure_counts`: how many of the counts may not have accrued uniformly
  // over the interval (the count rate changed at an unknown time inside it,
  // e.g. the motion started or stopped): where a cut falls inside the
  // interval, that many counts may be on the wrong side of it.
  void add(double begin_us, double end_us, double dx, double dy, double unsure_counts = 0.0) {
    if (size_ == ring_.size()) grow();
    ring_[(head_ + size_) & (ring_.size() - 1)] = Interval{begin_us, end_us, dx, dy, unsure_counts};
    ++size_;
  }

  // Adds to (dx, dy) the counts of the intervals before s_us (already taken
  // parts excluded) and forgets what is fully consumed. `unsure_counts`
  // gets the unsure counts of the intervals straddling the previous cut and
  // this one (those wholly inside are placed right whatever their profile).
  void take_until(double s_us, double& dx, double& dy, double& unsure_counts) noexcept {
    if (size_ > 0 && consumed_ > 0.0) unsure_counts += ring_[head_].unsure;
    while (size_ > 0) {
      const Interval& iv = ring_[head_];
      double f;  // fraction of the interval before s
      if (iv.end_us <= s_us) {
        f = 1.0;
      } else if (iv.begin_us >= s_us || iv.end_us <= iv.begin_us) {
        break;  // starts later (or is a point mass later)
      } else {
        f = (s_us - iv.begin_us) / (iv.end_us - iv.begin_us);
      }
      const double take = f - consumed_;
      dx += take * iv.dx;
      dy += take * iv.dy;
      if (f < 1.0) {
        unsure_counts += iv.unsure;
        consumed_ = f;
        break;
      }
      consumed_ = 0.0;
      head_ = (head_ + 1) & (ring_.size() - 1);
      --size_;
    }
  }

  std::size_t pending() const noexcept { return size_; }

  // Adds to (dx, dy) every count not taken yet, whatever its time (the
  // provisional pose's input). O(pending intervals).
  void pending_counts(double& dx, double& dy) const noexcept {
    for (std::size_t i = 0; i < size_; ++i) {
      const Interval& iv = ring_[(head_ + i) & (ring_.size() - 1)];
      const double f = i == 0 ? 1.0 - consumed_ : 1.0;
      dx += f * iv.dx;
      dy += f * iv.dy;
    }
  }

 private:
  struct Interval {
    double begin_us, end_us, dx, dy;
    double unsure;
  };
  void grow() {
    // Capacity stays a power of two; grows only while the pending window
    // (latency + one step) holds more frames than ever before.
    std::vector<Interval> bigger(ring_.empty() ? 64 : ring_.size() * 2);
    for (std::size_t i = 0; i < size_; ++i) bigger[i] = ring_[(head_ + i) & (ring_.size() - 1)];
    ring_.swap(bigger);
    head_ = 0;
  }
  std::vector<Interval> ring_;
  std::size_t head_ = 0, size_ = 0;
  double consumed_ = 0.0;  // fraction of ring_[head_] already taken
};

}  // namespace odomice::est
