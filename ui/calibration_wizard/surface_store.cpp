// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/surface_store.hpp"

#include <QDir>
#include <QRegularExpression>
#include <QStandardPaths>

namespace odomice::ui {
namespace {
const QString kKey = QStringLiteral("calibration/surfaces");
}

QVector<SurfaceEntry> SurfaceStore::recent() const {
  QVector<SurfaceEntry> out;
  const QVariantList list = settings_.value(kKey).toList();
  for (const QVariant& v : list) {
    const QStringList pair = v.toStringList();
    if (pair.size() == 2) out.push_back({pair[0], pair[1]});
  }
  return out;
}

void SurfaceStore::add(const QString& surface, const QString& path) {
  QVector<SurfaceEntry> list = recent();
  list.removeIf([&](const SurfaceEntry& e) { return e.surface == surface || e.path == path; });
  list.prepend({surface, path});
  while (list.size() > kMaxSurfaces) list.removeLast();
  QVariantList out;
  for (const SurfaceEntry& e : list) out.push_back(QStringList{e.surface, e.path});
  settings_.setValue(kKey, out);
}

QString SurfaceStore::pathOf(const QString& surface) const {
  for (const SurfaceEntry& e : recent())
    if (e.surface == surface) return e.path;
  return {};
}

QString SurfaceStore::defaultPath(const QString& surface) {
  QString name = surface.trimmed().toLower();
  name.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
  name.remove(QRegularExpression(QStringLiteral("^-+|-+$")));
  if (name.isEmpty()) name = QStringLiteral("unnamed-surface");
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/calibrations");
  return dir + QLatin1Char('/') + name + QStringLiteral(".json");
}

}  // namespace odomice::ui
