// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration_wizard/surface_menu.hpp"

#include <QFileInfo>

#include "calibration_wizard/surface_store.hpp"

namespace odomice::ui {

SurfaceMenu::SurfaceMenu(const QString& title, QWidget* parent) : QMenu(title, parent) {
  setObjectName(QStringLiteral("surface_menu"));
  connect(this, &QMenu::aboutToShow, this, &SurfaceMenu::rebuild);
  rebuild();
}

void SurfaceMenu::rebuild() {
  clear();
  const auto entries = SurfaceStore().recent();
  for (const SurfaceEntry& e : entries) {
    QAction* a = addAction(QStringLiteral("%1 — %2").arg(e.surface, QFileInfo(e.path).fileName()));
    a->setCheckable(true);
    a->setChecked(e.path == current_);
    a->setToolTip(e.path);
    a->setEnabled(QFileInfo::exists(e.path));
    connect(a, &QAction::triggered, this, [this, path = e.path] { emit chosen(path); });
  }
  if (entries.isEmpty()) addAction(tr("(no calibrations saved yet: Calibrate…)"))->setEnabled(false);
}

}  // namespace odomice::ui
