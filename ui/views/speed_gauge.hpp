// SPDX-License-Identifier: GPL-3.0-or-later
// SpeedGauge: how close the mice's sensors are to losing track. A bar of the
// sensor nearest its own tracking limit — "sensor speed 0.52 m/s of
// 0.70 m/s (mouse 3)", the speed its step's motion implies against the
// limit the estimator holds it to (calibration max_speed_mps or the
// override) — blue below kNearFraction of the limit, orange above, red while
// any mouse is saturated. A sensor far from the centre of rotation moves
// faster than the robot, so in a turn the outer mouse saturates first.
// Each refresh shows the peak over the steps appended since the previous
// one (a replot every ~34 ms would otherwise miss a short peak); a seek back
// or a new run starts over from the history's last step.
#pragma once

#include <QWidget>

#include <cstddef>

#include "odomice/estimator.hpp"

namespace odomice::ui {

class TrackingSession;

class SpeedGauge : public QWidget {
  Q_OBJECT
 public:
  // The estimator's own margin: it marks a mouse saturated from this
  // fraction of its limit, so orange means "about to be left out".
  static constexpr double kNearFraction = kSaturationFraction;
  enum class Level { normal, near, saturated };

  explicit SpeedGauge(const TrackingSession* session, QWidget* parent = nullptr);

  void refresh();        // after the session updated
  void sourceChanged();  // new run

  double speedMps() const { return speed_mps_; }
  double limitMps() const { return limit_mps_; }
  double fraction() const { return limit_mps_ > 0 ? speed_mps_ / limit_mps_ : 0.0; }
  std::size_t mouse() const { return mouse_; }  // the sensor shown
  Level level() const { return level_; }
  QString text() const;
  QColor barColor() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void take(std::size_t from, std::size_t to);

  const TrackingSession* session_;
  std::size_t seen_ = 0;      // history steps taken into account
  std::size_t revision_ = 0;  // the history's revision() they came from
  double speed_mps_ = 0.0, limit_mps_ = 0.0;
  std::size_t mouse_ = 0;
  Level level_ = Level::normal;
};

}  // namespace odomice::ui
