// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.hpp"

#include <QCloseEvent>
#include <QDockWidget>
#include <QHeaderView>
#include <QScreen>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QVBoxLayout>

#include "actions/ab_compare_action.hpp"
#include "actions/calibration_actions.hpp"
#include "actions/export_actions.hpp"
#include "actions/record_action.hpp"
#include "actions/source_actions.hpp"
#include "actions/window_actions.hpp"
#include "app_settings.hpp"
#include "tracking_session.hpp"
#include "views/feed_line.hpp"
#include "views/health_timeline.hpp"
#include "views/live_status.hpp"
#include "views/mice_table_model.hpp"
#include "views/path_view.hpp"
#include "views/replay_bar.hpp"
#include "views/residual_plot.hpp"
#include "views/source_combo.hpp"
#include "views/speed_gauge.hpp"
#include "views/status_line.hpp"
#include "views/twist_plot.hpp"

namespace odomice::ui {
namespace {

// Widgets stacked in one dock, the first taking the spare height.
QWidget* stacked(QWidget* parent, std::initializer_list<QWidget*> widgets) {
  auto* box = new QWidget(parent);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  int stretch = 1;
  for (QWidget* w : widgets) {
    layout->addWidget(w, stretch);
    stretch = 0;
  }
  return box;
}

QDockWidget* dock(QMainWindow* window, const QString& title, const QString& name, QWidget* widget) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name);  // saveState() needs it
  d->setWidget(widget);
  window->addDockWidget(Qt::RightDockWidgetArea, d);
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
  mice_view_->verticalHeader()->setDefaultSectionSize(mice_view_->fontMetrics().height() + 8);
  mice_view_->horizontalHeader()->setStretchLastSection(true);
  mice_view_->setMinimumWidth(500);
  mice_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  speed_gauge_ = new SpeedGauge(session, this);
  residual_plot_ = new ResidualPlot(session, this);
  health_timeline_ = new HealthTimeline(session, this);
  twist_plot_ = new TwistPlot(session, this);
  TimePlot::link(residual_plot_, twist_plot_);
  TimePlot::link(residual_plot_, health_timeline_);
  TimePlot::link(health_timeline_, twist_plot_);
  health_timeline_->alignWith(residual_plot_);
  // Small enough minimums that the window fits a 1366×768 screen.
  residual_plot_->setMinimumHeight(110);
  twist_plot_->setMinimumHeight(110);

  feed_line_ = new FeedLine(session, this);
  auto* mice_dock =
      dock(this, tr("Mice"), QStringLiteral("mice_dock"), stacked(this, {mice_view_, feed_line_, speed_gauge_}));
  auto* residual_dock = dock(this, tr("Residuals and health"), QStringLiteral("residual_dock"),
                             stacked(this, {residual_plot_, health_timeline_}));
  auto* twist_dock = dock(this, tr("Twist"), QStringLiteral("twist_dock"), twist_plot_);
  splitDockWidget(mice_dock, residual_dock, Qt::Vertical);
  splitDockWidget(residual_dock, twist_dock, Qt::Vertical);

  // Status bar, left to right: live reader / robot connection, recording mark, pose.
  live_status_ = new LiveStatus(session, path_view_, statusBar());
  status_ = new StatusLine(statusBar());

  source_combo_ = new SourceCombo(this);
  replay_bar_ = new ReplayBar(session, this);
  sources_ = new SourceActions(session, settings_.get(), source_combo_, status_, this);
  exports_ = new ExportActions(session, settings_.get(), status_, this);
  ab_ = new AbCompareAction(session, settings_.get(), path_view_, status_, this);
  calibration_ = new CalibrationActions(session, settings_.get(), sources_, status_, this);
  WindowParts parts;
  parts.session = session;
  parts.path_view = path_view_;
  parts.residual_plot = residual_plot_;
  parts.twist_plot = twist_plot_;
  parts.source_combo = source_combo_;
  parts.replay_bar = replay_bar_;
  parts.sources = sources_;
  parts.exports = exports_;
  parts.ab = ab_;
  parts.calibration = calibration_;
  parts.record = new RecordAction(style()->standardIcon(QStyle::SP_DialogSaveButton), session, settings_.get(),
                                  status_, this);
  parts.dock_toggles = {mice_dock->toggleViewAction(), residual_dock->toggleViewAction(), twist_dock->toggleViewAction()};
  build_window_actions(this, parts);

  connect(replay_bar_, &ReplayBar::pauseRequested, session, &TrackingSession::setPaused);
  connect(replay_bar_, &ReplayBar::speedRequested, session, &TrackingSession::setSpeed);
  connect(replay_bar_, &ReplayBar::seekRequested, session, &TrackingSession::seek);
  connect(residual_plot_, &TimePlot::seekRequested, session, &TrackingSession::seek);
  connect(health_timeline_, &TimePlot::seekRequested, session, &TrackingSession::seek);
  connect(twist_plot_, &TimePlot::seekRequested, session, &TrackingSession::seek);
  connect(session, &TrackingSession::sourceChanged, this, &MainWindow::onSourceChanged);
  connect(session, &TrackingSession::updated, this, &MainWindow::onUpdated);
  connect(session, &TrackingSession::failed, status_, &StatusLine::showError);
  connect(session, &TrackingSession::finished, this,
          [this] {
            status_->showNews(tr("End of %1").arg(session_->description()), 10000);
            feed_line_->refresh();  // updated() came just before the run was marked finished
            mice_model_->refresh();
          });
  connect(path_view_, &PathView::endErrorChanged, status_, [this](const QString& text) { status_->showReply(text, 10000); });
  connect(ab_, &AbCompareAction::finished, this, &MainWindow::abFinished);

  // First run: 1380×860, or the screen's available area when smaller (a
  // 1366×768 laptop).
  if (!restoreGeometry(settings_->geometry()))
    resize(QSize(1380, 860).boundedTo(screen() ? screen()->availableSize() : QSize(1380, 860)));
  // First run: the table needs a row per mouse, the plots the rest.
  if (!restoreState(settings_->windowState()))
    resizeDocks({mice_dock, residual_dock, twist_dock}, {190, 460, 210}, Qt::Vertical);
  onSourceChanged();
}

MainWindow::~MainWindow() = default;

bool MainWindow::openSource(const SourceSpec& spec) { return sources_->open(spec); }
QLabel* MainWindow::liveLabel() const { return live_status_->label(); }
QLabel* MainWindow::feedLine() const { return feed_line_; }
void MainWindow::showError(const QString& message) { status_->showError(message); }
void MainWindow::showNews(const QString& message, int timeout_ms) { status_->showNews(message, timeout_ms); }
bool MainWindow::exportCsvTo(const QString& path) { return exports_->exportCsvTo(path); }
bool MainWindow::exportMcapTo(const QString& path) { return exports_->exportMcapTo(path); }
bool MainWindow::exportPlotTo(QCustomPlot* plot, const QString& path) { return exports_->exportPlotTo(plot, path); }
void MainWindow::runAbWith(const SourceSpec& b, const QString& label) { ab_->runWith(b, label); }
CalibrationWizard* MainWindow::openCalibrationWizard() { return calibration_->openWizard(); }

void MainWindow::onSourceChanged() {
  live_status_->sourceChanged();
  const QString calibration = session_->calibrationLabel();
  // The application's display name ("odomice") is appended by Qt: not here too.
  setWindowTitle(session_->isOpen() ? tr("%1 — calibration %2").arg(session_->description(), calibration) : QString());
  source_combo_->setCurrentKind(session_->spec().kind);
  mice_model_->reload();
  mice_view_->resizeColumnsToContents();
  // Every mouse's row in sight without scrolling.
  mice_view_->setMinimumHeight(mice_view_->horizontalHeader()->height() + 2 * mice_view_->frameWidth() +
                               mice_view_->verticalHeader()->length());
  path_view_->sourceChanged();
  residual_plot_->sourceChanged();
  health_timeline_->sourceChanged();
  twist_plot_->sourceChanged();
  speed_gauge_->sourceChanged();
  replay_bar_->refresh();
  live_status_->refresh();
  feed_line_->refresh();
  path_view_->estimatedCurve()->setName(tr("estimated path (A: %1, %2)")
                                            .arg(calibration, QString::fromUtf8(to_string(session_->spec().estimator.method))));
}

void MainWindow::onUpdated() {
  path_view_->refresh();
  residual_plot_->refresh();
  health_timeline_->refresh();
  twist_plot_->refresh();
  mice_model_->refresh();
  speed_gauge_->refresh();
  status_->showCoasting(session_->history().last_coasted(), session_->history().coasted_steps());
  replay_bar_->refresh();
  live_status_->refresh();
  feed_line_->refresh();
  status_->showPose(session_->history().pose());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  settings_->saveLayout(saveGeometry(), saveState());
  session_->close();
  QMainWindow::closeEvent(event);
}

}  // namespace odomice::ui
