// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/time_plot.hpp"

#include "tracking_session.hpp"

namespace odomice::ui {
namespace {

// Tick labels as time since `origin_s` (TrackingSession::timeOriginS()):
// the graphs keep the stream's clock as keys (what seeks, the cursor and
// the CSV use), the ticks are placed at round numbers of the shown time.
class OriginTicker : public QCPAxisTicker {
 public:
  double origin_s = 0.0;
  void generate(const QCPRange& range, const QLocale& locale, QChar formatChar, int precision,
                QVector<double>& ticks, QVector<double>* subTicks, QVector<QString>* tickLabels) override {
    QCPAxisTicker::generate(range - origin_s, locale, formatChar, precision, ticks, subTicks, tickLabels);
    for (double& t : ticks) t += origin_s;
    if (subTicks)
      for (double& t : *subTicks) t += origin_s;
  }
};

}  // namespace

TimePlot::TimePlot(const TrackingSession* session, QWidget* parent) : QCustomPlot(parent), session_(session) {
  xAxis->setLabel(tr("time (s)"));
  auto ticker = QSharedPointer<OriginTicker>::create();
  ticker_ = ticker.get();
  xAxis->setTicker(ticker);
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  axisRect()->setRangeDrag(Qt::Horizontal);
  axisRect()->setRangeZoom(Qt::Horizontal);
  // The legend is one row above the axis rect, not an inset: inside, any
  // corner covers data (residual spikes, the twist's peaks) sooner or later.
  legend->setVisible(true);
  legend->setFont(QFont(font().family(), 8));
  legend->setBrush(Qt::NoBrush);
  legend->setBorderPen(Qt::NoPen);
  legend->setFillOrder(QCPLegend::foColumnsFirst);
  legend->setMargins(QMargins(4, 1, 4, 1));
  legend->setRowSpacing(0);
  plotLayout()->insertRow(0);
  plotLayout()->addElement(0, 0, legend);
  plotLayout()->setRowStretchFactor(0, 0.001);
  plotLayout()->setRowSpacing(0);
  cursor_ = new QCPItemStraightLine(this);
  cursor_->setPen(QPen(QColor(200, 40, 40), 1, Qt::DashLine));
  connect(this, &QCustomPlot::mouseWheel, this, [this] { follow_time_ = false; });
  connect(this, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
    if (e->buttons() & Qt::LeftButton) follow_time_ = false;
  });
  connect(this, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent* e) {
    emit seekRequested(xAxis->pixelToCoord(e->position().x()));
  });
  connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this](const QCPRange& r) {
    if (!syncing_) emit timeRangeChanged(r);
  });
}

void TimePlot::link(TimePlot* a, TimePlot* b) {
  connect(a, &TimePlot::timeRangeChanged, b, &TimePlot::setTimeRange);
  connect(b, &TimePlot::timeRangeChanged, a, &TimePlot::setTimeRange);
  connect(a, &QCustomPlot::mouseWheel, b, [b] { b->follow_time_ = false; });
  connect(b, &QCustomPlot::mouseWheel, a, [a] { a->follow_time_ = false; });
}

void TimePlot::setTimeRange(const QCPRange& range) {
  syncing_ = true;
  xAxis->setRange(range);
  syncing_ = false;
  rescaleValues();
  replot(QCustomPlot::rpQueuedReplot);
}

void TimePlot::sourceChanged() {
  clearGraphs();
  appended_ = 0;
  revision_ = session_->history().revision();
  rebuildGraphs();
  follow_time_ = true;
  refresh();
}

void TimePlot::followTime() {
  follow_time_ = true;
  refresh();
}

void TimePlot::refresh() {
  const auto& history = session_->history();
  // Steps were taken away (a seek back, a new run): start over. (Comparing
  // sizes missed a seek back that re-ran past the old end within one tick:
  // the cut steps stayed in the graphs beside their re-run.)
  if (history.size() < appended_ || history.revision() != revision_) {
    clearGraphs();
    rebuildGraphs();
    appended_ = 0;
    revision_ = history.revision();
  }
  if (history.size() > appended_) {
    appendSteps(appended_, history.size());
    appended_ = history.size();
  }
  const double now = session_->streamTimeS();
  static_cast<OriginTicker*>(ticker_)->origin_s = session_->timeOriginS();
  cursor_->point1->setCoords(now, 0);
  cursor_->point2->setCoords(now, 1);
  if (follow_time_) {
    const double start = session_->startTimeS();
    const double upper = std::max(now, start + 1.0);
    syncing_ = true;
    xAxis->setRange(std::max(start, upper - kWindowS), upper);
    syncing_ = false;
  }
  rescaleValues();
  replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace odomice::ui
