// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/laser_illustration.hpp"

#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace odomice::ui {

LaserIllustration::LaserIllustration(QWidget* parent) : QWidget(parent) { setMinimumHeight(150); }

void LaserIllustration::setTurns(double turns) {
  turns_ = turns;
  update();
}

void LaserIllustration::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const double w = width() / 4.0;
  for (int i = 0; i < 4; ++i) drawPanel(p, QRectF(i * w + 3, 3, w - 6, height() - 6), i);
}

void LaserIllustration::drawPanel(QPainter& p, const QRectF& r, int which) const {
  static const char* const kCaptions[] = {
      QT_TR_NOOP("1. Fix a laser pointer on the robot"),
      QT_TR_NOOP("2. Mark its spot on a far wall"),
      QT_TR_NOOP("3. Turn just under N turns"),
      QT_TR_NOOP("4. Finish by hand on the mark"),
  };
  p.save();
  p.setPen(QPen(QColor(180, 180, 190), 1));
  p.setBrush(QColor(250, 250, 252));
  p.drawRoundedRect(r, 6, 6);
  const QRectF caption(r.left() + 4, r.bottom() - 34, r.width() - 8, 32);
  p.setPen(Qt::black);
  p.drawText(caption, Qt::AlignCenter | Qt::TextWordWrap, tr(kCaptions[which]));

  const QRectF scene(r.left() + 6, r.top() + 6, r.width() - 12, r.height() - 46);
  const double wall_x = scene.right() - 8;
  const QPointF robot(scene.left() + scene.width() * 0.3, scene.center().y());
  const double size = std::min(scene.height() * 0.45, scene.width() * 0.25);
  const QPointF mark(wall_x, robot.y());

  // The far wall.
  p.setPen(QPen(QColor(120, 100, 80), 4));
  p.drawLine(QPointF(wall_x + 3, scene.top()), QPointF(wall_x + 3, scene.bottom()));

  // The robot, rotated in picture 3 (short of the mark) and 4 (on it).
  // Screen y points down, so a counter-clockwise turn seen from above is a
  // negative rotate(); just short of N CCW turns the robot still points a
  // little clockwise of the mark.
  const double angle_deg = which == 2 ? (turns_ >= 0 ? 12.0 : -12.0) : 0.0;
  p.save();
  p.translate(robot);
  p.rotate(angle_deg);
  p.setPen(QPen(QColor(90, 90, 90), 1.5));
  p.setBrush(QColor(225, 225, 232));
  p.drawRoundedRect(QRectF(-size / 2, -size / 2, size, size), 4, 4);
  p.setBrush(QColor(60, 60, 60));
  p.drawRect(QRectF(-size * 0.15, -size * 0.12, size * 0.45, size * 0.24));  // the laser pointer
  if (which >= 1) {  // the beam
    p.setPen(QPen(QColor(230, 0, 0), 1.5));
    p.drawLine(QPointF(size * 0.3, 0), QPointF(wall_x - robot.x(), 0));
  }
  p.restore();

  if (which == 0) {
    p.setPen(QPen(QColor(230, 0, 0), 1.5, Qt::DashLine));
    p.drawLine(robot + QPointF(size * 0.3, 0), mark);
  }
  if (which >= 1) {  // the mark: a cross on the wall
    p.setPen(QPen(QColor(0, 0, 160), 2));
    p.drawLine(mark + QPointF(-5, -5), mark + QPointF(5, 5));
    p.drawLine(mark + QPointF(-5, 5), mark + QPointF(5, -5));
  }
  if (which == 2) {  // the turns: a circular arrow, direction as chosen
    const QRectF ring(robot.x() - size * 0.85, robot.y() - size * 0.85, size * 1.7, size * 1.7);
    p.setPen(QPen(QColor(0, 120, 60), 2));
    p.setBrush(Qt::NoBrush);
    p.drawArc(ring, 30 * 16, 300 * 16);
    // The arrow head at the arc's end in the direction of the turn (screen
    // angles count counter-clockwise as seen, y down).
    const double d = turns_ >= 0 ? 1.0 : -1.0;
    const double a = (turns_ >= 0 ? 330.0 : 30.0) * M_PI / 180.0;
    const double radius = size * 0.85;
    const QPointF radial(std::cos(a), -std::sin(a)), tangent(-d * std::sin(a), -d * std::cos(a));
    const QPointF tip = robot + radial * radius + tangent * 6.0;
    p.setBrush(QColor(0, 120, 60));
    p.drawPolygon(QPolygonF{tip, tip - tangent * 9.0 + radial * 5.0, tip - tangent * 9.0 - radial * 5.0});
    p.setPen(QColor(0, 90, 40));
    p.drawText(QRectF(scene.left(), scene.top(), scene.width() * 0.6, 16), Qt::AlignLeft,
               tr("N = %1 %2").arg(std::abs(turns_), 0, 'g', 3).arg(turns_ >= 0 ? tr("CCW") : tr("CW")));
  }
  if (which == 3) {  // a hand's nudge: small arrows at the robot's corner
    p.setPen(QPen(QColor(160, 90, 0), 2));
    const QPointF c = robot + QPointF(size * 0.5, size * 0.5);
    p.drawLine(c + QPointF(4, 10), c + QPointF(14, 0));
    p.drawLine(c + QPointF(14, 0), c + QPointF(8, 1));
    p.drawLine(c + QPointF(14, 0), c + QPointF(13, 6));
    p.drawText(QRectF(scene.left(), scene.top(), scene.width(), 16), Qt::AlignLeft, tr("spot on the mark"));
  }
  p.restore();
}

}  // namespace odomice::ui
