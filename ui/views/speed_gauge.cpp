// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/speed_gauge.hpp"

#include <QPainter>

#include <algorithm>

#include "tracking_session.hpp"

namespace odomice::ui {

SpeedGauge::SpeedGauge(const TrackingSession* session, QWidget* parent) : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("speed_gauge"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(tr("The sensor nearest its tracking limit: the speed over the floor that the robot's motion\n"
                "gives it (a turn moves the mice far from its centre fastest) against the speed its sensor\n"
                "tracks (calibration max_speed_mps). Orange from %1 %: the estimator leaves a mouse out\n"
                "there; red while a mouse is left out as too fast.")
                 .arg(kNearFraction * 100, 0, 'f', 0));
  sourceChanged();
}

void SpeedGauge::sourceChanged() {
  seen_ = 0;
  revision_ = session_->history().revision();
  speed_mps_ = limit_mps_ = 0.0;
  mouse_ = 0;
  level_ = Level::normal;
  refresh();
}

void SpeedGauge::refresh() {
  const auto& history = session_->history();
  if (history.revision() != revision_ || history.size() < seen_) {
    // Steps were taken away: the state of the step the run is back at.
    revision_ = history.revision();
    seen_ = history.size() > 0 ? history.size() - 1 : 0;
  }
  if (history.size() > seen_) {
    take(seen_, history.size());
    seen_ = history.size();
  } else if (history.size() == 0) {
    speed_mps_ = limit_mps_ = 0.0;
    level_ = Level::normal;
  }
  update();
}

void SpeedGauge::take(std::size_t from, std::size_t to) {
  const auto& history = session_->history();
  const auto& mice = history.mice();
  double best = -1.0;
  bool saturated = false;
  for (std::size_t i = 0; i < history.mouse_count(); ++i) {
    const double limit = mice[i].max_speed_mps;
    const auto& speed = history.sensor_speed_mps(i);
    const auto& health = history.health_series(i);
    for (std::size_t s = from; s < to; ++s) {
      saturated = saturated || health[s] == MouseHealth::saturated;
      const double ratio = limit > 0 ? speed[s] / limit : 0.0;
      if (ratio > best) {
        best = ratio;
        speed_mps_ = speed[s];
        limit_mps_ = limit;
        mouse_ = i;
      }
    }
  }
  level_ = saturated ? Level::saturated : fraction() > kNearFraction ? Level::near : Level::normal;
}

QString SpeedGauge::text() const {
  if (limit_mps_ <= 0) return tr("sensor speed: no steps yet");
  QString t = tr("sensor speed %1 m/s of %2 m/s (mouse %3)")
                  .arg(speed_mps_, 0, 'f', 2)
                  .arg(limit_mps_, 0, 'f', 2)
                  .arg(mouse_ + 1);
  if (level_ == Level::saturated) t += tr(" — a mouse is too fast to track");
  return t;
}

QColor SpeedGauge::barColor() const {
  switch (level_) {
    case Level::normal: return QColor(70, 130, 200);
    case Level::near: return QColor(240, 140, 0);
    case Level::saturated: return QColor(215, 40, 40);
  }
  return {};
}

QSize SpeedGauge::sizeHint() const { return {360, fontMetrics().height() + 10}; }
QSize SpeedGauge::minimumSizeHint() const { return {160, fontMetrics().height() + 10}; }

void SpeedGauge::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QRectF frame = QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5);
  p.setPen(QPen(palette().color(QPalette::Mid), 1));
  p.setBrush(palette().color(QPalette::Base));
  p.drawRect(frame);
  // The bar: 0 to the limit across the widget; past it, full.
  const double fill = std::clamp(fraction(), 0.0, 1.0);
  p.setPen(Qt::NoPen);
  QColor bar = barColor();
  bar.setAlpha(170);
  p.setBrush(bar);
  p.drawRect(QRectF(frame.left() + 1, frame.top() + 1, (frame.width() - 2) * fill, frame.height() - 2));
  // A tick where the estimator starts leaving a mouse out.
  const double x = frame.left() + frame.width() * kNearFraction;
  p.setPen(QPen(palette().color(QPalette::Text), 1, Qt::DotLine));
  p.drawLine(QPointF(x, frame.top()), QPointF(x, frame.bottom()));
  p.setPen(palette().color(QPalette::Text));
  p.drawText(rect().adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft, text());
}

}  // namespace odomice::ui
