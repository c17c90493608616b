// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/health_timeline.hpp"

#include <QToolTip>

#include <algorithm>
#include <iterator>
#include <limits>
#include <cmath>

#include "health_style.hpp"
#include "tracking_session.hpp"

namespace odomice::ui {

// Draws HealthSpans: row i (mouse i) spans values i ± kHalfRow.
class HealthSpansPlottable : public QCPAbstractPlottable {
 public:
  static constexpr double kHalfRow = 0.36;

  HealthSpansPlottable(QCPAxis* key, QCPAxis* value, const HealthSpans* spans)
      : QCPAbstractPlottable(key, value), spans_(spans) {
    setAntialiasedFill(false);
  }

  double selectTest(const QPointF&, bool, QVariant*) const override { return -1; }
  QCPRange getKeyRange(bool& found, QCP::SignDomain) const override {
    QCPRange r;
    found = false;
    for (std::size_t i = 0; i < spans_->mouse_count(); ++i) {
      const auto& s = spans_->spans(i);
      if (s.empty()) continue;
      r = found ? QCPRange(std::min(r.lower, s.front().start_s), std::max(r.upper, s.back().end_s))
                : QCPRange(s.front().start_s, s.back().end_s);
      found = true;
    }
    return r;
  }
  QCPRange getValueRange(bool& found, QCP::SignDomain, const QCPRange&) const override {
    found = spans_->mouse_count() > 0;
    return QCPRange(-0.5, double(spans_->mouse_count()) - 0.5);
  }

 protected:
  void draw(QCPPainter* painter) override {
    QCPAxis* key = mKeyAxis.data();
    QCPAxis* value = mValueAxis.data();
    if (!key || !value) return;
    painter->setPen(Qt::NoPen);
    const QCPRange shown = key->range();
    for (std::size_t i = 0; i < spans_->mouse_count(); ++i) {
      const double y0 = value->coordToPixel(double(i) - kHalfRow), y1 = value->coordToPixel(double(i) + kHalfRow);
      const double top = std::min(y0, y1), height = std::abs(y1 - y0);
      const auto& spans = spans_->spans(i);
      // From the first span that ends inside the shown range.
      auto it = std::lower_bound(spans.begin(), spans.end(), shown.lower,
                                 [](const HealthSpan& s, double t) { return s.end_s < t; });
      // A pixel column holding several short spans: its most severe state.
      long column = std::numeric_limits<long>::min();
      MouseHealth worst = MouseHealth::ok;
      auto flush = [&] {
        if (column == std::numeric_limits<long>::min()) return;
        painter->setBrush(health_color(worst));
        painter->drawRect(QRectF(double(column), top, 1.0, height));
        column = std::numeric_limits<long>::min();
      };
      for (; it != spans.end() && it->start_s <= shown.upper; ++it) {
        const double x0 = key->coordToPixel(it->start_s), x1 = key->coordToPixel(it->end_s);
        if (x1 - x0 >= 1.0) {
          flush();
          painter->setBrush(health_color(it->health));
          painter->drawRect(QRectF(x0, top, x1 - x0, height));
          continue;
        }
        const long c = long(std::floor(x0));
        if (c != column) {
          flush();
          column = c;
          worst = it->health;
        } else if (severity(it->health) > severity(worst)) {
          worst = it->health;
        }
      }
      flush();
    }
  }
  void drawLegendIcon(QCPPainter*, const QRectF&) const override {}

 private:
  const HealthSpans* spans_;
};

HealthTimeline::HealthTimeline(const TrackingSession* session, QWidget* parent) : TimePlot(session, parent) {
  yAxis->setLabel(tr("mouse"));
  yAxis->setRangeReversed(true);  // mouse 1 on top, as in the table
  yAxis->grid()->setVisible(false);
  yAxis->setSubTicks(false);
  yAxis->setTickLength(0, 0);
  plottable_ = new HealthSpansPlottable(xAxis, yAxis, &spans_);
  plottable_->removeFromLegend();
  // The legend: one swatch per state, in health_style's colours (empty bars
  // draw their brush as the legend icon).
  for (MouseHealth h : kHealthLegendOrder) {
    auto* swatch = new QCPBars(xAxis, yAxis);
    swatch->setName(health_label(h));
    swatch->setBrush(health_color(h));
    swatch->setPen(QPen(health_color(h).darker(130)));
  }
  setMouseTracking(true);
  connect(this, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
    const QString text = describeAt(e->position());
    if (text.isEmpty()) {
      QToolTip::hideText();
    } else {
      QToolTip::showText(e->globalPosition().toPoint(), text, this);
    }
  });
  sourceChanged();
}

void HealthTimeline::resizeEvent(QResizeEvent* event) {
  // The seven states in one row where they fit, else in two (a narrow dock
  // would clip the last ones).
  const int per_row = width() >= 11 * fontMetrics().averageCharWidth() * int(std::size(kHealthLegendOrder))
                          ? int(std::size(kHealthLegendOrder))
                          : 4;
  if (legend->wrap() != per_row) legend->setWrap(per_row);
  TimePlot::resizeEvent(event);
}

void HealthTimeline::alignWith(QCustomPlot* above) {
  // Each plot's margins are its labels' (the mouse names here, the residual
  // numbers there): both take the wider one, so margins only grow and the
  // two layouts settle after one round.
  const auto align = [this, above] {
    const QMargins a = above->axisRect()->margins(), b = axisRect()->margins();
    const int left = std::max(a.left(), b.left()), right = std::max(a.right(), b.right());
    for (QCustomPlot* plot : {static_cast<QCustomPlot*>(this), above}) {
      const QMargins m = plot->axisRect()->minimumMargins();
      if (m.left() == left && m.right() == right) continue;
      plot->axisRect()->setMinimumMargins(QMargins(left, m.top(), right, m.bottom()));
      plot->replot(QCustomPlot::rpQueuedReplot);
    }
  };
  connect(above, &QCustomPlot::afterLayout, this, align);
  connect(this, &QCustomPlot::afterLayout, this, align);
}

int HealthTimeline::preferredHeight(std::size_t mice, int row_px) const {
  // The legend (two rows in a narrow dock), the time axis' ticks and label, and the rows.
  return 3 * fontMetrics().height() + 40 + row_px * int(std::max<std::size_t>(mice, 1));
}

QSize HealthTimeline::sizeHint() const {
  return {400, preferredHeight(spans_.mouse_count(), std::max(14, fontMetrics().height()))};
}

void HealthTimeline::rebuildGraphs() {
  const auto& history = session_->history();
  spans_.reset(history.mouse_count());
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (std::size_t i = 0; i < history.mouse_count(); ++i) ticker->addTick(double(i), tr("mouse %1").arg(i + 1));
  yAxis->setTicker(ticker);
  // Rows of at least 10 px: five mice still fit a 1366×768 screen beside the other docks.
  setMinimumHeight(preferredHeight(history.mouse_count(), 10));
  updateGeometry();
}

void HealthTimeline::appendSteps(std::size_t from, std::size_t to) {
  const auto& history = session_->history();
  const auto& t = history.t_s();
  const auto& duration = history.duration_s();
  for (std::size_t i = 0; i < history.mouse_count() && i < spans_.mouse_count(); ++i) {
    const auto& health = history.health_series(i);
    for (std::size_t s = from; s < to; ++s) spans_.append(i, t[s], duration[s], health[s]);
  }
}

void HealthTimeline::rescaleValues() {
  yAxis->setRange(-0.5, std::max(double(spans_.mouse_count()), 1.0) - 0.5);
}

QString HealthTimeline::describeAt(const QPointF& pixel) const {
  if (!axisRect()->rect().contains(pixel.toPoint())) return {};
  const double row = std::round(yAxis->pixelToCoord(pixel.y()));
  if (row < 0 || row >= double(spans_.mouse_count())) return {};
  const auto mouse = std::size_t(row);
  const HealthSpan* span = spans_.at(mouse, xAxis->pixelToCoord(pixel.x()));
  if (!span) return {};
  const auto& mice = session_->history().mice();
  const QString name = mouse < mice.size() && !mice[mouse].device.name.empty()
                           ? QString::fromStdString(mice[mouse].device.name)
                           : tr("mouse %1").arg(mouse + 1);
  const double origin = session_->timeOriginS();
  return tr("mouse %1 (%2): %3 from %4 s to %5 s\n%6")
      .arg(mouse + 1)
      .arg(name, health_label(span->health))
      .arg(span->start_s - origin, 0, 'f', 2)
      .arg(span->end_s - origin, 0, 'f', 2)
      .arg(health_reason(span->health));
}

}  // namespace odomice::ui
