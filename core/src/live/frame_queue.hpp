// SPDX-License-Identifier: MIT
// frame_queue.hpp — internal: the bounded, lock-protected hand-over of frames
// from the reader thread to the consumer (a ring buffer, no allocation after
// construction). Full: new frames are counted and lost, old ones kept (they
// are what the consumer reads next; keeping the stream's prefix intact).
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "odomice/frame.hpp"

namespace odomice::live {

class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : ring_(capacity > 0 ? capacity : 1) {}

  // Producer. Returns how many frames did not fit.
  std::size_t push(std::span<const Frame> frames) {
    std::size_t lost = 0;
    {
      std::lock_guard lock(mutex_);
      for (const Frame& f : frames) {
        if (size_ == ring_.size()) {
          ++lost;
          continue;
        }
        ring_[(head_ + size_) % ring_.size()] = f;
        ++size_;
      }
      overflowed_ += lost;
    }
    if (lost != frames.size()) ready_.notify_one();
    return lost;
  }

  // Consumer: waits up to `timeout` for a frame (or close()), then copies
  // as many as fit into `out`.
  std::size_t pop(std::span<Frame> out, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (size_ == 0 && !closed_) ready_.wait_for(lock, timeout, [this] { return size_ > 0 || closed_; });
    const std::size_t n = std::min(out.size(), size_);
    for (std::size_t i = 0; i < n; ++i) out[i] = ring_[(head_ + i) % ring_.size()];
    head_ = (head_ + n) % ring_.size();
    size_ -= n;
    return n;
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

  bool drained_and_closed() const {
    std::lock_guard lock(mutex_);
    return closed_ && size_ == 0;
  }

  std::uint64_t overflowed() const {
    std::lock_guard lock(mutex_);
    return overflowed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<Frame> ring_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t overflowed_ = 0;
  bool closed_ = false;
};

}  // namespace odomice::live
