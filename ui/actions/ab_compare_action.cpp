// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/ab_compare_action.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QThread>

#include <cmath>

#include "actions/source_actions.hpp"
#include "app_settings.hpp"
#include "model/rerun.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"
#include "views/status_line.hpp"

namespace odomice::ui {

AbCompareAction::AbCompareAction(const TrackingSession* session, AppSettings* settings, PathView* path_view,
                                 StatusLine* status, QWidget* dialog_parent)
    : QObject(dialog_parent),
      session_(session),
      settings_(settings),
      path_view_(path_view),
      status_(status),
      dialog_parent_(dialog_parent) {
  connect(session, &TrackingSession::sourceChanged, this, &AbCompareAction::cancel);
}

AbCompareAction::~AbCompareAction() {
  if (cancel_) cancel_->store(true);
  if (thread_) thread_->wait();
}

void AbCompareAction::cancel() {
  if (running_ && cancel_) cancel_->store(true);
  running_ = false;
}

bool AbCompareAction::refuse() {
  if (session_->realTime()) {
    status_->showError(tr("A/B needs a recording or the simulator (record live mice first)"));
    return true;
  }
  if (running_) {
    status_->showError(tr("An A/B run is still going"));
    return true;
  }
  return false;
}

void AbCompareAction::ask() {
  if (refuse()) return;
  SourceSpec b = session_->spec();
  const QString calibration =
      QFileDialog::getOpenFileName(dialog_parent_, tr("B: calibration (cancel keeps the current one)"),
                                   settings_->lastDirectory(), SourceActions::calibrationFilter());
  if (!calibration.isEmpty()) b.calibration_path = calibration.toStdString();
  bool ok = false;
  const QStringList methods{QString::fromLatin1(to_string(Method::twist)),
                            QString::fromLatin1(to_string(Method::paper))};
  const QString method = QInputDialog::getItem(dialog_parent_, tr("A/B"), tr("B: method"), methods,
                                               b.estimator.method == Method::paper ? 0 : 1, false, &ok);
  if (!ok) return;
  if (auto parsed = parse_method(method.toStdString())) b.estimator.method = *parsed;
  const QString label =
      tr("B: %1, %2").arg(calibration.isEmpty() ? session_->calibrationLabel() : QFileInfo(calibration).fileName(), method);
  runWith(b, label);
}

void AbCompareAction::runWith(const SourceSpec& b, const QString& label) {
  if (refuse()) return;
  // The previous run delivered its result; its thread is at most returning.
  if (thread_) thread_->wait();
  running_ = true;
  const double until_s = session_->isFinished() ? -1.0 : session_->streamTimeS();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = cancel_;
  QPointer<AbCompareAction> self(this);
  thread_ = QThread::create([self, b, until_s, cancel, label] {
    auto result = rerun(b, until_s, cancel.get());
    if (cancel->load() || !self) return;
    QMetaObject::invokeMethod(self, [self, result = std::move(result), label]() {
      if (!self) return;
      self->running_ = false;
      if (!result) {
        self->status_->showError(tr("A/B (%1): %2").arg(label, QString::fromStdString(result.error().message)));
        emit self->finished(false);
        return;
      }
      self->path_view_->setOverlay(*result, label);
      const Pose2 a = self->session_->history().pose(), e = result->back().pose;
      self->status_->showReply(
          tr("%1 ends %2 mm from A").arg(label).arg(std::hypot(a.x_m - e.x_m, a.y_m - e.y_m) * 1e3, 0, 'f', 1), 15000);
      emit self->finished(true);
    });
  });
  connect(thread_, &QThread::finished, thread_, &QObject::deleteLater);
  thread_->start();
  status_->showNews(tr("A/B: running %1…").arg(label), 0);
}

}  // namespace odomice::ui
