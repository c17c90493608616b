// SPDX-License-Identifier: GPL-3.0-or-later
#include "app_settings.hpp"

namespace odomice::ui {

QString AppSettings::lastCalibration() const { return settings_.value(QStringLiteral("calibration/last")).toString(); }
void AppSettings::setLastCalibration(const QString& path) { settings_.setValue(QStringLiteral("calibration/last"), path); }

QStringList AppSettings::recentRecordings() const {
  return settings_.value(QStringLiteral("recordings/recent")).toStringList();
}

void AppSettings::addRecentRecording(const QString& path) {
  QStringList recent = recentRecordings();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings_.setValue(QStringLiteral("recordings/recent"), recent);
}

QByteArray AppSettings::geometry() const { return settings_.value(QStringLiteral("window/geometry")).toByteArray(); }
QByteArray AppSettings::windowState() const { return settings_.value(QStringLiteral("window/state")).toByteArray(); }

void AppSettings::saveLayout(const QByteArray& geometry, const QByteArray& state) {
  settings_.setValue(QStringLiteral("window/geometry"), geometry);
  settings_.setValue(QStringLiteral("window/state"), state);
}

QString AppSettings::lastDirectory() const { return settings_.value(QStringLiteral("files/last_dir")).toString(); }
void AppSettings::setLastDirectory(const QString& dir) { settings_.setValue(QStringLiteral("files/last_dir"), dir); }

}  // namespace odomice::ui
