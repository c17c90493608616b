#include "spin_page.hpp"

#include <QVBoxLayout>

#include "laser_illustration.hpp"

namespace odomice::ui {
namespace {

ManeuverSpec spec() {
  ManeuverSpec s;
  s.step = CalibrationStep::spin;
  s.title = QObject::tr("Spin");
  s.instructions = QObject::tr(
      "Turn the robot in place, about its centre of rotation (a differential drive: the wheel-axle midpoint), "
      "exactly N full turns. Start recording before picture 1's beam is on the mark, turn, and stop once the "
      "spot is back on the mark. This gives each mouse's position.");
  s.value_label = QObject::tr("Full turns N:");
  s.value_default = 1.0;
  s.value_min = 0.25;
  s.value_max = 20.0;
  s.decimals = 2;
  s.value_suffix = QString();
  s.has_direction = true;
  s.simulate_text = QObject::tr("Simulate the spin");
  return s;
}

}  // namespace

SpinPage::SpinPage(CalibrationContext* context, QWidget* parent) : ManeuverPage(context, spec(), parent) {
  pictures_ = new LaserIllustration(this);
  pictures_->setObjectName(QStringLiteral("laser_steps"));
  extraArea()->addWidget(pictures_);
  valueChanged();
}

void SpinPage::valueChanged() { pictures_->setTurns(value()); }

}  // namespace odomice::ui
