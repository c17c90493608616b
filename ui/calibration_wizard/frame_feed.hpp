// SPDX-License-Identifier: GPL-3.0-or-later
// FrameFeed: frames of one Source handed to the GUI thread on a timer, for
// the calibration wizard. Finite sources (the simulator, a recording) are
// read paced by a PacedReader at `speed` stream seconds per wall second
// (<= 0: all of it at once, inside start()), then `on_end` is called; a live
// source (LiveSource keeps its own reader thread and lock-protected queue)
// is drained without waiting, every tick, until stop(). No maths here.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "odomice/paced_reader.hpp"
#include "odomice/source.hpp"

namespace odomice::ui {

class FrameFeed : public QObject {
 public:
  static constexpr int kTickMs = 30;

  using OnFrames = std::function<void(std::span<const Frame>)>;
  using OnEnd = std::function<void(const Status&)>;

  FrameFeed(std::unique_ptr<Source> source, bool live, double speed, QObject* parent = nullptr);
  ~FrameFeed() override;

  void setOnFrames(OnFrames f) { on_frames_ = std::move(f); }
  void setOnEnd(OnEnd f) { on_end_ = std::move(f); }
  void start();
  void stop();
  bool running() const { return timer_.isActive(); }
  std::vector<DeviceInfo> devices() const { return source_->devices(); }
  Source& source() { return *source_; }

 private:
  void tick();
  void end(const Status& status);

  std::unique_ptr<Source> source_;
  bool live_;
  double speed_;
  std::optional<PacedReader> paced_;
  QTimer timer_;
  QElapsedTimer wall_;
  std::int64_t anchor_us_ = 0;
  std::vector<Frame> buffer_;
  OnFrames on_frames_;
  OnEnd on_end_;
};

}  // namespace odomice::ui
