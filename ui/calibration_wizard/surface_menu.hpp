// SPDX-License-Identifier: GPL-3.0-or-later
// SurfaceMenu: the main window's "Surface" switcher — the recent
// calibrations by surface name (SurfaceStore), rebuilt each time it opens;
// choosing one emits the calibration's path, the current one is checked.
#pragma once

#include <QMenu>

namespace odomice::ui {

class SurfaceMenu : public QMenu {
  Q_OBJECT
 public:
  explicit SurfaceMenu(const QString& title, QWidget* parent = nullptr);
  void setCurrentPath(const QString& path) { current_ = path; }
  void rebuild();

 signals:
  void chosen(const QString& calibration_path);

 private:
  QString current_;
};

}  // namespace odomice::ui
