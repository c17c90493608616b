// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/path_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mouse_colors.hpp"
#include "tracking_session.hpp"
#include "views/cached_curve.hpp"

namespace odomice::ui {
namespace {

struct Bounds {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  void add(double x, double y) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  void add(const PathDecimator& path) {
    const auto& coarse = path.level(path.level_count() - 1);
    for (std::size_t i = 0; i < coarse.x_m.size(); ++i) add(coarse.x_m[i], coarse.y_m[i]);
    if (!path.empty()) add(path.last_x_m(), path.last_y_m());
  }
  bool valid() const { return xmin <= xmax; }
};

}  // namespace

PathView::PathView(const TrackingSession* session, QWidget* parent)
    : QCustomPlot(parent), session_(session) {
  xAxis->setLabel(tr("x (m)"));
  yAxis->setLabel(tr("y (m)"));
  xAxis2->setVisible(true);
  yAxis2->setVisible(true);
  xAxis2->setTickLabels(false);
  yAxis2->setTickLabels(false);
  connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), xAxis2, qOverload<const QCPRange&>(&QCPAxis::setRange));
  connect(yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), yAxis2, qOverload<const QCPRange&>(&QCPAxis::setRange));
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  setNoAntialiasingOnDrag(true);
  // The legend is a block above the plot, not an inset: an inset hid the
  // path or a mouse track in whichever corner it sat (up to 9 entries).
  legend->setVisible(true);
  legend->setFont(QFont(font().family(), 8));
  legend->setBrush(Qt::NoBrush);
  legend->setBorderPen(Qt::NoPen);
  legend->setFillOrder(QCPLegend::foColumnsFirst);
  legend->setWrap(4);
  legend->setMargins(QMargins(4, 1, 4, 1));
  legend->setRowSpacing(0);
  plotLayout()->insertRow(0);
  plotLayout()->addElement(0, 0, legend);
  plotLayout()->setRowStretchFactor(0, 0.001);
  plotLayout()->setRowSpacing(0);

  playfield_ = new QCPItemRect(this);
  playfield_->topLeft->setCoords(kFieldLeft_m, kFieldBottom_m + kFieldH_m);
  playfield_->bottomRight->setCoords(kFieldLeft_m + kFieldW_m, kFieldBottom_m);
  playfield_->setPen(QPen(QColor(60, 140, 60), 2, Qt::DashLine));
  playfield_->setBrush(QColor(60, 140, 60, 18));
  playfield_->setVisible(false);

  truth_ = new CachedCurve(xAxis, yAxis);
  truth_->setName(tr("true path (simulator)"));
  truth_->setPen(QPen(QColor(160, 160, 160), 5));

  overlay_ = new CachedCurve(xAxis, yAxis);
  overlay_->setPen(QPen(QColor(150, 40, 160), 2, Qt::DashLine));
  overlay_->removeFromLegend();

  estimated_ = new CachedCurve(xAxis, yAxis);
  estimated_->setName(tr("estimated path"));
  estimated_->setPen(QPen(QColor(20, 70, 190), 2));
  estimated_->setSleeveFraction(CachedCurve::kFineSleeveFraction);  // round arcs (cached_curve.hpp)

  outliers_ = new QCPCurve(xAxis, yAxis);  // a curve keeps the marks in the order added (a graph sorts by x)
  outliers_->setName(tr("outlier (a mouse rejected)"));
  outliers_->setLineStyle(QCPCurve::lsNone);
  // Translucent dots under the mouse tracks: a faulty mouse has a mark on
  // (nearly) every cell of its track, and opaque marks over it would hide
  // the track they mark; the track line runs on top of a light red band.
  outliers_->setScatterStyle(
      // (ssCircle with a brush: ssDisc fills with the pen's colour; a scatter
      // style without a pen draws with the curve's, so the curve has none.)
      QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::NoPen), QBrush(QColor(220, 30, 30, kMarkAlpha)),
                      kMarkSizePx));
  outliers_->setPen(QPen(Qt::NoPen));

  start_ = new QCPGraph(xAxis, yAxis);
  start_->setName(tr("start"));
  start_->setLineStyle(QCPGraph::lsNone);
  start_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(Qt::black, 1.5), Qt::NoBrush, 12));
  start_->setData(QVector<double>{0.0}, QVector<double>{0.0});

  end_mark_ = new QCPGraph(xAxis, yAxis);
  end_mark_->setName(tr("measured end"));
  end_mark_->setLineStyle(QCPGraph::lsNone);
  end_mark_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, QPen(QColor(200, 0, 120), 2), Qt::NoBrush, 14));
  end_mark_->removeFromLegend();
  end_label_ = new QCPItemText(this);
  end_label_->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  end_label_->position->setType(QCPItemPosition::ptPlotCoords);
  end_label_->setColor(QColor(200, 0, 120));
  end_label_->setVisible(false);

  robot_ = new QCPCurve(xAxis, yAxis);
  robot_->setName(tr("robot"));
  robot_->setPen(QPen(QColor(200, 40, 40), 2));
  robot_->setBrush(QColor(200, 40, 40, 22));
  heading_ = new QCPItemLine(this);
  heading_->setPen(QPen(QColor(200, 40, 40), 2));
  heading_->setHead(QCPLineEnding::esSpikeArrow);

  // Any pan or zoom by the user ends auto-fit; the level of detail follows the zoom.
  connect(this, &QCustomPlot::mousePress, this, [this] { auto_fit_ = false; });
  connect(this, &QCustomPlot::mouseWheel, this, [this] { auto_fit_ = false; });
  connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] {
    if (!in_refresh_) {
      in_refresh_ = true;
      yAxis->setScaleRatio(xAxis, 1.0);
      updateCurves();
      in_refresh_ = false;
    }
  });
  sourceChanged();
}

double PathView::metresPerPixel() const {
  const int w = std::max(axisRect()->width(), 1);
  return xAxis->range().size() / w;
}

void PathView::sourceChanged() {
  tracks_.erase(std::remove(tracks_.begin(), tracks_.end(), nullptr), tracks_.end());
  for (auto* track : tracks_) removePlottable(track);
  tracks_.clear();
  const auto& mice = session_->history().mice();
  for (std::size_t i = 0; i < mice.size(); ++i) {
    auto* track = new CachedCurve(xAxis, yAxis);
    track->setName(whole_tracks_ ? tr("mouse %1 track").arg(i + 1)
                                 : tr("mouse %1 track, last %2 min").arg(i + 1).arg(kRecentTracksS / 60.0));
    track->setPen(QPen(mouse_color(i), 1));
    track->setVisible(show_tracks_);
    if (!show_tracks_) track->removeFromLegend();
    tracks_.push_back(track);
  }
  // Drawing order in the layer: outlier marks, then the tracks over them,
  // then the estimated path.
  outliers_->setLayer(QStringLiteral("main"));
  for (auto* track : tracks_) track->setLayer(QStringLiteral("main"));
  estimated_->setLayer(QStringLiteral("main"));
  clearOverlay();
  marks_seen_ = 0;
  mark_cells_.clear();
  mark_of_.clear();
  outliers_->data()->clear();
  auto_fit_ = true;
  refresh();
}

CachedCurve* PathView::estimatedCurve() const { return estimated_; }
std::size_t PathView::drawnPathPoints() const { return estimated_->shownPoints(); }

void PathView::updateCurves() {
  const double mpp = metresPerPixel();
  constexpr double tol_px = PathDecimator::kDrawTolerancePx;
  const auto& history = session_->history();
  estimated_->show(history.path(), mpp, tol_px);
  // Wide pens are ~20× slower to stroke: long paths get a 1 px pen.
  const bool long_path = estimated_->levelPoints() > PathDecimator::kLongPathPoints;
  estimated_->setPen(QPen(QColor(20, 70, 190), long_path ? PathDecimator::kLongPathPenPx : 2.0));
  estimated_->setAntialiased(!long_path);
  truth_->setAntialiased(!long_path);
  truth_->setPen(long_path ? QPen(QColor(130, 130, 130), 1.0) : QPen(QColor(160, 160, 160), 5.0));
  truth_->show(session_->truthPath(), mpp, tol_px);
  truth_->setVisible(!session_->truth().empty());
  if (truth_->visible()) truth_->addToLegend(); else truth_->removeFromLegend();
  // Mouse tracks are context, not the measurement: coarser on long runs,
  // and by default only the recent ones.
  const std::size_t first = whole_tracks_ ? 0 : history.path_index_at(session_->streamTimeS() - kRecentTracksS);
  for (std::size_t i = 0; i < tracks_.size() && i < history.mouse_count(); ++i) {
    if (!show_tracks_) continue;
    tracks_[i]->show(history.mouse_track(i), mpp, long_path ? 4 * tol_px : tol_px, first);
    tracks_[i]->setAntialiased(!long_path);  // antialiased strokes cost ~3x (bench_gui_replot)
  }
  if (!overlay_path_.empty()) overlay_->show(overlay_path_, mpp, tol_px);
  updateOutlierMarks();
}

void PathView::updateOutlierMarks() {
  // Every outlier step gets a mark within one cell (the status light shows
  // each step; marking only an episode's first step hid long ones), at most
  // one per mouse and cell so an hour of a faulty mouse stays drawable.
  const auto& history = session_->history();
  const auto& marks = history.outliers();
  const double cell_m = kMarkCellPx * metresPerPixel();
  if (cell_m != mark_cell_m_ || history.path_generation() != mark_generation_ || marks.size() < marks_seen_) {
    mark_cell_m_ = cell_m;
    mark_generation_ = history.path_generation();
    marks_seen_ = 0;
    mark_cells_.clear();
    mark_of_.clear();
    outliers_->data()->clear();
  }
  QVector<QCPCurveData> added;
  std::size_t drawn = std::size_t(outliers_->data()->size());
  for (; marks_seen_ < marks.size(); ++marks_seen_) {
    const OutlierMark& m = marks[marks_seen_];
    const auto cx = std::int64_t(std::floor(m.x_m / cell_m)), cy = std::int64_t(std::floor(m.y_m / cell_m));
    const std::uint64_t key = (std::uint64_t(m.mouse) << 56) ^ (std::uint64_t(cx & 0xFFFFFFF) << 28) ^
                              std::uint64_t(cy & 0xFFFFFFF);
    auto [it, fresh] = mark_cells_.try_emplace(key, drawn);
    if (fresh) {
      added.append(QCPCurveData(double(drawn), m.x_m, m.y_m));
      ++drawn;
    }
    mark_of_.push_back(it->second);
  }
  outliers_->data()->add(added, /*alreadySorted=*/true);
}

void PathView::updateRobot(const Pose2& pose) {
  // Outline: the box around the mice, 3 cm margin, at least 20 cm × 20 cm.
  double xmin = -0.1, xmax = 0.1, ymin = -0.1, ymax = 0.1;
  for (const auto& m : session_->history().mice()) {
    xmin = std::min(xmin, m.position_m.x - 0.03);
    xmax = std::max(xmax, m.position_m.x + 0.03);
    ymin = std::min(ymin, m.position_m.y - 0.03);
    ymax = std::max(ymax, m.position_m.y + 0.03);
  }
  const double c = std::cos(pose.phi_rad), s = std::sin(pose.phi_rad);
  auto world = [&](double x, double y) {
    return QPointF(pose.x_m + c * x - s * y, pose.y_m + s * x + c * y);
  };
  const QPointF corners[5] = {world(xmin, ymin), world(xmax, ymin), world(xmax, ymax), world(xmin, ymax),
                              world(xmin, ymin)};
  QVector<double> rx, ry;
  for (const auto& p : corners) {
    rx.append(p.x());
    ry.append(p.y());
  }
  robot_->setData(rx, ry);
  heading_->start->setCoords(world(0, 0));
  heading_->end->setCoords(world(xmax + 0.06, 0));
}

void PathView::updateEndMark() {
  end_mark_->setVisible(end_mark_m_.has_value());
  end_label_->setVisible(end_mark_m_.has_value());
  if (!end_mark_m_) return;
  end_mark_->setData(QVector<double>{end_mark_m_->x}, QVector<double>{end_mark_m_->y});
  const double error_m = *endErrorM();
  const QString text = tr("end error %1 mm").arg(error_m * 1e3, 0, 'f', 1);
  end_label_->position->setCoords(end_mark_m_->x, end_mark_m_->y);
  end_label_->setText(QStringLiteral("  ") + text);
  // Once per change, not per refresh: the status bar keeps its other news.
  if (text != end_text_) emit endErrorChanged(text);
  end_text_ = text;
}

QString PathView::endErrorText() const { return end_mark_m_ ? end_label_->text().trimmed() : QString(); }

std::optional<double> PathView::endErrorM() const {
  if (!end_mark_m_) return std::nullopt;
  const Pose2 p = session_->history().pose();
  return std::hypot(p.x_m - end_mark_m_->x, p.y_m - end_mark_m_->y);
}

void PathView::applyRange() {
  const Pose2 pose = session_->history().pose();
  if (auto_fit_) {
    Bounds b;
    b.add(0.0, 0.0);
    b.add(session_->history().path());
    b.add(session_->truthPath());
    if (!overlay_path_.empty()) b.add(overlay_path_);
    if (end_mark_m_) b.add(end_mark_m_->x, end_mark_m_->y);
    if (playfield_->visible()) {
      b.add(kFieldLeft_m, kFieldBottom_m);
      b.add(kFieldLeft_m + kFieldW_m, kFieldBottom_m + kFieldH_m);
    }
    const double w = std::max(b.xmax - b.xmin, 0.5) * 1.15 + 0.3;
    const double h = std::max(b.ymax - b.ymin, 0.5) * 1.15 + 0.3;
    const double w_px = std::max(axisRect()->width(), 1), h_px = std::max(axisRect()->height(), 1);
    const double mpp = std::max(w / w_px, h / h_px);
    xAxis->setRange((b.xmin + b.xmax) / 2, mpp * w_px, Qt::AlignCenter);
    yAxis->setRange((b.ymin + b.ymax) / 2, mpp * h_px, Qt::AlignCenter);
  } else if (follow_) {
    xAxis->setRange(pose.x_m, xAxis->range().size(), Qt::AlignCenter);
    yAxis->setRange(pose.y_m, yAxis->range().size(), Qt::AlignCenter);
  }
  yAxis->setScaleRatio(xAxis, 1.0);
}

void PathView::refresh() {
  in_refresh_ = true;
  const auto& history = session_->history();
  const Pose2 pose = history.pose();
  applyRange();
  updateCurves();
  updateRobot(pose);
  updateEndMark();
  in_refresh_ = false;
  replot(QCustomPlot::rpQueuedReplot);
}

void PathView::setFollow(bool follow) {
  follow_ = follow;
  if (follow) auto_fit_ = false;
  refresh();
}

void PathView::setShowPlayfield(bool show) {
  playfield_->setVisible(show);
  refresh();
}

void PathView::setShowMouseTracks(bool show) {
  show_tracks_ = show;
  for (auto* track : tracks_) {
    track->setVisible(show);
    if (show) track->addToLegend(); else track->removeFromLegend();
  }
  refresh();
}

void PathView::setWholeMouseTracks(bool whole) {
  whole_tracks_ = whole;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    tracks_[i]->setName(whole ? tr("mouse %1 track").arg(i + 1)
                              : tr("mouse %1 track, last %2 min").arg(i + 1).arg(kRecentTracksS / 60.0));
  refresh();
}

void PathView::fitAll() {
  auto_fit_ = true;
  follow_ = false;
  refresh();
}

void PathView::setOverlay(const std::vector<TimedPose>& path, const QString& label) {
  overlay_path_.clear();
  for (const auto& p : path) overlay_path_.append(p.pose.x_m, p.pose.y_m);
  overlay_final_ = path.empty() ? std::nullopt : std::optional<Pose2>(path.back().pose);
  overlay_->setName(label);
  overlay_->addToLegend();
  overlay_->setVisible(true);
  refresh();
}

void PathView::clearOverlay() {
  overlay_path_.clear();
  overlay_final_.reset();
  overlay_->clearPath();
  overlay_->setVisible(false);
  overlay_->removeFromLegend();
}

void PathView::setEndMark(std::optional<Vec2> measured_end_m) {
  end_mark_m_ = measured_end_m;
  end_text_.clear();
  if (end_mark_m_) end_mark_->addToLegend(); else end_mark_->removeFromLegend();
  refresh();
}

void PathView::resizeEvent(QResizeEvent* event) {
  QCustomPlot::resizeEvent(event);
  refresh();
}

void PathView::setGapMarks(const std::vector<Vec2>& marks_m) {
  if (!gaps_) {
    gaps_ = new QCPGraph(xAxis, yAxis);
    gaps_->setName(tr("connection lost"));
    gaps_->setLineStyle(QCPGraph::lsNone);
    gaps_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(230, 120, 0), 2), Qt::NoBrush, 12));
  }
  QVector<double> x, y;
  for (const Vec2& m : marks_m) {
    x.push_back(m.x);
    y.push_back(m.y);
  }
  gaps_->setData(x, y);
  gap_count_ = marks_m.size();
  if (marks_m.empty()) gaps_->removeFromLegend(); else gaps_->addToLegend();
  replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace odomice::ui
