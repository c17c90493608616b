#include "main_window.hpp"

#include <qcustomplot.h>

namespace odomice::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(QStringLiteral("odomice — simulated robot"));
  path_plot_ = new QCustomPlot(this);
  path_plot_->xAxis->setLabel(QStringLiteral("x (m)"));
  path_plot_->yAxis->setLabel(QStringLiteral("y (m)"));
  setCentralWidget(path_plot_);
  resize(900, 650);
}

}  // namespace odomice::ui
