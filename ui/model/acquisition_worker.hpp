// SPDX-License-Identifier: GPL-3.0-or-later
// AcquisitionWorker: the acquisition thread. It owns the Source, a Tracker
// and the TrackingRun that reads one into the other (odomice/tracker.hpp,
// tracking_run.hpp: the same run as every other program's), and while
// recording the RecordingWriter; every frame read is recorded and pushed on
// this thread, in order, so no frame is ever dropped between reader and
// estimator. The worker is the Tracker's sink: steps and per-mouse activity
// go into a StepBatch, handed to the StepBuffer the GUI drains on its own
// timer (PulseView's acquisition thread feeding one callback; PlotJuggler's
// producer filling its buffer).
//
// Finite sources run seekable: paced at speed (<= 0: as fast as possible),
// paused, seek(t) forward or back through the run's checkpoints (one every
// kCheckpointS of stream time) and frame log; a backward seek's batch tells
// the owner to truncate its history to the checkpoint's steps. At the end
// of the stream the thread waits for a seek (or stop) instead of exiting.
// Live sources are read as they come (speed/pause ignored) into a live
// Tracker: the live reorder window and the live idle rule. Their loss
// counters (OpenedSource::live_counters) travel with every batch.
//
// Thread-safety: every public member may be called from the owner's thread
// while the worker runs. stop() (and the destructor) join the thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "odomice/error.hpp"
#include "odomice/recording.hpp"
#include "odomice/tracking_run.hpp"
#include "model/source_opening.hpp"
#include "model/step_buffer.hpp"

namespace odomice::ui {

struct AcquisitionOptions {
  double speed = 1.0;                 // stream s per wall s; <= 0: as fast as possible
  bool start_paused = false;
  double fast_forward_until_s = -1.0; // read unpaced up to this stream time first
};

class AcquisitionWorker final : private StepSink {
 public:
  AcquisitionWorker(OpenedSource opened, EstimatorOptions estimator, AcquisitionOptions options);
  ~AcquisitionWorker();
  AcquisitionWorker(const AcquisitionWorker&) = delete;
  AcquisitionWorker& operator=(const AcquisitionWorker&) = delete;

  void start();
  void stop();  // idempotent; joins the thread

  StepBuffer& buffer() { return buffer_; }
  bool real_time() const { return real_time_; }

  void set_speed(double speed);
  void set_paused(bool paused);
  bool paused() const { return paused_; }
  void reset_pose();

  static constexpr double kCheckpointS = 10.0;
  // Paced sources: go to stream time t_s (see above). False when a backward
  // seek cannot be served from memory (live source, or the FrameLog is full):
  // the owner then re-opens the source.
  bool seek(double t_s);
  std::size_t checkpoints() const { return checkpoint_count_.load(); }

  // Recording: frames read from now on are written to `path` (libinput
  // record YAML) by the acquisition thread. Errors while writing stop the
  // recording and are reported through the buffer.
  Status start_recording(const std::string& path);
  Status stop_recording();
  bool recording() const;

  // Acquisition threads alive in this process (for leak checks).
  static int threads_alive() { return alive_.load(); }

 private:
  void run();
  // One TrackingRun round into `local` (pose reset, speed and pause first).
  void round(StepBatch& local);
  void on_frame(const Frame& frame) override;  // records, counts: into batch_
  void on_step(const Step& step) override;     // into batch_
  void publish(StepBatch& local);
  bool wait_for(std::chrono::microseconds wait);  // false when stopping

  std::unique_ptr<Source> source_;
  std::vector<int> device_to_mouse_;
  std::vector<DeviceInfo> devices_;
  Tracker tracker_;
  std::unique_ptr<TrackingRun> run_;  // reads source_ into tracker_ (the thread's)
  StepBatch* batch_ = nullptr;        // the batch the thread fills (its own)
  std::size_t mouse_count_;
  bool real_time_;
  StepBuffer buffer_;
  std::function<LiveCounters()> live_counters_;
  // The thread's round state.
  std::chrono::microseconds wait_{0};
  std::size_t round_frames_ = 0;
  bool failed_ = false;
  bool local_ended_ = false;  // `finished` was published for the current end
  // Read by the owner's thread.
  std::atomic<bool> log_full_{false};
  std::atomic<std::size_t> checkpoint_count_{0};
  static constexpr std::int64_t kNoSeek = INT64_MIN;
  std::atomic<std::int64_t> seek_request_us_{kNoSeek};

  std::thread thread_;
  std::mutex control_mutex_;
  std::condition_variable control_cv_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_;
  std::atomic<double> speed_;
  std::atomic<bool> control_changed_{false};  // speed_ / paused_ changed
  std::atomic<bool> reset_pose_{false};

  mutable std::mutex recorder_mutex_;
  std::unique_ptr<RecordingWriter> recorder_;

  static std::atomic<int> alive_;
};

}  // namespace odomice::ui
