#include "main_window.hpp"

#include <QStatusBar>

#include <algorithm>

#include <qcustomplot.h>

#include "tracking_session.hpp"

namespace odomice::ui {
namespace {

// Shows every point with a metre as long in x as in y (a path must not look
// squashed), at least a 1 m square, with a margin.
void fit_equal_scale(QCustomPlot& plot, const QVector<double>& x1, const QVector<double>& y1,
                     const QVector<double>& x2, const QVector<double>& y2) {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  auto extend = [&](const QVector<double>& xs, const QVector<double>& ys) {
    for (qsizetype i = 0; i < xs.size() && i < ys.size(); ++i) {
      xmin = std::min(xmin, xs[i]);
      xmax = std::max(xmax, xs[i]);
      ymin = std::min(ymin, ys[i]);
      ymax = std::max(ymax, ys[i]);
    }
  };
  extend(x1, y1);
  extend(x2, y2);
  const QRect area = plot.axisRect()->rect();
  const double w_px = std::max(area.width(), 1), h_px = std::max(area.height(), 1);
  const double x_m = std::max(xmax - xmin, 1.0) * 1.1, y_m = std::max(ymax - ymin, 1.0) * 1.1;
  const double m_per_px = std::max(x_m / w_px, y_m / h_px);
  plot.xAxis->setRange((xmin + xmax) / 2, m_per_px * w_px, Qt::AlignCenter);
  plot.yAxis->setRange((ymin + ymax) / 2, m_per_px * h_px, Qt::AlignCenter);
}

}  // namespace

MainWindow::MainWindow(TrackingSession* session, QWidget* parent)
    : QMainWindow(parent), session_(session) {
  setWindowTitle(QStringLiteral("odomice — %1").arg(session->description()));
  path_plot_ = new QCustomPlot(this);
  path_plot_->xAxis->setLabel(QStringLiteral("x (m)"));
  path_plot_->yAxis->setLabel(QStringLiteral("y (m)"));
  path_plot_->legend->setVisible(true);
  path_plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

  truth_ = new QCPCurve(path_plot_->xAxis, path_plot_->yAxis);
  truth_->setName(QStringLiteral("true path (simulator)"));
  truth_->setPen(QPen(QColor(150, 150, 150), 4));

  estimated_ = new QCPCurve(path_plot_->xAxis, path_plot_->yAxis);
  estimated_->setName(QStringLiteral("estimated path"));
  estimated_->setPen(QPen(QColor(20, 90, 200), 2));

  robot_ = path_plot_->addGraph();
  robot_->setName(QStringLiteral("robot now"));
  robot_->setLineStyle(QCPGraph::lsNone);
  robot_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(200, 40, 40), 10));

  setCentralWidget(path_plot_);
  resize(900, 650);

  // Replots are coalesced: the session reports at most once per timer tick.
  connect(session, &TrackingSession::updated, this, &MainWindow::replot);
  connect(session, &TrackingSession::failed, this,
          [this](const QString& message) { statusBar()->showMessage(message); });
  connect(session, &TrackingSession::finished, this,
          [this] { statusBar()->showMessage(QStringLiteral("End of %1").arg(session_->description())); });
  replot();
}

void MainWindow::replot() {
  estimated_->setData(session_->estimated_x(), session_->estimated_y());
  // The truth is drawn only as far as the robot has come.
  const auto& truth = session_->truth();
  QVector<double> tx, ty;
  for (const auto& p : truth) {
    if (p.t_s > session_->stream_time_s()) break;
    tx.append(p.pose.x_m);
    ty.append(p.pose.y_m);
  }
  truth_->setData(tx, ty);
  const Pose2 now = session_->pose();
  robot_->setData(QVector<double>{now.x_m}, QVector<double>{now.y_m});
  fit_equal_scale(*path_plot_, tx, ty, session_->estimated_x(), session_->estimated_y());
  const Pose2& p = now;
  statusBar()->showMessage(QStringLiteral("pose x %1 m, y %2 m, φ %3°")
                               .arg(p.x_m, 0, 'f', 3)
                               .arg(p.y_m, 0, 'f', 3)
                               .arg(p.phi_rad * 180.0 / 3.14159265358979, 0, 'f', 1));
  path_plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace odomice::ui
