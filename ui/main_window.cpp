#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QThread>
#include <QTimer>
#include <QToolBar>

#include <cmath>

#include "odomice/calibration_file.hpp"
#include "odomice/udev_rule.hpp"
#include "odomice/log.hpp"

#include "app_settings.hpp"
#include "batch_run.hpp"
#include "calibration_wizard/calibration_wizard.hpp"
#include "calibration_wizard/surface_menu.hpp"
#include "connect_dialog.hpp"
#include "remote_source.hpp"
#include "end_mark_dialog.hpp"
#include "exporters.hpp"
#include "mice_table_model.hpp"
#include "path_view.hpp"
#include "replay_bar.hpp"
#include "residual_plot.hpp"
#include "source_picker.hpp"
#include "tracking_session.hpp"
#include "twist_plot.hpp"
#include "udev_rule_dialog.hpp"

namespace odomice::ui {
namespace {

const QString kRecordingFilter = QObject::tr("Recordings (*.yaml *.yml *.evemu *.events);;All files (*)");
const QString kCalibrationFilter = QObject::tr("Calibration (*.json);;All files (*)");

QDockWidget* dock(QMainWindow* window, const QString& title, const QString& name, QWidget* widget,
                  Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name);  // saveState() needs it
  d->setWidget(widget);
  window->addDockWidget(area, d);
  return d;
}

}  // namespace

MainWindow::MainWindow(TrackingSession* session, QWidget* parent)
    : QMainWindow(parent), session_(session), settings_(std::make_unique<AppSettings>()) {
  setWindowIcon(QIcon(QStringLiteral(":/icons/odomice.svg")));
  path_view_ = new PathView(session, this);
  setCentralWidget(path_view_);

  mice_model_ = new MiceTableModel(session, this);
  mice_view_ = new QTableView(this);
  mice_view_->setModel(mice_model_);
  mice_view_->setSelectionMode(QAbstractItemView::NoSelection);
  mice_view_->verticalHeader()->setVisible(false);
  mice_view_->horizontalHeader()->setStretchLastSection(true);
  mice_view_->setMinimumWidth(500);
  mice_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  residual_plot_ = new ResidualPlot(session, this);
  twist_plot_ = new TwistPlot(session, this);
  TimePlot::link(residual_plot_, twist_plot_);
  residual_plot_->setMinimumHeight(170);
  twist_plot_->setMinimumHeight(170);

  auto* mice_dock = dock(this, tr("Mice"), QStringLiteral("mice_dock"), mice_view_, Qt::RightDockWidgetArea);
  auto* residual_dock = dock(this, tr("Residuals"), QStringLiteral("residual_dock"), residual_plot_, Qt::RightDockWidgetArea);
  auto* twist_dock = dock(this, tr("Twist"), QStringLiteral("twist_dock"), twist_plot_, Qt::RightDockWidgetArea);
  splitDockWidget(mice_dock, residual_dock, Qt::Vertical);
  splitDockWidget(residual_dock, twist_dock, Qt::Vertical);

  pose_label_ = new QLabel(this);
  recording_label_ = new QLabel(this);
  recording_label_->setStyleSheet(QStringLiteral("color: #c00; font-weight: bold"));
  live_label_ = new QLabel(this);
  live_label_->setObjectName(QStringLiteral("live_counters"));
  live_label_->setToolTip(tr("Live mice: frames lost because the reader's queue was full, and frames\n"
                             "delivered after a later frame of another mouse (placed by the estimator)"));
  live_label_->setVisible(false);
  statusBar()->addPermanentWidget(live_label_);
  // A robot's connection changes state while no step comes (the network
  // went away): its status line is refreshed on its own clock as well.
  auto* status_timer = new QTimer(this);
  connect(status_timer, &QTimer::timeout, this, [this] {
    if (session_->realTime()) showLiveCounters();
  });
  status_timer->start(250);
  statusBar()->addPermanentWidget(recording_label_);
  statusBar()->addPermanentWidget(pose_label_);

  buildToolbar();
  buildMenus();
  menuBar()->addMenu(tr("&Window"))->addActions({mice_dock->toggleViewAction(), residual_dock->toggleViewAction(),
                                                  twist_dock->toggleViewAction()});

  connect(session, &TrackingSession::sourceChanged, this, &MainWindow::onSourceChanged);
  connect(session, &TrackingSession::updated, this, &MainWindow::onUpdated);
  connect(session, &TrackingSession::failed, this, &MainWindow::showError);
  connect(session, &TrackingSession::finished, this, [this] {
    showNews(tr("End of %1").arg(session_->description()), 10000);
  });
  connect(session, &TrackingSession::recordingChanged, this, [this](bool on) {
    recording_label_->setText(on ? tr("● REC") : QString());
    const QSignalBlocker block(record_action_);
    record_action_->setChecked(on);
  });
  connect(residual_plot_, &TimePlot::seekRequested, session, &TrackingSession::seek);
  connect(twist_plot_, &TimePlot::seekRequested, session, &TrackingSession::seek);
  connect(path_view_, &PathView::endErrorChanged, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });

  if (!restoreGeometry(settings_->geometry())) resize(1380, 860);
  // First run: the table needs a row per mouse, the plots the rest.
  if (!restoreState(settings_->windowState()))
    resizeDocks({mice_dock, residual_dock, twist_dock}, {170, 320, 300}, Qt::Vertical);
  onSourceChanged();

  // The core's warnings (a recording cut off mid-frame, a clock that could
  // not be set, a live queue overflowing) come from any thread: queue them to
  // this window's status bar, never only to stderr.
  QPointer<MainWindow> self(this);
  set_log_handler([self](LogLevel level, std::string_view message) {
    if (level < LogLevel::warning) return;
    const QString text = QString::fromUtf8(message.data(), qsizetype(message.size()));
    QMetaObject::invokeMethod(qApp, [self, text] {
      if (!self) return;
      self->statusBar()->showMessage(tr("Warning: %1").arg(text), kKeepProblemMs);
      self->problem_shown_.start();
    }, Qt::QueuedConnection);
  });
}

MainWindow::~MainWindow() {
  set_log_handler({});
  if (ab_cancel_) ab_cancel_->store(true);
  if (ab_thread_) ab_thread_->wait();
}

void MainWindow::buildToolbar() {
  auto* bar = addToolBar(tr("Source"));
  bar->setObjectName(QStringLiteral("source_toolbar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addWidget(new QLabel(tr(" Source: "), bar));
  source_picker_ = new SourcePicker(bar);
  bar->addWidget(source_picker_);
  connect(source_picker_, &SourcePicker::picked, this, &MainWindow::pickSource);
  bar->addAction(style()->standardIcon(QStyle::SP_FileDialogDetailedView), tr("Calibration…"), this,
                 &MainWindow::chooseCalibration)->setToolTip(tr("Track with another calibration file"));
  record_action_ = bar->addAction(style()->standardIcon(QStyle::SP_DialogSaveButton), tr("Record"));
  record_action_->setCheckable(true);
  record_action_->setToolTip(tr("Record the current session to a libinput-record file"));
  connect(record_action_, &QAction::toggled, this, &MainWindow::toggleRecording);
  bar->addSeparator();

  replay_bar_ = new ReplayBar(session_, bar);
  bar->addWidget(replay_bar_);
  connect(replay_bar_, &ReplayBar::pauseRequested, session_, &TrackingSession::setPaused);
  connect(replay_bar_, &ReplayBar::speedRequested, session_, &TrackingSession::setSpeed);
  connect(replay_bar_, &ReplayBar::seekRequested, session_, &TrackingSession::seek);

  auto* view_bar = addToolBar(tr("View"));
  view_bar->setObjectName(QStringLiteral("view_toolbar"));
  follow_action_ = view_bar->addAction(tr("Follow"));
  follow_action_->setCheckable(true);
  follow_action_->setToolTip(tr("Keep the robot centred"));
  connect(follow_action_, &QAction::toggled, path_view_, &PathView::setFollow);
  view_bar->addAction(tr("Fit"), this, [this] {
    const QSignalBlocker block(follow_action_);
    follow_action_->setChecked(false);
    path_view_->fitAll();
    residual_plot_->followTime();
    twist_plot_->followTime();
  })->setToolTip(tr("Show the whole path"));
  view_bar->addAction(tr("Reset pose"), session_, &TrackingSession::resetPose)
      ->setToolTip(tr("Restart the path at (0, 0, 0) here"));
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open &recording…"), QKeySequence::Open, this, &MainWindow::openRecordingDialog);
  recent_menu_ = file->addMenu(tr("Recent recordings"));
  recent_menu_->setObjectName(QStringLiteral("recent_menu"));
  rebuildRecentMenu();
  file->addAction(tr("&Simulator"), this, [this] { pickSource(SourceKind::simulator); });
  file->addAction(tr("&Live mice"), this, [this] { pickSource(SourceKind::live); });
  file->addAction(tr("Connect to &robot…"), this, [this] { pickSource(SourceKind::remote); })
      ->setObjectName(QStringLiteral("action_connect_robot"));
  file->addAction(tr("&Calibration…"), this, &MainWindow::chooseCalibration);
  file->addAction(tr("&Hide calibrated mice from the desktop…"), this, &MainWindow::showUdevRule)
      ->setObjectName(QStringLiteral("action_udev_rule"));
  file->addSeparator();
  file->addAction(record_action_);
  file->addAction(tr("Export path &CSV…"), this, &MainWindow::exportCsv)
      ->setObjectName(QStringLiteral("action_export_csv"));
  file->addAction(tr("Export run as &MCAP…"), this, &MainWindow::exportMcap)
      ->setObjectName(QStringLiteral("action_export_mcap"));
  QMenu* plots = file->addMenu(tr("Export &plot"));
  plots->addAction(tr("Path…"), this, [this] { exportPlot(path_view_, tr("path")); })
      ->setObjectName(QStringLiteral("action_export_path_plot"));
  plots->addAction(tr("Residuals…"), this, [this] { exportPlot(residual_plot_, tr("residuals")); })
      ->setObjectName(QStringLiteral("action_export_residual_plot"));
  plots->addAction(tr("Twist…"), this, [this] { exportPlot(twist_plot_, tr("twist")); })
      ->setObjectName(QStringLiteral("action_export_twist_plot"));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(follow_action_);
  QAction* field = view->addAction(tr("Playfield 3 × 2 m"));
  field->setCheckable(true);
  connect(field, &QAction::toggled, path_view_, &PathView::setShowPlayfield);
  QAction* tracks = view->addAction(tr("Mouse tracks"));
  tracks->setCheckable(true);
  tracks->setChecked(true);
  connect(tracks, &QAction::toggled, path_view_, &PathView::setShowMouseTracks);
  QAction* whole_tracks = view->addAction(tr("Whole mouse tracks (not only the last 2 min)"));
  whole_tracks->setObjectName(QStringLiteral("action_whole_mouse_tracks"));
  whole_tracks->setCheckable(true);
  connect(whole_tracks, &QAction::toggled, path_view_, &PathView::setWholeMouseTracks);

  QMenu* analysis = menuBar()->addMenu(tr("&Analysis"));
  analysis->addAction(tr("A/B: re-run with another calibration or method…"), this, &MainWindow::runAb)
      ->setObjectName(QStringLiteral("action_ab"));
  analysis->addAction(tr("Clear A/B overlay"), this, [this] { path_view_->clearOverlay(); path_view_->refresh(); });
  analysis->addSeparator();
  analysis->addAction(tr("Mark measured end position…"), this, &MainWindow::markEnd)
      ->setObjectName(QStringLiteral("action_mark_end"));
  analysis->addAction(tr("Clear end mark"), this, [this] { path_view_->setEndMark(std::nullopt); });

  buildCalibrationMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = settings_->recentRecordings();
  for (const QString& path : recent) {
    recent_menu_->addAction(path, this, [this, path] {
      SourceSpec spec = session_->spec();
      spec.kind = SourceKind::recording;
      spec.recording_path = path.toStdString();
      if (spec.calibration_path.empty()) spec.calibration_path = settings_->lastCalibration().toStdString();
      openSource(spec);
    });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::openSource(const SourceSpec& spec) {
  if (!session_->open(spec)) {
    source_picker_->setCurrentKind(session_->isOpen() ? session_->spec().kind : spec.kind);
    return false;
  }
  if (!spec.calibration_path.empty()) settings_->setLastCalibration(QString::fromStdString(spec.calibration_path));
  if (spec.kind == SourceKind::recording) {
    settings_->addRecentRecording(QString::fromStdString(spec.recording_path));
    rebuildRecentMenu();
  }
  return true;
}

QString MainWindow::askCalibration() {
  return QFileDialog::getOpenFileName(this, tr("Calibration file"), settings_->lastDirectory(), kCalibrationFilter);
}

void MainWindow::pickSource(SourceKind kind) {
  SourceSpec spec = session_->spec();
  spec.kind = kind;
  if (kind == SourceKind::simulator) {
    spec.calibration_path.clear();
    openSource(spec);
    return;
  }
  if (kind == SourceKind::recording) return openRecordingDialog();
  if (kind == SourceKind::remote) {
    const auto address = ConnectDialog::ask(this, QString::fromStdString(spec.remote_address));
    if (!address) {
      source_picker_->setCurrentKind(session_->spec().kind);
      return;
    }
    spec.remote_address = address->toStdString();
  }
  if (spec.calibration_path.empty()) spec.calibration_path = settings_->lastCalibration().toStdString();
  if (spec.calibration_path.empty()) spec.calibration_path = askCalibration().toStdString();
  if (spec.calibration_path.empty()) {
    showError(tr("Live mice need a calibration file: run the calibration, or choose one with Calibration…"));
    source_picker_->setCurrentKind(session_->spec().kind);
    return;
  }
  openSource(spec);
}

void MainWindow::openRecordingDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open recording"), settings_->lastDirectory(), kRecordingFilter);
  if (path.isEmpty()) {
    source_picker_->setCurrentKind(session_->spec().kind);
    return;
  }
  settings_->setLastDirectory(QFileInfo(path).absolutePath());
  SourceSpec spec = session_->spec();
  spec.kind = SourceKind::recording;
  spec.recording_path = path.toStdString();
  if (spec.calibration_path.empty()) spec.calibration_path = settings_->lastCalibration().toStdString();
  if (spec.calibration_path.empty()) spec.calibration_path = askCalibration().toStdString();
  openSource(spec);
}

void MainWindow::chooseCalibration() {
  const QString path = askCalibration();
  if (path.isEmpty()) return;
  SourceSpec spec = session_->spec();
  spec.calibration_path = path.toStdString();
  openSource(spec);
}

void MainWindow::toggleRecording(bool on) {
  if (!on) {
    (void)session_->stopRecording();
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Record to"), settings_->lastDirectory(),
                                                    tr("libinput recording (*.yaml)"));
  if (path.isEmpty() || !session_->startRecording(path)) {
    const QSignalBlocker block(record_action_);
    record_action_->setChecked(false);
    return;
  }
  statusBar()->showMessage(tr("Recording to %1").arg(path), 5000);
}

void MainWindow::exportCsv() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export path CSV"), settings_->lastDirectory(),
                                                    tr("CSV (*.csv)"));
  if (!path.isEmpty()) exportCsvTo(path);
}

bool MainWindow::exportCsvTo(const QString& path) {
  if (auto st = export_path_csv(session_->history(), path); !st) {
    showError(QString::fromStdString(st.error().message));
    return false;
  }
  statusBar()->showMessage(tr("Path written to %1").arg(path), 5000);
  return true;
}

void MainWindow::exportMcap() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export run as MCAP"), settings_->lastDirectory(),
                                                    tr("MCAP (*.mcap)"));
  if (!path.isEmpty()) exportMcapTo(path);
}

bool MainWindow::exportMcapTo(const QString& path) {
  // A finished run is exported whole (as `odomice track -o RUN.mcap`); a
  // running one up to the time shown.
  const auto& t_s = session_->history().t_s();
  const double until_s = session_->isFinished() || t_s.empty() ? -1.0 : t_s.back();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const Status st = export_run_mcap(session_->spec(), until_s, path);
  QApplication::restoreOverrideCursor();
  if (!st) {
    showError(QString::fromStdString(st.error().message));
    return false;
  }
  statusBar()->showMessage(tr("Run written to %1").arg(path), 5000);
  return true;
}

void MainWindow::exportPlot(QWidget* plot, const QString& what) {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export %1 plot").arg(what), settings_->lastDirectory(),
                                                    tr("PNG image (*.png);;PDF (*.pdf)"));
  if (!path.isEmpty()) exportPlotTo(plot, path);
}

bool MainWindow::exportPlotTo(QWidget* plot, const QString& path) {
  if (auto st = export_plot(*static_cast<QCustomPlot*>(plot), path); !st) {
    showError(QString::fromStdString(st.error().message));
    return false;
  }
  statusBar()->showMessage(tr("Plot written to %1").arg(path), 5000);
  return true;
}

void MainWindow::runAb() {
  if (session_->realTime()) return showError(tr("A/B needs a recording or the simulator (record live mice first)"));
  if (ab_running_) return showError(tr("An A/B run is still going"));
  SourceSpec b = session_->spec();
  const QString calibration = QFileDialog::getOpenFileName(
      this, tr("B: calibration (cancel keeps the current one)"), settings_->lastDirectory(), kCalibrationFilter);
  if (!calibration.isEmpty()) b.calibration_path = calibration.toStdString();
  bool ok = false;
  const QStringList methods{QStringLiteral("twist"), QStringLiteral("paper")};
  const QString method = QInputDialog::getItem(this, tr("A/B"), tr("B: method"), methods,
                                               b.estimator.method == Method::paper ? 0 : 1, false, &ok);
  if (!ok) return;
  b.estimator.method = method == QStringLiteral("paper") ? Method::paper : Method::twist;
  const QString label = tr("B: %1, %2")
                            .arg(calibration.isEmpty() ? session_->calibrationLabel() : QFileInfo(calibration).fileName(),
                                 method);
  runAbWith(b, label);
}

void MainWindow::runAbWith(const SourceSpec& b, const QString& label) {
  if (session_->realTime()) return showError(tr("A/B needs a recording or the simulator (record live mice first)"));
  if (ab_running_) return showError(tr("An A/B run is still going"));
  // The previous run delivered its result; its thread is at most returning.
  if (ab_thread_) ab_thread_->wait();
  ab_running_ = true;
  const double until_s = session_->isFinished() ? -1.0 : session_->streamTimeS();
  ab_cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = ab_cancel_;
  QPointer<MainWindow> self(this);
  ab_thread_ = QThread::create([self, b, until_s, cancel, label] {
    auto result = run_batch(b, until_s, cancel.get());
    if (cancel->load() || !self) return;
    QMetaObject::invokeMethod(self, [self, result = std::move(result), label]() {
      if (!self) return;
      self->ab_running_ = false;
      if (!result) {
        self->showError(tr("A/B (%1): %2").arg(label, QString::fromStdString(result.error().message)));
        emit self->abFinished(false);
        return;
      }
      self->path_view_->setOverlay(*result, label);
      const Pose2 a = self->session_->history().pose(), e = result->back().pose;
      self->statusBar()->showMessage(tr("%1 ends %2 mm from A").arg(label).arg(std::hypot(a.x_m - e.x_m, a.y_m - e.y_m) * 1e3, 0, 'f', 1), 15000);
      emit self->abFinished(true);
    });
  });
  connect(ab_thread_, &QThread::finished, ab_thread_, &QObject::deleteLater);
  ab_thread_->start();
  showNews(tr("A/B: running %1…").arg(label), 0);
}

void MainWindow::markEnd() {
  const Pose2 p = session_->history().pose();
  if (auto mark = ask_end_mark(this, Vec2{p.x_m, p.y_m})) path_view_->setEndMark(mark);
}

void MainWindow::showError(const QString& message) {
  statusBar()->showMessage(tr("Error: %1").arg(message), kKeepProblemMs);
  problem_shown_.start();
}

void MainWindow::showNews(const QString& message, int timeout_ms) {
  if (problem_shown_.isValid() && problem_shown_.elapsed() < kKeepProblemMs &&
      !statusBar()->currentMessage().isEmpty())
    return;
  statusBar()->showMessage(message, timeout_ms);
}

void MainWindow::onSourceChanged() {
  // An A/B run of the previous source must not draw over this one.
  if (ab_running_ && ab_cancel_) ab_cancel_->store(true);
  ab_running_ = false;
  if (!gap_marks_.empty()) {
    gap_marks_.clear();
    path_view_->setGapMarks(gap_marks_);
  }
  const QString calibration = session_->calibrationLabel();
  setWindowTitle(session_->isOpen()
                     ? tr("odomice — %1 — calibration %2").arg(session_->description(), calibration)
                     : tr("odomice"));
  source_picker_->setCurrentKind(session_->spec().kind);
  mice_model_->reload();
  mice_view_->resizeColumnsToContents();
  path_view_->sourceChanged();
  residual_plot_->sourceChanged();
  twist_plot_->sourceChanged();
  replay_bar_->refresh();
  showLiveCounters();
  path_view_->estimatedCurve()->setName(tr("estimated path (A: %1, %2)").arg(calibration, QString::fromUtf8(to_string(session_->spec().estimator.method))));
}

void MainWindow::onUpdated() {
  path_view_->refresh();
  residual_plot_->refresh();
  twist_plot_->refresh();
  mice_model_->refresh();
  replay_bar_->refresh();
  showLiveCounters();
  const Pose2 p = session_->history().pose();
  pose_label_->setText(tr("x %1 m   y %2 m   φ %3°")
                           .arg(p.x_m, 0, 'f', 3)
                           .arg(p.y_m, 0, 'f', 3)
                           .arg(p.phi_rad * 180.0 / M_PI, 0, 'f', 1));
}

void MainWindow::showLiveCounters() {
  if (session_->isOpen() && session_->spec().kind == SourceKind::remote) {
    // A robot's stream: its connection, and a mark where each loss left a
    // gap (read from the source itself: no batch comes while it is down).
    const auto st = RemoteSource::latest_status();
    live_label_->setVisible(st.has_value());
    if (!st) return;
    while (gap_marks_.size() < st->gaps) {
      const Pose2 p = session_->history().pose();
      gap_marks_.push_back(Vec2{p.x_m, p.y_m});
      path_view_->setGapMarks(gap_marks_);
    }
    live_label_->setText(tr("%1   gaps: %2   frames lost: %3")
                             .arg(QString::fromStdString(st->state))
                             .arg(st->gaps)
                             .arg(st->dropped_frames));
    live_label_->setStyleSheet(st->state.rfind("streaming", 0) == 0 ? QString()
                                                                    : QStringLiteral("color: #c60; font-weight: bold"));
    return;
  }
  const auto counters = session_->liveCounters();
  live_label_->setVisible(session_->realTime() && counters.has_value());
  if (!counters) return;
  live_label_->setText(tr("lost (queue full): %1   late: %2").arg(counters->overflowed_frames).arg(counters->late_frames));
  // Lost frames are lost motion: the path is wrong from there on. Late ones
  // are only a note (the estimator places them).
  live_label_->setStyleSheet(counters->overflowed_frames > 0 ? QStringLiteral("color: #c00; font-weight: bold")
                                                             : QString());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  settings_->saveLayout(saveGeometry(), saveState());
  session_->close();
  QMainWindow::closeEvent(event);
}

// The calibration wizard (issue 6) and the Surface switcher.
void MainWindow::buildCalibrationMenu() {
  QMenu* menu = menuBar()->addMenu(tr("Cali&bration"));
  menu->addAction(tr("Calibrate…"), this, [this] { openCalibrationWizard(); })->setObjectName(QStringLiteral("action_calibrate"));
  surface_menu_ = new SurfaceMenu(tr("Surface"), menu);
  menu->addMenu(surface_menu_);
  connect(surface_menu_, &SurfaceMenu::chosen, this, [this](const QString& path) {
    SourceSpec spec = session_->spec();
    spec.calibration_path = path.toStdString();
    openSource(spec);
  });
  // The surface tracked with now is the checked one.
  connect(session_, &TrackingSession::sourceChanged, surface_menu_,
          [this] { surface_menu_->setCurrentPath(QString::fromStdString(session_->spec().calibration_path)); });
}

CalibrationWizard* MainWindow::openCalibrationWizard() {
  const SourceSpec& spec = session_->spec();
  CalibrationOptions options;
  options.origin = spec.kind == SourceKind::live        ? WizardOrigin::live
                   : spec.kind == SourceKind::recording ? WizardOrigin::recordings
                                                        : WizardOrigin::simulator;
  if (!spec.simulator_mice_path.empty())
    if (auto robot = load_simulated_robot(spec.simulator_mice_path)) options.robot = std::move(*robot);
  // The current calibration is the one to compare with, and the file a re-check replaces.
  const std::string previous = spec.calibration_path.empty() && spec.kind != SourceKind::simulator
                                   ? settings_->lastCalibration().toStdString()
                                   : spec.calibration_path;
  if (!previous.empty()) {
    if (auto cal = load_calibration(previous)) {
      options.previous = std::move(*cal);
      options.previous_path = previous;
      options.save_path = previous;
    }
  }
  auto* wizard = new CalibrationWizard(std::move(options), this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &CalibrationWizard::saved, this, [this](const QString& path, const QString& surface) {
    SourceSpec next = session_->spec();
    next.calibration_path = path.toStdString();
    if (openSource(next)) showNews(tr("Calibration for %1 saved to %2").arg(surface, path), 15000);
    surface_menu_->setCurrentPath(path);
  });
  wizard->open();
  return wizard;
}

// The calibration being tracked with (else the last one, else ask): its mice's
// ports are what the rule hides.
void MainWindow::showUdevRule() {
  QString path = QString::fromStdString(session_->spec().calibration_path);
  if (path.isEmpty()) path = settings_->lastCalibration();
  if (path.isEmpty()) path = askCalibration();
  if (path.isEmpty()) return;
  auto calibration = load_calibration(path.toStdString());
  if (!calibration) return showError(QString::fromStdString(calibration.error().message));
  auto rule = udev_hide_rule(*calibration, path.toStdString());
  if (!rule) return showError(QString::fromStdString(rule.error().message));
  auto* dialog = new UdevRuleDialog(QString::fromStdString(*rule), QFileInfo(path).fileName(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();
}

}  // namespace odomice::ui
