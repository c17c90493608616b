// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/replay_bar.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <cmath>

#include "tracking_session.hpp"

namespace odomice::ui {
namespace {
constexpr double kSliderStepS = 0.1;  // slider resolution
}

QList<double> ReplayBar::speeds() { return {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 0.0}; }

ReplayBar::ReplayBar(const TrackingSession* session, QWidget* parent) : QWidget(parent), session_(session) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  play_ = new QToolButton(this);
  play_->setCheckable(true);
  play_->setToolTip(tr("Pause / play (Space)"));
  play_->setShortcut(QKeySequence(Qt::Key_Space));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
  speed_ = new QComboBox(this);
  for (double s : speeds())
    speed_->addItem(s > 0 ? QStringLiteral("%1×").arg(s) : tr("as fast as possible"), s);
  speed_->setCurrentIndex(2);
  speed_->setToolTip(tr("Replay speed"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setToolTip(tr("Seek: back resumes from the nearest 10 s checkpoint, forward reads on to there"));
  slider_->setMinimumWidth(200);
  time_ = new QLabel(this);
  time_->setMinimumWidth(150);
  layout->addWidget(play_);
  layout->addWidget(speed_);
  layout->addWidget(slider_, 1);
  layout->addWidget(time_);

  connect(play_, &QToolButton::toggled, this, [this](bool paused) {
    play_->setIcon(style()->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
    emit pauseRequested(paused);
  });
  connect(speed_, &QComboBox::activated, this,
          [this](int index) { emit speedRequested(speed_->itemData(index).toDouble()); });
  connect(slider_, &QSlider::sliderReleased, this,
          [this] { emit seekRequested(slider_->value() * kSliderStepS); });
}

void ReplayBar::refresh() {
  const bool replay = session_->isOpen() && !session_->realTime();
  play_->setEnabled(replay);
  speed_->setEnabled(replay);
  slider_->setEnabled(replay);
  const double start = session_->startTimeS(), now = session_->streamTimeS(), end = session_->endTimeS();
  if (!slider_->isSliderDown()) {
    slider_->setRange(int(std::floor(start / kSliderStepS)), int(std::ceil(std::max(end, now) / kSliderStepS)));
    slider_->setValue(int(std::lround(now / kSliderStepS)));
  }
  // Stream time as on the plots' time axis (a live run's since its first frame).
  const double origin = session_->timeOriginS();
  QString text = tr("t = %1 s").arg(now - origin, 0, 'f', 1);
  if (!session_->truth().empty() || session_->isFinished()) text += tr(" / %1 s").arg(end - origin, 0, 'f', 1);
  if (session_->isFinished()) text += tr(" (end)");
  time_->setText(text);
}

}  // namespace odomice::ui
