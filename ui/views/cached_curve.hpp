// SPDX-License-Identifier: GPL-3.0-or-later
// CachedCurve: a QCPCurve showing a growing PathDecimator level, drawn from
// a cached image of its finished part. A replot whose view did not change
// (the usual tick: the path grew by a few points) blits the image, strokes
// only the points added since onto it, and draws the newest, provisional
// segment live — instead of stroking an hour of path again (issue 5: the
// pixels of ~720 m of line per curve were what cost 25 ms per replot).
// Any change of range, size, pen or of the data other than appending
// renders the image again (pan/zoom cost a full stroke, once).
//
// show() feeds the curve incrementally too: when the same level is shown
// from the same start, only its new points are added to the curve's data
// (the old per-tick copy of ~100 k points cost ~10 ms). On their way the
// level's points go through a SleeveSimplifier at a fraction of the level's
// tolerance: the level bounds spacing, the sleeve the deviation — stroking
// fewer segments is what makes a pan or zoom of an hour of path fit in a
// frame. A quarter (≤ 0.5 px, ~1 point in 10 on a robot's arcs) for context
// curves (mouse tracks, truth); the estimated path, the curve a user reads,
// at 1/16 (≤ 0.125 px, ~1 in 5): at a quarter its chords on a 0.3 m arc at
// 2 mm/px were 28 px long and each vertex turned 9.2° — it looked polygonal.
//
// Exports (PDF, PNG via savePng, which paint with pmNoCaching) and small
// curves draw as a plain QCPCurve.
#pragma once

#include <QImage>

#include <cstdint>

#include <qcustomplot.h>

#include "model/path_decimator.hpp"
#include "model/sleeve_simplifier.hpp"

namespace odomice::ui {

class CachedCurve : public QCPCurve {
 public:
  // Below this many points a plain stroke is as cheap as the blit.
  static constexpr int kCacheFromPoints = 4000;
  // Sleeve tolerance as a fraction of the drawn level's tolerance.
  static constexpr double kSleeveFraction = 0.25;
  static constexpr double kFineSleeveFraction = 0.0625;

  CachedCurve(QCPAxis* key_axis, QCPAxis* value_axis);

  // Shows `path` at its level for m_per_px / max_px, from its first kept
  // point with append index >= first_index, ending at the newest point.
  void show(const PathDecimator& path, double m_per_px, double max_px, std::size_t first_index = 0);
  void clearPath();

  void setSleeveFraction(double fraction) { sleeve_fraction_ = fraction; }  // applies from the next show()
  void setCaching(bool on) { caching_ = on; }  // off: always a plain QCPCurve (benchmarks, tests)
  std::size_t shownPoints() const { return std::size_t(data()->size()); }
  std::size_t levelPoints() const { return fed_; }  // the level's points shown (before the sleeve)
  // Full renders of the cached image so far (tests: a tick must not cause one).
  std::uint64_t cacheRenders() const { return renders_; }

 protected:
  void draw(QCPPainter* painter) override;

 private:
  struct CacheKey {
    QRect rect;
    QCPRange x, y;
    QPen pen;
    bool antialiased = false;
    qreal dpr = 1.0;
    std::uint64_t data_revision = 0;
    bool operator==(const CacheKey& o) const {
      return rect == o.rect && x == o.x && y == o.y && pen == o.pen && antialiased == o.antialiased &&
             dpr == o.dpr && data_revision == o.data_revision;
    }
  };
  void strokeInto(QCPPainter* painter, int from, int to) const;  // data points [from, to)

  // What show() last fed: which level, from where, how many of its points.
  const PathDecimator* path_ = nullptr;
  const PathDecimator::Level* level_ = nullptr;
  std::uint64_t path_rewrites_ = 0;
  std::size_t from_ = 0, fed_ = 0;
  SleeveSimplifier sleeve_;
  double sleeve_fraction_ = kSleeveFraction;
  double sleeve_tol_m_ = -1.0;  // what sleeve_ was reset with
  int tail_ = 0;  // provisional last data points: the sleeve's pending one, the path's newest
  std::uint64_t data_revision_ = 0;  // +1 on any change but appending

  bool caching_ = true;
  QImage cache_;
  CacheKey cache_key_;
  int cached_points_ = 0;  // data points [0, cached_points_) are in the image
  std::uint64_t renders_ = 0;
};

}  // namespace odomice::ui
