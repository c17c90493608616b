// SPDX-License-Identifier: GPL-3.0-or-later
// What the GUI tests share: simulated recordings, the CLI's own tracking loop
// as the reference, and answering the modal dialogs a menu action opens
// (file choosers, the A/B method, the end mark) the way a user would.
#pragma once

#include <QApplication>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <cmath>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "odomice/calibration_file.hpp"
#include "odomice/estimator.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"

namespace odomice::gui_test {

// What `odomice simulate --scenario S --seed N -o REC` writes.
inline bool write_simulated_recording(const std::string& path, Scenario scenario, std::uint64_t seed) {
  const SimulatedRobot robot = default_simulated_robot();
  SimulationOptions options;
  options.scenario = scenario;
  options.seed = seed;
  auto source = make_simulator(robot, options);
  auto writer = RecordingWriter::create(path, source->devices());
  if (!writer) return false;
  if (!for_each_frame(*source, [&](const Frame& f) { return (*writer)->write(f); })) return false;
  return bool((*writer)->close());
}

// cmd_track.cpp's loop (`odomice track --params CAL [--method M] REC`):
// open, match, push every frame, finish; the final pose.
inline Pose2 track_like_cli(const std::string& recording, const std::string& calibration_path,
                            EstimatorOptions options = {}) {
  auto calibration = load_calibration(calibration_path);
  auto source = open_recording(recording);
  if (!calibration || !source) return {NAN, NAN, NAN};
  auto map = match_devices(*calibration, (*source)->devices());
  if (!map) return {NAN, NAN, NAN};
  Estimator estimator(calibration->mice, *map, options);
  Pose2 last;
  const StepCallback on_step = [&last](const Step& s) { last = s.pose; };
  if (!for_each_frame(**source, [&](const Frame& f) { estimator.push(f, on_step); })) return {NAN, NAN, NAN};
  estimator.finish(on_step);
  return last;
}

inline QString pose_text(const Pose2& p) {
  return QStringLiteral("(%1, %2, %3)").arg(p.x_m, 0, 'g', 17).arg(p.y_m, 0, 'g', 17).arg(p.phi_rad, 0, 'g', 17);
}

// Answers the modal dialogs that open from now on, one handler per dialog in
// order (a menu action blocks in its dialog's event loop; a timer in that
// loop finds the dialog and fills it in). `answered()` counts the dialogs.
class ModalAnswers : public QObject {
 public:
  using Answer = std::function<void(QWidget* dialog)>;

  explicit ModalAnswers(std::vector<Answer> answers) : answers_(answers.begin(), answers.end()) {
    connect(&timer_, &QTimer::timeout, this, [this] { poll(); });
    timer_.start(10);
  }
  int answered() const { return answered_; }
  bool done() const { return answers_.empty(); }

 private:
  void poll() {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal || modal == last_ || answers_.empty() || !modal->isVisible()) return;
    last_ = modal;
    Answer answer = std::move(answers_.front());
    answers_.pop_front();
    ++answered_;
    answer(modal);
    if (answers_.empty()) timer_.stop();
  }

  std::deque<Answer> answers_;
  QPointer<QWidget> last_;
  QTimer timer_;
  int answered_ = 0;
};

}  // namespace odomice::gui_test
