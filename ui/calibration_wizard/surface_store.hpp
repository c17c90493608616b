// SPDX-License-Identifier: GPL-3.0-or-later
// SurfaceStore: the recent calibrations by surface name ("EUROBOT
// playfield", "workshop floor", …), newest first, kept in the application's
// QSettings beside AppSettings' keys. The wizard adds to it when it saves;
// the main window's Surface menu lists it to switch calibrations.
#pragma once

#include <QSettings>
#include <QString>
#include <QVector>

namespace odomice::ui {

struct SurfaceEntry {
  QString surface;
  QString path;  // calibration JSON
};

class SurfaceStore {
 public:
  static constexpr int kMaxSurfaces = 12;

  QVector<SurfaceEntry> recent() const;
  // Newest first; one entry per surface name (a new file replaces it).
  void add(const QString& surface, const QString& path);
  // The calibration last saved for `surface`, or empty.
  QString pathOf(const QString& surface) const;

  // Where the wizard saves a surface by default:
  // <AppDataLocation>/calibrations/<surface, file-name safe>.json
  static QString defaultPath(const QString& surface);

 private:
  mutable QSettings settings_;
};

}  // namespace odomice::ui
