// SPDX-License-Identifier: GPL-3.0-or-later
// TrackingSession: the GUI thread's side of one tracking run. It opens the
// chosen source (SourceSpec), starts an AcquisitionWorker (the thread that
// owns Source + Estimator), and drains the worker's buffer on a QTimer —
// replots are coalesced to at most one per tick (≤ 30 per second), never one
// per sample (PlotJuggler's updateDataAndReplot), and the GUI thread never
// calls the reader. It knows nothing of widgets: views read its history
// when it emits updated() (PulseView's session must not call the window).
//
// Seek goes forward by reading on (unpaced) to the target; back, the worker
// restores its newest estimator checkpoint before the target (every 10 s of
// stream time), re-reads the frames from memory and the history is cut back
// to that checkpoint — no re-opening, no re-run from the start (which took
// seconds on a 30-min recording). Only when the worker cannot (its frame log
// is full) is the source re-opened and fast-forwarded. A seek back stops a
// recording (its frames would be written twice). Switching sources stops
// and joins the previous worker first.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

#include "model/mouse_activity.hpp"
#include "model/path_decimator.hpp"
#include "model/source_opening.hpp"
#include "model/track_history.hpp"
#include "odomice/error.hpp"

namespace odomice::ui {

class AcquisitionWorker;

// Whether what the views show is current: the source delivers (running), or
// why it does not — the views grey out and say so.
enum class FeedState { running, paused, ended, connection_lost, closed };

class TrackingSession : public QObject {
  Q_OBJECT
 public:
  static constexpr int kRefreshMs = 34;  // ≤ 30 replots per second (1000 / 33 would be 30.3)

  explicit TrackingSession(QObject* parent = nullptr);
  ~TrackingSession() override;

  // Stops the current run and starts `spec`. On error nothing runs, failed()
  // is emitted and the error returned.
  Status open(const SourceSpec& spec);
  // Starts on a source opened elsewhere (tests and benchmarks bring their own
  // Source); `spec` is what seek re-opens and what the title describes.
  void open(OpenedSource opened, const SourceSpec& spec);
  // Shows a finished run without a source: its steps (and the truth when
  // known) as if drained, then finished() — a run computed elsewhere, e.g.
  // the replot benchmark's hour of data.
  void showSteps(std::vector<MouseModel> mice, StepBatch steps, std::vector<TimedPose> truth = {});
  void close();
  bool isOpen() const { return worker_ != nullptr; }

  const SourceSpec& spec() const { return spec_; }
  QString description() const { return description_; }
  QString calibrationLabel() const { return calibration_label_; }
  bool realTime() const { return real_time_; }

  const TrackHistory& history() const { return history_; }
  const MouseActivity& activity() const { return activity_; }
  const std::vector<DeviceInfo>& devices() const { return devices_; }
  const std::vector<int>& deviceToMouse() const { return device_to_mouse_; }
  const std::vector<TimedPose>& truth() const { return truth_; }
  const PathDecimator& truthPath() const { return truth_path_; }  // up to streamTimeS()

  double startTimeS() const { return start_time_s_; }
  // Where the shown time (plots' axis, "t = … s") counts from: recordings and
  // the simulator show their own clock (as the CSV's t_s, and seeks use it);
  // live mice and a robot's stream (CLOCK_MONOTONIC: this machine's uptime,
  // e.g. 6075 s) count from their first frame.
  double timeOriginS() const { return real_time_ ? start_time_s_ : 0.0; }
  double streamTimeS() const { return stream_time_s_; }
  // The stream time the source has reached now, although no frame may have
  // come since streamTimeS(): a running source's clock goes on (live: with
  // the wall clock; a paced replay: at its speed) — what tells a silent
  // mouse's "no data" from its last report. streamTimeS() when not running.
  double clockS() const;
  FeedState feedState() const;
  double endTimeS() const;  // known end (simulator) or the furthest seen
  bool isFinished() const { return finished_; }
  quint64 framesRead() const { return frames_read_; }
  // Live sources: what the reader lost (queue full) or delivered late so far.
  std::optional<LiveCounters> liveCounters() const { return live_counters_; }

  double speed() const { return speed_; }
  bool isPaused() const { return paused_; }
  void setSpeed(double speed);  // <= 0: as fast as possible
  void setPaused(bool paused);
  void seek(double t_s);
  void resetPose();
  // Estimator checkpoints the worker holds (0 without a worker).
  std::size_t checkpointCount() const;
  // false: every seek re-opens the source and re-runs from its start (what
  // seeking did before checkpoints; kept to measure against).
  void setSeekFromCheckpoints(bool on) { seek_from_checkpoints_ = on; }

  Status startRecording(const QString& path);
  Status stopRecording();
  bool isRecording() const;

  void setRefreshInterval(int ms) { timer_.setInterval(ms); }
  // Drains what the worker produced now (the timer does it otherwise).
  void drain();

 signals:
  void sourceChanged();
  void updated();
  void failed(const QString& message);
  void finished();
  void recordingChanged(bool recording);

 private:
  Status start(const SourceSpec& spec, double fast_forward_until_s);
  void start(OpenedSource opened, const SourceSpec& spec, double fast_forward_until_s);
  void resetRun(const std::vector<MouseModel>& mice);
  void take(const StepBatch& batch);

  SourceSpec spec_;
  std::unique_ptr<AcquisitionWorker> worker_;
  QTimer timer_;
  TrackHistory history_;
  MouseActivity activity_;
  std::vector<DeviceInfo> devices_;
  std::vector<int> device_to_mouse_;
  std::vector<TimedPose> truth_;
  std::size_t truth_drawn_ = 0;
  PathDecimator truth_path_{1e-3, 8};
  QString description_, calibration_label_;
  bool real_time_ = false;
  double start_time_s_ = 0.0, stream_time_s_ = 0.0, furthest_s_ = 0.0;
  bool finished_ = false;
  QElapsedTimer since_news_;  // wall time since take() last had something
  quint64 frames_read_ = 0;
  std::optional<LiveCounters> live_counters_;
  double speed_ = 1.0;
  bool paused_ = false;
  bool seek_from_checkpoints_ = true;
};

}  // namespace odomice::ui
