// MainWindow: assembles the views and binds them to one TrackingSession.
// No logic of its own: the session tracks, the views draw, and one small
// part per job does what the menus ask — SourceChooser (which source, with
// which files), ExportActions, AbRunner, CalibrationActions, RecordAction,
// StatusLine and LiveStatus (the status bar), build_window_actions (where
// each action sits). The window places the docks, wires the session's
// signals to the views and keeps its layout in AppSettings.
#pragma once

#include <QMainWindow>

#include <memory>

#include "source_factory.hpp"

class QCustomPlot;
class QLabel;
class QTableView;

namespace odomice::ui {

class AbRunner;
class AppSettings;
class CalibrationActions;
class CalibrationWizard;
class ExportActions;
class LiveStatus;
class MiceTableModel;
class PathView;
class ReplayBar;
class ResidualPlot;
class SourceChooser;
class SourcePicker;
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
  TwistPlot* twistPlot() const { return twist_plot_; }
  MiceTableModel* miceModel() const { return mice_model_; }
  SourcePicker* sourcePicker() const { return source_picker_; }
  ReplayBar* replayBar() const { return replay_bar_; }
  QLabel* liveLabel() const;

  // The status line's (status_line.hpp): errors stay up against news.
  void showError(const QString& message);
  void showNews(const QString& message, int timeout_ms);

  // What the menu actions do once their dialogs were answered (export_actions.hpp, ab_runner.hpp).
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
  TwistPlot* twist_plot_ = nullptr;
  MiceTableModel* mice_model_ = nullptr;
  QTableView* mice_view_ = nullptr;
  SourcePicker* source_picker_ = nullptr;
  ReplayBar* replay_bar_ = nullptr;
  StatusLine* status_ = nullptr;
  LiveStatus* live_status_ = nullptr;
  SourceChooser* sources_ = nullptr;
  ExportActions* exports_ = nullptr;
  AbRunner* ab_ = nullptr;
  CalibrationActions* calibration_ = nullptr;
};

}  // namespace odomice::ui
