// SPDX-License-Identifier: GPL-3.0-or-later
#include "tracking_session.hpp"

#include <algorithm>

#include "model/acquisition_worker.hpp"
#include "remote/remote_source.hpp"
#include "odomice/speed_limit.hpp"

namespace odomice::ui {

TrackingSession::TrackingSession(QObject* parent) : QObject(parent) {
  timer_.setInterval(kRefreshMs);
  connect(&timer_, &QTimer::timeout, this, &TrackingSession::drain);
}

TrackingSession::~TrackingSession() { close(); }

void TrackingSession::close() {
  timer_.stop();
  if (!worker_) return;
  const bool was_recording = worker_->recording();
  worker_.reset();  // stops and joins the thread, closes a recording
  if (was_recording) emit recordingChanged(false);
}

Status TrackingSession::open(const SourceSpec& spec) {
  truth_.clear();
  return start(spec, -1.0);
}

void TrackingSession::open(OpenedSource opened, const SourceSpec& spec) {
  close();
  truth_.clear();
  start(std::move(opened), spec, -1.0);
}

Status TrackingSession::start(const SourceSpec& spec, double fast_forward_until_s) {
  close();
  auto opened = open_source(spec);
  if (!opened) {
    emit failed(QString::fromStdString(opened.error().message));
    return std::move(opened).error();
  }
  start(std::move(*opened), spec, fast_forward_until_s);
  return {};
}

void TrackingSession::resetRun(const std::vector<MouseModel>& mice) {
  truth_drawn_ = 0;
  truth_path_.clear();
  // Each mouse with the speed limit the estimator holds it to (the gauge
  // and the table's tooltip compare its sensor speed with it).
  history_.reset(with_speed_limits(mice, spec_.estimator));
  activity_.reset(mice.size());
  start_time_s_ = stream_time_s_ = 0.0;
  finished_ = false;
  frames_read_ = 0;
  live_counters_.reset();
}

void TrackingSession::start(OpenedSource opened, const SourceSpec& spec, double fast_forward_until_s) {
  spec_ = spec;
  description_ = QString::fromStdString(opened.description);
  calibration_label_ = QString::fromStdString(opened.calibration_label);
  real_time_ = opened.real_time;
  devices_ = opened.source->devices();
  device_to_mouse_ = opened.device_to_mouse;
  if (fast_forward_until_s < 0) truth_ = opened.source->truth();
  if (fast_forward_until_s < 0) furthest_s_ = 0.0;
  resetRun(opened.mice);

  AcquisitionOptions options;
  options.speed = speed_;
  options.start_paused = paused_ && !real_time_;
  options.fast_forward_until_s = fast_forward_until_s;
  worker_ = std::make_unique<AcquisitionWorker>(std::move(opened), spec.estimator, options);
  worker_->start();
  timer_.start();
  emit sourceChanged();
}

void TrackingSession::showSteps(std::vector<MouseModel> mice, StepBatch steps, std::vector<TimedPose> truth) {
  close();
  spec_ = SourceSpec{};
  description_ = tr("a finished run");
  calibration_label_.clear();
  real_time_ = false;
  devices_.clear();
  device_to_mouse_.clear();
  truth_ = std::move(truth);
  furthest_s_ = 0.0;
  resetRun(mice);
  emit sourceChanged();
  steps.finished = true;
  take(steps);
}

void TrackingSession::drain() {
  if (!worker_) return;
  StepBatch batch;
  worker_->buffer().drain(batch);
  take(batch);
}

void TrackingSession::take(const StepBatch& batch) {
  for (const auto& message : batch.errors) emit failed(QString::fromStdString(message));
  if (batch.errors.size() && worker_ && !worker_->recording()) emit recordingChanged(false);
  if (batch.live) live_counters_ = batch.live;
  const bool news = !batch.steps.empty() || batch.frames_total > 0 || batch.finished || batch.truncate_to >= 0;
  if (!news) return;
  if (batch.truncate_to >= 0) {
    // A seek back resumed from a checkpoint: keep what the run had there.
    history_.truncate(std::size_t(batch.truncate_to), batch.truncate_resets);
    activity_.reset(history_.mouse_count());  // its report rates are over stream time, which went back
    stream_time_s_ = history_.t_s().empty() ? 0.0 : history_.t_s().back();
  }
  since_news_.start();
  history_.append(batch);
  activity_.add(batch);
  frames_read_ += batch.frames_total;
  if (batch.first_us >= 0 && start_time_s_ == 0.0) start_time_s_ = double(batch.first_us) * 1e-6;
  if (batch.stream_us >= 0) stream_time_s_ = double(batch.stream_us) * 1e-6;
  if (!history_.t_s().empty()) stream_time_s_ = std::max(stream_time_s_, history_.t_s().back());
  furthest_s_ = std::max(furthest_s_, stream_time_s_);
  if (truth_drawn_ > 0 && truth_[truth_drawn_ - 1].t_s > stream_time_s_) {
    // Back in time: the true path up to the new stream time (exact, O(log n)).
    const auto keep = std::size_t(std::upper_bound(truth_.begin(), truth_.begin() + long(truth_drawn_), stream_time_s_,
                                                   [](double t, const TimedPose& p) { return t < p.t_s; }) -
                                  truth_.begin());
    if (keep == 0) {
      truth_path_.clear();
    } else {
      truth_path_.truncate(keep, truth_[keep - 1].pose.x_m, truth_[keep - 1].pose.y_m);
    }
    truth_drawn_ = keep;
  }
  while (truth_drawn_ < truth_.size() && truth_[truth_drawn_].t_s <= stream_time_s_) {
    truth_path_.append(truth_[truth_drawn_].pose.x_m, truth_[truth_drawn_].pose.y_m);
    ++truth_drawn_;
  }
  emit updated();
  if (batch.finished) {
    finished_ = true;
    timer_.stop();
    emit finished();
  }
}

FeedState TrackingSession::feedState() const {
  if (finished_) return FeedState::ended;
  if (!worker_) return history_.t_s().empty() ? FeedState::closed : FeedState::ended;
  if (paused_) return FeedState::paused;
  if (spec_.kind == SourceKind::remote) {
    const auto st = RemoteSource::latest_status();
    if (st && st->ended) return FeedState::ended;
    if (!st || !st->connected) return FeedState::connection_lost;
  }
  return FeedState::running;
}

double TrackingSession::clockS() const {
  if (feedState() != FeedState::running || !since_news_.isValid()) return stream_time_s_;
  const double wall_s = double(since_news_.elapsed()) * 1e-3;
  if (real_time_) return stream_time_s_ + wall_s;
  return speed_ > 0 ? stream_time_s_ + speed_ * wall_s : stream_time_s_;  // flat out: frames never pause
}

double TrackingSession::endTimeS() const {
  if (!truth_.empty()) return std::max(truth_.back().t_s, furthest_s_);
  return furthest_s_;
}

void TrackingSession::setSpeed(double speed) {
  speed_ = speed;
  if (worker_) worker_->set_speed(speed);
}

void TrackingSession::setPaused(bool paused) {
  paused_ = paused;
  if (worker_) worker_->set_paused(paused);
}

void TrackingSession::seek(double t_s) {
  if (real_time_ || !worker_) return;
  t_s = std::max(t_s, 0.0);
  const bool back = t_s < stream_time_s_;
  if (back && worker_->recording()) (void)stopRecording();
  if (!seek_from_checkpoints_ || !worker_->seek(t_s)) {
    (void)start(spec_, t_s);  // re-open and fast-forward from the start
    return;
  }
  if (back && finished_) {
    finished_ = false;
    timer_.start();
  }
}

std::size_t TrackingSession::checkpointCount() const { return worker_ ? worker_->checkpoints() : 0; }

void TrackingSession::resetPose() {
  if (worker_) worker_->reset_pose();
}

Status TrackingSession::startRecording(const QString& path) {
  if (!worker_) return Error{Errc::invalid_argument, "nothing to record: no source is open"};
  auto st = worker_->start_recording(path.toStdString());
  if (!st) {
    emit failed(QString::fromStdString(st.error().message));
    return st;
  }
  emit recordingChanged(true);
  return {};
}

Status TrackingSession::stopRecording() {
  if (!worker_) return {};
  auto st = worker_->stop_recording();
  emit recordingChanged(false);
  if (!st) emit failed(QString::fromStdString(st.error().message));
  return st;
}

bool TrackingSession::isRecording() const { return worker_ && worker_->recording(); }

}  // namespace odomice::ui
