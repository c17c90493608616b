// SPDX-License-Identifier: GPL-3.0-or-later
// LaserIllustration: the paper's spin procedure (Section 5.3) as four
// pictures drawn with QPainter — 1 a laser pointer fixed on the robot,
// 2 its spot marked on a far wall, 3 the robot turned just under N turns,
// 4 the last bit by hand until the spot sits on the mark again. A wall far
// away makes a small angle error a long, visible miss (0.1° is 5 mm at 3 m).
#pragma once

#include <QWidget>

namespace odomice::ui {

class LaserIllustration : public QWidget {
 public:
  explicit LaserIllustration(QWidget* parent = nullptr);
  void setTurns(double turns);  // signed, > 0 counter-clockwise (shown on picture 3)
  QSize sizeHint() const override { return {640, 170}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  void drawPanel(QPainter& p, const QRectF& r, int which) const;
  double turns_ = 1.0;
};

}  // namespace odomice::ui
