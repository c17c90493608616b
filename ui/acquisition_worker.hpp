// AcquisitionWorker: the acquisition thread. It owns the Source, the
// Estimator and (while recording) the RecordingWriter; every frame read is
// pushed to the estimator and the recorder on this thread, in order, so no
// frame is ever dropped between reader and estimator. Results go into the
// StepBuffer, which the GUI drains on its own timer (PulseView's acquisition
// thread feeding one callback; PlotJuggler's producer filling its buffer).
//
// Pacing (sources that are not real-time): the stream is read with a
// PacedReader up to "now" in stream time = anchor + wall time × speed;
// speed <= 0 reads as fast as possible. seek(t): forward, it reads unpaced
// up to t; backward, it restores the newest estimator checkpoint at or
// before t (one every kCheckpointS of stream time), takes the frames from
// its FrameLog from there (every frame read so far, in memory) and reads
// unpaced up to t; the batch tells the owner to truncate its history to the
// checkpoint's steps. At the end of the stream the thread waits for a seek
// (or stop) instead of exiting. Live sources are read as they come
// (speed/pause ignored) into a live Tracker, as `odomice track` does live:
// the live reorder window and the live idle rule (odomice/tracker.hpp). Their loss counters
// (OpenedSource::live_counters) travel with every batch.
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
#include "odomice/tracker.hpp"
#include "frame_log.hpp"
#include "source_factory.hpp"
#include "step_buffer.hpp"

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
  void run_paced();
  void run_real_time();
  struct Checkpoint {
    std::int64_t done_us = -1;  // every frame at or before this was pushed
    std::size_t log_pos = 0;    // frames taken from the log / the source so far
    std::size_t steps = 0;      // steps emitted so far
    std::size_t resets = 0;     // pose resets applied so far
    std::int64_t first_us = -1;
    Tracker::Checkpoint tracker;
  };
  void on_step(const Step& step) override;  // into batch_
  // Records, applies a pending pose reset and pushes `frames` (read at `read_at`).
  void process(const Frame* frames, std::size_t n, StepBatch& local, Tracker::WallClock::time_point read_at);
  void publish(StepBatch& local);
  bool wait_for(std::chrono::milliseconds ms);  // false when stopping

  std::unique_ptr<Source> source_;
  std::vector<int> device_to_mouse_;
  std::vector<DeviceInfo> devices_;
  Tracker tracker_;
  StepBatch* batch_ = nullptr;  // the batch the thread fills (its own)
  std::size_t mouse_count_;
  bool real_time_;
  StepBuffer buffer_;
  std::int64_t fast_forward_until_us_;
  std::int64_t first_us_ = -1;
  std::function<LiveCounters()> live_counters_;
  std::size_t emitted_ = 0, resets_ = 0;  // steps emitted, pose resets done
  FrameLog log_;
  std::vector<Checkpoint> checkpoints_;    // by done_us (acquisition thread only)
  std::atomic<std::size_t> checkpoint_count_{0};
  static constexpr std::int64_t kNoSeek = INT64_MIN;
  std::atomic<std::int64_t> seek_request_us_{kNoSeek};

  std::thread thread_;
  std::mutex control_mutex_;
  std::condition_variable control_cv_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_;
  std::atomic<double> speed_;
  std::atomic<bool> reanchor_{true};
  std::atomic<bool> reset_pose_{false};

  mutable std::mutex recorder_mutex_;
  std::unique_ptr<RecordingWriter> recorder_;

  static std::atomic<int> alive_;
};

}  // namespace odomice::ui
