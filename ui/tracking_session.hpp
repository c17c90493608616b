// TrackingSession: binds one Source to an Estimator on a timer, paced to wall
// clock. Holds the estimated and the true path for the views. (Minimal: runs
// on the GUI thread, which is fine for the simulator; the live reader thread
// comes with the desktop-app issue.)
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <QVector>

#include <memory>
#include <vector>

#include "odomice/estimator.hpp"
#include "odomice/paced_reader.hpp"
#include "odomice/source.hpp"

namespace odomice::ui {

class TrackingSession : public QObject {
  Q_OBJECT
 public:
  TrackingSession(std::unique_ptr<Source> source, std::vector<MouseModel> mice,
                  std::vector<int> device_to_mouse, QObject* parent = nullptr);

  void start(int tick_ms = 33);
  void stop();

  const QVector<double>& estimated_x() const { return est_x_; }
  const QVector<double>& estimated_y() const { return est_y_; }
  const std::vector<TimedPose>& truth() const { return truth_; }
  QString description() const;
  Pose2 pose() const { return estimator_.pose(); }
  double stream_time_s() const { return stream_time_s_; }

  // Processes everything up to `stream_time_us` (used by tick() and tests).
  void advance_to(std::int64_t stream_time_us);

 signals:
  void updated();
  void failed(const QString& message);
  void finished();

 private:
  void tick();

  std::unique_ptr<Source> source_;
  PacedReader reader_;
  Estimator estimator_;
  std::vector<TimedPose> truth_;
  std::vector<Frame> frames_;
  QVector<double> est_x_, est_y_;
  QTimer timer_;
  QElapsedTimer clock_;
  std::int64_t first_t_us_ = -1;
  double stream_time_s_ = 0.0;  // end of the last step processed
};

}  // namespace odomice::ui
