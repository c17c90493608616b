// PathView: the robot's path in the world frame, metres, equal axis scaling.
// Draws the estimated path (decimated: PathDecimator level ≈ 1 px), each
// mouse's sensor track in its colour, outlier moments, the simulator's true
// path, the robot's outline and heading, the start marker, an optional
// 3 × 2 m playfield, an A/B overlay path and a measured end position with
// the error. Pan (drag) / zoom (wheel); auto-fit until the user pans or
// zooms; follow mode keeps the robot centred at the current scale.
#pragma once

#include <QString>

#include <optional>
#include <vector>

#include <qcustomplot.h>

#include "odomice/mouse_model.hpp"
#include "odomice/pose.hpp"
#include "path_decimator.hpp"

namespace odomice::ui {

class TrackingSession;

class PathView : public QCustomPlot {
  Q_OBJECT
 public:
  // Playfield (EUROBOT table, 3 m × 2 m) placed with the robot's start 0.3 m
  // from its left edge, half-way up: the start areas sit on the short sides.
  static constexpr double kFieldW_m = 3.0, kFieldH_m = 2.0;
  static constexpr double kFieldLeft_m = -0.3, kFieldBottom_m = -1.0;

  explicit PathView(const TrackingSession* session, QWidget* parent = nullptr);

  void refresh();        // after the session updated
  void sourceChanged();  // new run: forget overlays, re-fit

  void setFollow(bool follow);
  bool follow() const { return follow_; }
  void setShowPlayfield(bool show);
  void setShowMouseTracks(bool show);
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

  QCPCurve* estimatedCurve() const { return estimated_; }
  std::size_t drawnPathPoints() const { return drawn_points_; }

 signals:
  void endErrorChanged(const QString& text);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  double metresPerPixel() const;
  void updateCurves();
  void updateRobot(const Pose2& pose);
  void updateEndMark();
  void applyRange();

  const TrackingSession* session_;
  QCPCurve* truth_ = nullptr;
  QCPCurve* estimated_ = nullptr;
  QCPCurve* overlay_ = nullptr;
  std::vector<QCPCurve*> tracks_;
  QCPGraph* outliers_ = nullptr;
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
  bool in_refresh_ = false;
  std::size_t drawn_points_ = 0;
  std::vector<double> xs_, ys_;  // scratch
  QCPGraph* gaps_ = nullptr;  // created by the first setGapMarks()
  std::size_t gap_count_ = 0;
};

}  // namespace odomice::ui
