#include "tracking_session.hpp"

namespace odomice::ui {

TrackingSession::TrackingSession(std::unique_ptr<Source> source, std::vector<MouseModel> mice,
                                 std::vector<int> device_to_mouse, QObject* parent)
    : QObject(parent),
      source_(std::move(source)),
      reader_(*source_),
      estimator_(std::move(mice), std::move(device_to_mouse)),
      truth_(source_->truth()) {
  connect(&timer_, &QTimer::timeout, this, &TrackingSession::tick);
  est_x_.append(0.0);
  est_y_.append(0.0);
}

QString TrackingSession::description() const { return QString::fromStdString(source_->description()); }

void TrackingSession::start(int tick_ms) {
  clock_.start();
  timer_.start(tick_ms);
}

void TrackingSession::stop() { timer_.stop(); }

void TrackingSession::advance_to(std::int64_t stream_time_us) {
  frames_.clear();
  if (auto st = reader_.read_until(stream_time_us, frames_); !st) {
    stop();
    emit failed(QString::fromStdString(st.error().message));
    return;
  }
  const StepCallback on_step = [this](const Step& step) {
    est_x_.append(step.pose.x_m);
    est_y_.append(step.pose.y_m);
    stream_time_s_ = step.t_s;
  };
  for (const Frame& f : frames_) estimator_.push(f, on_step);
  if (reader_.at_end()) {
    estimator_.finish(on_step);
    stop();
    emit updated();
    emit finished();
    return;
  }
  if (!frames_.empty()) emit updated();
}

void TrackingSession::tick() {
  if (first_t_us_ < 0) {
    auto t = reader_.peek_time_us();
    if (!t) {
      stop();
      emit failed(QString::fromStdString(t.error().message));
      return;
    }
    if (!*t) return advance_to(0);
    first_t_us_ = **t;
    clock_.restart();
  }
  advance_to(first_t_us_ + clock_.nsecsElapsed() / 1000);
}

}  // namespace odomice::ui
