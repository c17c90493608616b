// SPDX-License-Identifier: GPL-3.0-or-later
// StepBuffer: the one lock-protected hand-over between the acquisition thread
// (producer) and the GUI thread (consumer, drains on a timer). StepBatch
// (step_batch.hpp) is the plain data that crosses; this is the mutex it
// crosses behind, holding the one batch being filled (not a queue). The
// producer appends under the mutex; the consumer swaps the whole batch out,
// so neither side ever waits longer than an append or a swap (no reader
// call, no file I/O and no estimator work is done under the lock).
#pragma once

#include <mutex>
#include <utility>

#include "model/step_batch.hpp"

namespace odomice::ui {

class StepBuffer {
 public:
  explicit StepBuffer(std::size_t mouse_count) : pending_(mouse_count) {}

  // Producer: runs `fill(batch)` under the lock.
  template <class Fill>
  void produce(Fill&& fill) {
    std::lock_guard lock(mutex_);
    fill(pending_);
  }

  // Consumer: moves everything produced so far into `out` (which is reset).
  void drain(StepBatch& out) {
    out.reset(pending_.mouse_count);
    std::lock_guard lock(mutex_);
    std::swap(out, pending_);
    pending_.stream_us = out.stream_us;
    pending_.first_us = out.first_us;
    pending_.first_step = out.first_step + out.steps.size();
    pending_.first_resets = out.first_resets + out.reset_positions().size();
  }

 private:
  std::mutex mutex_;
  StepBatch pending_;
};

}  // namespace odomice::ui
