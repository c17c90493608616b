// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/robot_picture.hpp"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "mouse_colors.hpp"

namespace odomice::ui {
namespace {

constexpr double kMouseLengthM = 0.10, kMouseWidthM = 0.06;  // a typical optical mouse
constexpr double kMinHalfExtentM = 0.15;                     // the picture shows at least a 30 cm robot
constexpr double kScaleBarM = 0.10;

// A mouse outline in its own frame (nose along +x), metres, sensor at 0.
QPainterPath mouse_outline() {
  QPainterPath p;
  p.addRoundedRect(QRectF(-kMouseLengthM * 0.55, -kMouseWidthM / 2, kMouseLengthM, kMouseWidthM), 0.025, 0.025);
  return p;
}

}  // namespace

RobotPicture::RobotPicture(QWidget* parent) : QWidget(parent) {
  setMinimumSize(220, 220);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void RobotPicture::setMice(std::vector<MouseModel> mice, std::vector<MouseModel> previous) {
  mice_ = std::move(mice);
  previous_ = std::move(previous);
  update();
}

void RobotPicture::setHighlight(std::optional<std::size_t> mouse) {
  highlight_ = mouse;
  update();
}

void RobotPicture::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  double half = kMinHalfExtentM;
  for (const auto* list : {&mice_, &previous_})
    for (const MouseModel& m : *list)
      half = std::max({half, std::abs(m.position_m.x) + kMouseLengthM, std::abs(m.position_m.y) + kMouseLengthM});
  const double px_per_m = (std::min(width(), height()) - 40) / (2.0 * half);
  // Screen: robot x (forward) up, robot y (left) to the left.
  auto to_screen = [&](double x, double y) { return QPointF(width() / 2.0 - y * px_per_m, height() / 2.0 - x * px_per_m); };

  // Robot body (a square of the mice's extent) and its axes.
  const double body = half - 0.02;
  QPolygonF outline{to_screen(body, body), to_screen(body, -body), to_screen(-body, -body), to_screen(-body, body)};
  p.setPen(QPen(QColor(120, 120, 120), 1.5));
  p.setBrush(QColor(235, 235, 240));
  p.drawPolygon(outline);
  p.setPen(QPen(QColor(200, 40, 40), 2));
  p.drawLine(to_screen(0, 0), to_screen(body * 0.8, 0));
  p.drawText(to_screen(body * 0.8, 0) + QPointF(4, 4), tr("x (forward)"));
  p.setPen(QPen(QColor(40, 140, 40), 2));
  p.drawLine(to_screen(0, 0), to_screen(0, body * 0.5));
  p.drawText(to_screen(0, body * 0.5) + QPointF(-10, -6), tr("y"));
  p.setPen(QPen(Qt::black, 1.5));
  p.drawEllipse(to_screen(0, 0), 4, 4);
  p.drawText(to_screen(0, 0) + QPointF(6, 14), tr("origin"));

  auto draw_mouse = [&](const MouseModel& m, QColor fill, QColor pen, const QString& label) {
    p.save();
    p.translate(to_screen(m.position_m.x, m.position_m.y));
    p.scale(px_per_m, px_per_m);
    p.rotate(-90.0 - m.theta_rad * 180.0 / M_PI);  // nose along robot x is "up"
    p.setPen(QPen(pen, 2.0 / px_per_m));
    p.setBrush(fill);
    p.drawPath(mouse_outline());
    p.drawLine(QPointF(0.0, 0.0), QPointF(kMouseLengthM * 0.45, 0.0));  // towards the nose
    p.restore();
    p.setPen(pen);
    p.setBrush(pen);
    p.drawEllipse(to_screen(m.position_m.x, m.position_m.y), 3, 3);
    if (!label.isEmpty()) {
      QFont f = p.font();
      f.setBold(true);
      p.save();
      p.setFont(f);
      p.drawText(to_screen(m.position_m.x, m.position_m.y) + QPointF(8, -8), label);
      p.restore();
    }
  };
  for (const MouseModel& m : previous_) draw_mouse(m, QColor(0, 0, 0, 0), QColor(150, 150, 150), {});
  for (std::size_t i = 0; i < mice_.size(); ++i) {
    QColor fill = mouse_color(i);
    fill.setAlpha(highlight_ == i ? 230 : 110);
    draw_mouse(mice_[i], fill, mouse_color(i).darker(150), QString::number(i + 1));
  }
  // Scale bar: 10 cm, so the drawing reads as a plan, not a sketch.
  const QPointF bar0(12, 16), bar1(12 + kScaleBarM * px_per_m, 16);
  p.setPen(QPen(Qt::black, 2));
  p.drawLine(bar0, bar1);
  p.drawLine(bar0 + QPointF(0, -4), bar0 + QPointF(0, 4));
  p.drawLine(bar1 + QPointF(0, -4), bar1 + QPointF(0, 4));
  p.drawText(bar1 + QPointF(6, 5), tr("10 cm"));
  if (!mice_.empty()) {
    p.setPen(QColor(80, 80, 80));
    p.drawText(QRectF(width() - 200, 4, 194, 18), Qt::AlignRight, tr("seen from above; dot = sensor"));
  }
  if (mice_.empty() && previous_.empty()) {
    p.setPen(QColor(100, 100, 100));
    p.drawText(QRectF(6, height() - 40, width() - 12, 36), Qt::AlignCenter | Qt::TextWordWrap,
               tr("The mice are drawn here at their poses once they are calibrated."));
  }
  if (!previous_.empty()) {
    p.setPen(QColor(120, 120, 120));
    p.drawText(QRectF(6, height() - 22, width() - 12, 18), Qt::AlignLeft, tr("grey: previous calibration"));
  }
}

}  // namespace odomice::ui
