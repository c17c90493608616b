// MainWindow: assembles the views; owns no maths. (Minimal until the
// desktop-app issue lands: one path plot of the built-in simulator.)
#pragma once

#include <QMainWindow>

class QCustomPlot;

namespace odomice::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

 private:
  QCustomPlot* path_plot_ = nullptr;
};

}  // namespace odomice::ui
