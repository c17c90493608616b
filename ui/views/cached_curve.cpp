// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/cached_curve.hpp"

#include <algorithm>

namespace odomice::ui {

CachedCurve::CachedCurve(QCPAxis* key_axis, QCPAxis* value_axis) : QCPCurve(key_axis, value_axis) {}

void CachedCurve::clearPath() {
  data()->clear();
  path_ = nullptr;
  level_ = nullptr;
  fed_ = 0;
  tail_ = 0;
  ++data_revision_;
}

void CachedCurve::show(const PathDecimator& path, double m_per_px, double max_px, std::size_t first_index) {
  const PathDecimator::Level& level = path.level_for(m_per_px, max_px);
  const std::size_t from =
      std::size_t(std::lower_bound(level.index.begin(), level.index.end(), first_index) - level.index.begin());
  const double sleeve_tol_m = level.tolerance_m * sleeve_fraction_;
  const bool appending = path_ == &path && level_ == &level && path_rewrites_ == path.rewrites() &&
                         from_ == from && level.x_m.size() >= from + fed_ && sleeve_tol_m == sleeve_tol_m_;
  if (!appending) {
    clearPath();
    path_ = &path;
    level_ = &level;
    path_rewrites_ = path.rewrites();
    from_ = from;
    sleeve_.reset(sleeve_tol_m);
    sleeve_tol_m_ = sleeve_tol_m;
  } else if (tail_ > 0) {
    // The provisional end moves on. (A data point's key is its place in the data.)
    data()->removeAfter(double(data()->size() - tail_) - 0.5);
    tail_ = 0;
  }
  QVector<QCPCurveData> added;
  double t = double(data()->size());
  double kx, ky;
  for (std::size_t i = from_ + fed_; i < level.x_m.size(); ++i)
    if (sleeve_.add(level.x_m[i], level.y_m[i], kx, ky)) added.append(QCPCurveData(t++, kx, ky));
  fed_ = level.x_m.size() - from_;
  if (sleeve_.pending(kx, ky)) {
    added.append(QCPCurveData(t++, kx, ky));
    ++tail_;
  }
  const bool newest_kept = !level.index.empty() && level.index.back() + 1 == path.appended();
  if (!path.empty() && !newest_kept) {
    added.append(QCPCurveData(t, path.last_x_m(), path.last_y_m()));
    ++tail_;
  }
  data()->add(added, /*alreadySorted=*/true);
}

void CachedCurve::strokeInto(QCPPainter* painter, int from, int to) const {
  if (to - from < 2) return;
  QVector<QPointF> lines;
  getCurveLines(&lines, QCPDataRange(from, to), pen().widthF());
  drawCurveLine(painter, lines);
}

void CachedCurve::draw(QCPPainter* painter) {
  const int n = data()->size();
  const bool exporting = painter->modes().testFlag(QCPPainter::pmVectorized) ||
                         painter->modes().testFlag(QCPPainter::pmNoCaching);
  if (!caching_ || exporting || n < kCacheFromPoints || lineStyle() != lsLine || brush().style() != Qt::NoBrush ||
      !scatterStyle().isNone() || selected()) {
    if (!exporting) cache_ = QImage();  // an export leaves the on-screen cache as it is
    QCPCurve::draw(painter);
    return;
  }
  const int stable = n - tail_;
  const QRect viewport = mParentPlot->viewport();
  const qreal dpr = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
  const CacheKey key{keyAxis()->axisRect()->rect(), keyAxis()->range(), valueAxis()->range(), pen(), antialiased(),
                     dpr, data_revision_};
  if (cache_.isNull() || !(key == cache_key_)) {
    cache_ = QImage(viewport.size() * dpr, QImage::Format_ARGB32_Premultiplied);
    cache_.setDevicePixelRatio(dpr);
    cache_.fill(Qt::transparent);
    cache_key_ = key;
    cached_points_ = 0;
    ++renders_;
  }
  if (stable > cached_points_) {
    // Continue the finished part from its last point: the image is what
    // stroking data [0, stable) at once gives.
    QCPPainter image_painter(&cache_);
    image_painter.translate(-viewport.topLeft());
    image_painter.setClipRect(clipRect());
    applyDefaultAntialiasingHint(&image_painter);
    image_painter.setPen(pen());
    image_painter.setBrush(Qt::NoBrush);
    strokeInto(&image_painter, std::max(cached_points_ - 1, 0), stable);
    cached_points_ = stable;
  }
  painter->drawImage(QPointF(viewport.topLeft()), cache_);
  if (tail_ > 0 && stable >= 1) {
    painter->setPen(pen());
    painter->setBrush(Qt::NoBrush);
    strokeInto(painter, stable - 1, n);
  }
}

}  // namespace odomice::ui
