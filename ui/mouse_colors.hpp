// SPDX-License-Identifier: GPL-3.0-or-later
// One colour per calibrated mouse, the same in every view (table, path, plots).
#pragma once

#include <QColor>

#include <array>
#include <cstddef>

namespace odomice::ui {

inline QColor mouse_color(std::size_t mouse) {
  // Okabe–Ito: distinguishable with the common colour-vision deficiencies.
  static const std::array<QColor, 7> colors{
      QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 158, 115), QColor(204, 121, 167),
      QColor(213, 94, 0),  QColor(0, 114, 178),  QColor(240, 228, 66)};
  return colors[mouse % colors.size()];
}

}  // namespace odomice::ui
