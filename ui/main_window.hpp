// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: assembles the views and binds them to one TrackingSession.
// No logic of its own: the session tracks, the views draw (views/), and one
// small part per job does what the menus ask (actions/) — SourceActions
// (which source, with which files), ExportActions, AbCompareAction,
// CalibrationActions, RecordAction — with StatusLine and LiveStatus in the
// status bar and build_window_actions placing each action. The window
// places the docks, wires the session's signals to the views and keeps its
// layout in AppSettings.
#pragma once

#include <QMainWindow>

#include <memory>

#include "model/source_opening.hpp"

class QCustomPlot;
class QLabel;
class QTableView;

namespace odomice::ui {

class AbCompareAction;
class AppSettings;
class CalibrationActions;
class CalibrationWizard;
class ExportActions;
class FeedLine;
class HealthTimeline;
class LiveStatus;
class MiceTableModel;
class PathView;
class ReplayBar;
class ResidualPlot;
class SourceActions;
class SourceCombo;
class SpeedGauge;
class StatusLine;
class TrackingSession;
class TwistPlot;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(TrackingSession* session, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens `spec` in the session, remembering files in the settings.
  bool openSource(const SourceSpec& spec);

  PathView* pathView() const { return path_view_; }
  ResidualPlot* residualPlot() const { return residual_plot_; }
  HealthTimeline* healthTimeline() const { return health_timeline_; }
  SpeedGauge* speedGauge() const { return speed_gauge_; }
  StatusLine* statusLine() const { return status_; }
  TwistPlot* twistPlot() const { return twist_plot_; }
  MiceTableModel* miceModel() const { return mice_model_; }
  SourceCombo* sourceCombo() const { return source_combo_; }
  ReplayBar* replayBar() const { return replay_bar_; }
  QLabel* liveLabel() const;
  QLabel* feedLine() const;  // above the mice table: why its values are not current

  // The status line's (views/status_line.hpp): errors stay up against news.
  void showError(const QString& message);
  void showNews(const QString& message, int timeout_ms);

  // What the menu actions do once their dialogs were answered
  // (actions/export_actions.hpp, actions/ab_compare_action.hpp).
  bool exportCsvTo(const QString& path);
  bool exportMcapTo(const QString& path);
  bool exportPlotTo(QCustomPlot* plot, const QString& path);
  void runAbWith(const SourceSpec& b, const QString& label);  // abFinished() tells when drawn (or failed)
  CalibrationWizard* openCalibrationWizard();

 signals:
  void abFinished(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void onSourceChanged();
  void onUpdated();

  TrackingSession* session_;
  std::unique_ptr<AppSettings> settings_;
  PathView* path_view_ = nullptr;
  ResidualPlot* residual_plot_ = nullptr;
  HealthTimeline* health_timeline_ = nullptr;
  SpeedGauge* speed_gauge_ = nullptr;
  TwistPlot* twist_plot_ = nullptr;
  MiceTableModel* mice_model_ = nullptr;
  QTableView* mice_view_ = nullptr;
  SourceCombo* source_combo_ = nullptr;
  ReplayBar* replay_bar_ = nullptr;
  StatusLine* status_ = nullptr;
  LiveStatus* live_status_ = nullptr;
  FeedLine* feed_line_ = nullptr;
  SourceActions* sources_ = nullptr;
  ExportActions* exports_ = nullptr;
  AbCompareAction* ab_ = nullptr;
  CalibrationActions* calibration_ = nullptr;
};

}  // namespace odomice::ui
