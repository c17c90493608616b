// SPDX-License-Identifier: GPL-3.0-or-later
// SourceCombo: the toolbar's choice of data origin — simulator, a recording,
// the live mice or a robot's stream ("Connect to robot…"). It only reports
// the choice; SourceActions (actions/source_actions.hpp) decides what to ask
// next (a file, a calibration, an address) and opens it.
#pragma once

#include <QComboBox>

#include "model/source_opening.hpp"

namespace odomice::ui {

class SourceCombo : public QComboBox {
  Q_OBJECT
 public:
  explicit SourceCombo(QWidget* parent = nullptr);

  void setCurrentKind(SourceKind kind);  // shows it without emitting picked()
  SourceKind currentKind() const;

 signals:
  void picked(odomice::ui::SourceKind kind);
};

}  // namespace odomice::ui
