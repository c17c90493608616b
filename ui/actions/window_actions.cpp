// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/window_actions.hpp"

#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QStyle>
#include <QToolBar>

#include "actions/ab_compare_action.hpp"
#include "actions/calibration_actions.hpp"
#include "actions/export_actions.hpp"
#include "actions/record_action.hpp"
#include "actions/simulator_actions.hpp"
#include "actions/source_actions.hpp"
#include "dialogs/end_mark_dialog.hpp"
#include "tracking_session.hpp"
#include "views/path_view.hpp"
#include "views/replay_bar.hpp"
#include "views/residual_plot.hpp"
#include "views/source_combo.hpp"
#include "views/twist_plot.hpp"

namespace odomice::ui {
namespace {

QAction* named(QAction* action, const char* name) {
  action->setObjectName(QString::fromLatin1(name));  // tests find actions by name
  return action;
}

// Source: the source combo, calibration, record, replay controls. View: follow, fit, reset pose.
QAction* build_toolbars(QMainWindow* w, const WindowParts& p) {
  auto* bar = w->addToolBar(QObject::tr("Source"));
  bar->setObjectName(QStringLiteral("source_toolbar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addWidget(new QLabel(QObject::tr(" Source: "), bar));
  bar->addWidget(p.source_combo);
  bar->addAction(w->style()->standardIcon(QStyle::SP_FileDialogDetailedView), QObject::tr("Calibration…"), p.sources,
                 &SourceActions::chooseCalibration)
      ->setToolTip(QObject::tr("Track with another calibration file"));
  bar->addAction(p.record);
  bar->addSeparator();
  bar->addWidget(p.replay_bar);

  auto* view_bar = w->addToolBar(QObject::tr("View"));
  view_bar->setObjectName(QStringLiteral("view_toolbar"));
  QAction* follow = view_bar->addAction(QObject::tr("Follow"));
  follow->setCheckable(true);
  follow->setToolTip(QObject::tr("Keep the robot centred"));
  QObject::connect(follow, &QAction::toggled, p.path_view, &PathView::setFollow);
  view_bar->addAction(QObject::tr("Fit"), p.path_view, [p, follow] {
    const QSignalBlocker block(follow);
    follow->setChecked(false);
    p.path_view->fitAll();
    p.residual_plot->followTime();
    p.twist_plot->followTime();
  })->setToolTip(QObject::tr("Show the whole path"));
  view_bar->addAction(QObject::tr("Reset pose"), p.session, &TrackingSession::resetPose)
      ->setToolTip(QObject::tr("Restart the path at (0, 0, 0) here"));
  return follow;
}

void build_file_menu(QMainWindow* w, const WindowParts& p) {
  QMenu* file = w->menuBar()->addMenu(QObject::tr("&File"));
  file->addAction(QObject::tr("Open &recording…"), QKeySequence::Open, p.sources, &SourceActions::openRecordingDialog);
  QMenu* recent = file->addMenu(QObject::tr("Recent recordings"));
  recent->setObjectName(QStringLiteral("recent_menu"));
  p.sources->setRecentMenu(recent);
  SourceActions* sources = p.sources;
  file->addAction(QObject::tr("&Simulator"), sources, [sources] { sources->pick(SourceKind::simulator); });
  file->addAction(QObject::tr("&Live mice"), sources, [sources] { sources->pick(SourceKind::live); });
  named(file->addAction(QObject::tr("Connect to &robot…"), sources, [sources] { sources->pick(SourceKind::remote); }),
        "action_connect_robot");
  file->addAction(QObject::tr("&Calibration…"), sources, &SourceActions::chooseCalibration);
  named(file->addAction(QObject::tr("&Hide calibrated mice from the desktop…"), p.calibration,
                        &CalibrationActions::showUdevRule),
        "action_udev_rule");
  file->addSeparator();
  file->addAction(p.record);
  ExportActions* exports = p.exports;
  named(file->addAction(QObject::tr("Export path &CSV…"), exports, &ExportActions::exportCsv), "action_export_csv");
  named(file->addAction(QObject::tr("Export run as &MCAP…"), exports, &ExportActions::exportMcap), "action_export_mcap");
  QMenu* plots = file->addMenu(QObject::tr("Export &plot"));
  named(plots->addAction(QObject::tr("Path…"), exports, [exports, p] { exports->exportPlot(p.path_view, QObject::tr("path")); }),
        "action_export_path_plot");
  named(plots->addAction(QObject::tr("Residuals…"), exports,
                         [exports, p] { exports->exportPlot(p.residual_plot, QObject::tr("residuals")); }),
        "action_export_residual_plot");
  named(plots->addAction(QObject::tr("Twist…"), exports, [exports, p] { exports->exportPlot(p.twist_plot, QObject::tr("twist")); }),
        "action_export_twist_plot");
  file->addSeparator();
  file->addAction(QObject::tr("&Quit"), QKeySequence::Quit, w, &QWidget::close);
}

void build_view_menu(QMainWindow* w, const WindowParts& p, QAction* follow) {
  QMenu* view = w->menuBar()->addMenu(QObject::tr("&View"));
  view->addAction(follow);
  QAction* field = view->addAction(QObject::tr("Playfield 3 × 2 m"));
  field->setCheckable(true);
  QObject::connect(field, &QAction::toggled, p.path_view, &PathView::setShowPlayfield);
  QAction* tracks = view->addAction(QObject::tr("Mouse tracks"));
  tracks->setCheckable(true);
  tracks->setChecked(true);
  QObject::connect(tracks, &QAction::toggled, p.path_view, &PathView::setShowMouseTracks);
  QAction* whole = named(view->addAction(QObject::tr("Whole mouse tracks (not only the last 2 min)")),
                         "action_whole_mouse_tracks");
  whole->setCheckable(true);
  QObject::connect(whole, &QAction::toggled, p.path_view, &PathView::setWholeMouseTracks);
}

void build_analysis_menu(QMainWindow* w, const WindowParts& p) {
  QMenu* analysis = w->menuBar()->addMenu(QObject::tr("&Analysis"));
  PathView* path = p.path_view;
  named(analysis->addAction(QObject::tr("A/B: re-run with another calibration or method…"), p.ab,
                            &AbCompareAction::ask),
        "action_ab");
  analysis->addAction(QObject::tr("Clear A/B overlay"), path, [path] {
    path->clearOverlay();
    path->refresh();
  });
  analysis->addSeparator();
  TrackingSession* session = p.session;
  named(analysis->addAction(QObject::tr("Mark measured end position…"), path, [w, path, session] {
          const Pose2 pose = session->history().pose();
          if (auto mark = ask_end_mark(w, Vec2{pose.x_m, pose.y_m})) path->setEndMark(mark);
        }),
        "action_mark_end");
  analysis->addAction(QObject::tr("Clear end mark"), path, [path] { path->setEndMark(std::nullopt); });
}

}  // namespace

void build_window_actions(QMainWindow* window, const WindowParts& parts) {
  QAction* follow = build_toolbars(window, parts);
  build_file_menu(window, parts);
  build_view_menu(window, parts, follow);
  build_analysis_menu(window, parts);
  (new SimulatorActions(parts.session, parts.sources, window))->addMenu(window->menuBar());
  parts.calibration->addMenu(window->menuBar());
  window->menuBar()->addMenu(QObject::tr("&Window"))->addActions(parts.dock_toggles);
}

}  // namespace odomice::ui
