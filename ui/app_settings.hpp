// SPDX-License-Identifier: GPL-3.0-or-later
// AppSettings: what persists between runs (QSettings): the last calibration,
// recent recordings, the window's geometry and dock layout.
#pragma once

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>

namespace odomice::ui {

class AppSettings {
 public:
  static constexpr int kMaxRecent = 8;

  QString lastCalibration() const;
  void setLastCalibration(const QString& path);
  QStringList recentRecordings() const;
  void addRecentRecording(const QString& path);
  QByteArray geometry() const;
  QByteArray windowState() const;
  void saveLayout(const QByteArray& geometry, const QByteArray& state);
  QString lastDirectory() const;
  void setLastDirectory(const QString& dir);

 private:
  mutable QSettings settings_;
};

}  // namespace odomice::ui
