// MainWindow: assembles the views; owns no maths. (Minimal until the
// desktop-app issue lands: the path of the built-in simulated robot, live.)
#pragma once

#include <QMainWindow>

class QCustomPlot;
class QCPCurve;
class QCPGraph;

namespace odomice::ui {

class TrackingSession;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(TrackingSession* session, QWidget* parent = nullptr);

 private:
  void replot();

  TrackingSession* session_;
  QCustomPlot* path_plot_ = nullptr;
  QCPCurve* estimated_ = nullptr;
  QCPCurve* truth_ = nullptr;
  QCPGraph* robot_ = nullptr;
};

}  // namespace odomice::ui
