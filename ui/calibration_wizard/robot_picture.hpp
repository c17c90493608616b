// SPDX-License-Identifier: GPL-3.0-or-later
// RobotPicture: the robot seen from above (x forward = up on screen, y left
// = left), its origin (centre of rotation) and each mouse drawn at its
// pose: a mouse-shaped outline whose nose points along θ, its sensor as a
// dot at position_m, in the mouse's colour. Optionally the previous
// calibration's mice in grey underneath. Only draws what it is given.
#pragma once

#include <QWidget>

#include <optional>
#include <vector>

#include "odomice/mouse_model.hpp"

namespace odomice::ui {

class RobotPicture : public QWidget {
 public:
  explicit RobotPicture(QWidget* parent = nullptr);
  void setMice(std::vector<MouseModel> mice, std::vector<MouseModel> previous = {});
  void setHighlight(std::optional<std::size_t> mouse);
  QSize sizeHint() const override { return {320, 320}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::vector<MouseModel> mice_, previous_;
  std::optional<std::size_t> highlight_;
};

}  // namespace odomice::ui
