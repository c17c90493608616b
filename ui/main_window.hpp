// MainWindow: assembles the views and binds them to one TrackingSession.
// No maths here: the session tracks, the views draw, the dialogs ask; the
// window wires signals, asks for file names and shows every error in the
// status bar (never only on stderr).
#pragma once

#include <QMainWindow>
#include <QElapsedTimer>
#include <QPointer>

#include <atomic>
#include <memory>

#include "source_factory.hpp"

class QAction;
class QLabel;
class QMenu;
class QTableView;
class QThread;

namespace odomice::ui {

class AppSettings;
class CalibrationWizard;
class SurfaceMenu;
class MiceTableModel;
class PathView;
class ReplayBar;
class ResidualPlot;
class SourcePicker;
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

  void showError(const QString& message);
  // Status news the user did not ask for (end of a run, a background job):
  // never hides an error or warning shown less than kKeepProblemMs ago.
  void showNews(const QString& message, int timeout_ms);
  static constexpr int kKeepProblemMs = 30000;

  // What the menu actions do once their dialogs were answered (the actions
  // ask for file names, then call these). Errors go to showError().
  bool exportCsvTo(const QString& path);
  bool exportMcapTo(const QString& path);  // File → Export run as MCAP…
  bool exportPlotTo(QWidget* plot, const QString& path);
  // A/B: re-runs the current source as `b` on a worker thread and overlays
  // its path; abFinished() tells when it is drawn (or failed).
  void runAbWith(const SourceSpec& b, const QString& label);
  QLabel* liveLabel() const { return live_label_; }
  // Calibration menu: opens the wizard on the current source kind, comparing
  // with (and by default replacing) the current calibration; on save the
  // window tracks with the new file.
  CalibrationWizard* openCalibrationWizard();

 signals:
  void abFinished(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildToolbar();
  void buildCalibrationMenu();
  void onSourceChanged();
  void onUpdated();
  void pickSource(SourceKind kind);
  void chooseCalibration();
  void openRecordingDialog();
  void toggleRecording(bool on);
  void exportCsv();
  void exportMcap();
  void exportPlot(QWidget* plot, const QString& what);
  void runAb();
  void markEnd();
  void rebuildRecentMenu();
  void showLiveCounters();
  QString askCalibration();
  void showUdevRule();  // Hide calibrated mice from the desktop… (udev_rule_dialog.hpp)

  TrackingSession* session_;
  std::unique_ptr<AppSettings> settings_;
  PathView* path_view_ = nullptr;
  ResidualPlot* residual_plot_ = nullptr;
  TwistPlot* twist_plot_ = nullptr;
  MiceTableModel* mice_model_ = nullptr;
  QTableView* mice_view_ = nullptr;
  SourcePicker* source_picker_ = nullptr;
  ReplayBar* replay_bar_ = nullptr;
  QLabel* pose_label_ = nullptr;
  QLabel* recording_label_ = nullptr;
  QLabel* live_label_ = nullptr;
  QElapsedTimer problem_shown_;
  QMenu* recent_menu_ = nullptr;
  SurfaceMenu* surface_menu_ = nullptr;
  QAction* record_action_ = nullptr;
  QAction* follow_action_ = nullptr;
  QPointer<QThread> ab_thread_;
  bool ab_running_ = false;  // until its result (or error) is shown
  std::shared_ptr<std::atomic<bool>> ab_cancel_;
  std::vector<Vec2> gap_marks_;  // remote source: where its connection was lost
};

}  // namespace odomice::ui
