// SPDX-License-Identifier: GPL-3.0-or-later
#include "health_style.hpp"

#include <QCoreApplication>

namespace odomice::ui {

QColor health_color(MouseHealth health) {
  switch (health) {
    case MouseHealth::ok: return QColor(40, 170, 70);
    case MouseHealth::outlier: return QColor(220, 50, 40);
    case MouseHealth::silent: return QColor(240, 170, 0);
    case MouseHealth::dropped: return QColor(240, 120, 0);
    case MouseHealth::removed: return QColor(120, 120, 120);
    case MouseHealth::saturated: return QColor(170, 60, 200);
    case MouseHealth::noisy: return QColor(200, 90, 140);
  }
  return {};
}

QString health_label(MouseHealth health) {
  // The context MiceTableModel keeps the translations where they were.
  const char* text = "";
  switch (health) {
    case MouseHealth::ok: text = QT_TRANSLATE_NOOP("MiceTableModel", "ok"); break;
    case MouseHealth::outlier: text = QT_TRANSLATE_NOOP("MiceTableModel", "outlier"); break;
    case MouseHealth::silent: text = QT_TRANSLATE_NOOP("MiceTableModel", "lifted"); break;
    case MouseHealth::dropped: text = QT_TRANSLATE_NOOP("MiceTableModel", "dropped events"); break;
    case MouseHealth::removed: text = QT_TRANSLATE_NOOP("MiceTableModel", "unplugged"); break;
    case MouseHealth::saturated: text = QT_TRANSLATE_NOOP("MiceTableModel", "too fast"); break;
    case MouseHealth::noisy: text = QT_TRANSLATE_NOOP("MiceTableModel", "noisy"); break;
  }
  return QCoreApplication::translate("MiceTableModel", text);
}

QString health_reason(MouseHealth health) { return QString::fromUtf8(explain(health)); }

}  // namespace odomice::ui
