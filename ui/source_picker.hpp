// SourcePicker: the toolbar's choice of data origin — simulator, a recording,
// the live mice or a robot's stream ("Connect to robot…"). It only reports
// the choice; the window decides what to ask next (a file, a calibration, an
// address) and the session opens it.
#pragma once

#include <QComboBox>

#include "source_factory.hpp"

namespace odomice::ui {

class SourcePicker : public QComboBox {
  Q_OBJECT
 public:
  explicit SourcePicker(QWidget* parent = nullptr);

  void setCurrentKind(SourceKind kind);  // shows it without emitting picked()
  SourceKind currentKind() const;

 signals:
  void picked(odomice::ui::SourceKind kind);
};

}  // namespace odomice::ui
