// SPDX-License-Identifier: GPL-3.0-or-later
// ReplayBar: play / pause, speed (0.25×–16× and as fast as possible), a seek
// slider and the stream time. Disabled for live mice (they cannot be paced).
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace odomice::ui {

class TrackingSession;

class ReplayBar : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayBar(const TrackingSession* session, QWidget* parent = nullptr);

  void refresh();
  static QList<double> speeds();  // 0 = as fast as possible

  QToolButton* playButton() const { return play_; }
  QComboBox* speedBox() const { return speed_; }
  QSlider* slider() const { return slider_; }

 signals:
  void pauseRequested(bool paused);
  void speedRequested(double speed);
  void seekRequested(double t_s);

 private:
  const TrackingSession* session_;
  QToolButton* play_;
  QComboBox* speed_;
  QSlider* slider_;
  QLabel* time_;
};

}  // namespace odomice::ui
