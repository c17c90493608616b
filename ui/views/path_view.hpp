// SPDX-License-Identifier: GPL-3.0-or-later
// PathView: the robot's path in the world frame, metres, equal axis scaling.
// Draws the estimated path (decimated: PathDecimator level ≈ 1 px, from a
// cached image of its finished part: CachedCurve), each mouse's sensor track
// in its colour (the last kRecentTracksS by default: on long runs the whole
// tracks are a tangle over the path, and they cost most of the drawing), a
// mark per outlier step (thinned to one per kMarkCellPx cell and mouse),
// the simulator's true path, the robot's outline and heading, the start marker, an optional
// 3 × 2 m playfield, an A/B overlay path and a measured end position with
// the error. Pan (drag) / zoom (wheel); auto-fit until the user pans or
// zooms; follow mode keeps the robot centred at the current scale.
#pragma once

#include <QString>

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <qcustomplot.h>

#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"
#include "model/path_decimator.hpp"
#include "views/cached_curve.hpp"

namespace odomice::ui {

class TrackingSession;

class PathView : public QCustomPlot {
  Q_OBJECT
 public:
  // Playfield (EUROBOT table, 3 m × 2 m) placed with the robot's start 0.3 m
  // from its left edge, half-way up: the start areas sit on the short sides.
  static constexpr double kFieldW_m = 3.0, kFieldH_m = 2.0;
  static constexpr double kFieldLeft_m = -0.3, kFieldBottom_m = -1.0;
  // Mouse tracks show the last two minutes unless asked for the whole run.
  static constexpr double kRecentTracksS = 120.0;
  // Outlier marks: at most one per mouse in each cell of this many pixels
  // (world-anchored, so panning keeps them).
  static constexpr double kMarkCellPx = 10.0;
  // A mark: a translucent disc this wide, drawn under the mouse tracks.
  static constexpr double kMarkSizePx = 7.0;
  static constexpr int kMarkAlpha = 80;

  explicit PathView(const TrackingSession* session, QWidget* parent = nullptr);

  void refresh();        // after the session updated
  void sourceChanged();  // new run: forget overlays, re-fit

  void setFollow(bool follow);
  bool follow() const { return follow_; }
  void setShowPlayfield(bool show);
  void setShowMouseTracks(bool show);
  void setWholeMouseTracks(bool whole);  // false: the last kRecentTracksS only
  bool wholeMouseTracks() const { return whole_tracks_; }
  void fitAll();  // back to auto-fit

  void setOverlay(const std::vector<TimedPose>& path, const QString& label);
  void clearOverlay();
  std::optional<Pose2> overlayFinalPose() const { return overlay_final_; }  // the A/B path's last pose
  void setEndMark(std::optional<Vec2> measured_end_m);
  std::optional<double> endErrorM() const;
  QString endErrorText() const;  // what the label beside the mark says

  // Where a robot's stream was interrupted (RemoteSource gaps): a ring per
  // gap at the pose the path had when the connection was lost.
  void setGapMarks(const std::vector<Vec2>& marks_m);
  std::size_t gapMarkCount() const { return gap_count_; }

  CachedCurve* estimatedCurve() const;
  std::size_t drawnPathPoints() const;
  std::size_t drawnOutlierMarks() const { return std::size_t(outliers_->data()->size()); }
  QCPCurve* outlierMarks() const { return outliers_; }
  // One of the drawn marks per outlier step, for tests: mark index of each
  // history outlier (same mouse, within one cell of it).
  const std::vector<std::size_t>& outlierMarkOf() const { return mark_of_; }

 signals:
  void endErrorChanged(const QString& text);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  double metresPerPixel() const;
  void updateCurves();
  void updateOutlierMarks();
  void updateRobot(const Pose2& pose);
  void updateEndMark();
  void applyRange();

  const TrackingSession* session_;
  CachedCurve* truth_ = nullptr;
  CachedCurve* estimated_ = nullptr;
  CachedCurve* overlay_ = nullptr;
  std::vector<CachedCurve*> tracks_;
  QCPCurve* outliers_ = nullptr;
  QCPGraph* start_ = nullptr;
  QCPGraph* end_mark_ = nullptr;
  QCPCurve* robot_ = nullptr;
  QCPItemLine* heading_ = nullptr;
  QCPItemRect* playfield_ = nullptr;
  QCPItemText* end_label_ = nullptr;
  PathDecimator overlay_path_{1e-3, 8};
  std::optional<Pose2> overlay_final_;
  std::optional<Vec2> end_mark_m_;
  QString end_text_;
  bool auto_fit_ = true;
  bool follow_ = false;
  bool show_tracks_ = true;
  bool whole_tracks_ = false;
  bool in_refresh_ = false;
  // Outlier marks drawn so far: history marks [0, marks_seen_) at cell size
  // mark_cell_m_ of history generation mark_generation_.
  std::size_t marks_seen_ = 0, mark_generation_ = 0;
  double mark_cell_m_ = 0.0;
  std::unordered_map<std::uint64_t, std::size_t> mark_cells_;  // (mouse, cell) -> mark index
  std::vector<std::size_t> mark_of_;
  QCPGraph* gaps_ = nullptr;  // created by the first setGapMarks()
  std::size_t gap_count_ = 0;
};

}  // namespace odomice::ui
