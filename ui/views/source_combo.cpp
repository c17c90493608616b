// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/source_combo.hpp"

#include <QSignalBlocker>

namespace odomice::ui {

SourceCombo::SourceCombo(QWidget* parent) : QComboBox(parent) {
  addItem(tr("Simulator"), int(SourceKind::simulator));
  addItem(tr("Recording…"), int(SourceKind::recording));
  addItem(tr("Live mice"), int(SourceKind::live));
  addItem(tr("Connect to robot…"), int(SourceKind::remote));
  setToolTip(tr("Where the mouse data comes from"));
  connect(this, &QComboBox::activated, this,
          [this](int index) { emit picked(SourceKind(itemData(index).toInt())); });
}

void SourceCombo::setCurrentKind(SourceKind kind) {
  const QSignalBlocker block(this);
  setCurrentIndex(findData(int(kind)));
}

SourceKind SourceCombo::currentKind() const { return SourceKind(currentData().toInt()); }

}  // namespace odomice::ui
