// odomice-gui — the desktop application. Thin: picks the source from the
// command line (DESIGN.md §6), builds the session and the main window.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>

#include <cstdio>

#include "main_window.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/recording.hpp"
#include "odomice/simulator.hpp"
#include "tracking_session.hpp"

namespace {

struct SessionParts {
  std::unique_ptr<odomice::Source> source;
  std::vector<odomice::MouseModel> mice;
  std::vector<int> device_to_mouse;
};

odomice::Result<SessionParts> make_session(const QString& replay, const QString& params) {
  using namespace odomice;
  SessionParts parts;
  if (!params.isEmpty()) {
    auto cal = load_calibration(params.toStdString());
    if (!cal) return std::move(cal).error();
    parts.mice = cal->mice;
  }
  if (replay.isEmpty()) {
    SimulatedRobot robot = default_simulated_robot();
    SimulationOptions options;
    options.scenario = Scenario::arcs;
    options.duration_s = 3600.0;
    parts.source = make_simulator(robot, options);
    if (parts.mice.empty())
      for (const auto& m : robot.mice) parts.mice.push_back(m.truth);
  } else {
    auto rec = open_recording(replay.toStdString());
    if (!rec) return std::move(rec).error();
    parts.source = std::move(*rec);
    if (parts.mice.empty())
      return Error{Errc::invalid_argument, "replaying a recording needs --params CAL.json"};
  }
  Calibration cal;
  cal.mice = parts.mice;
  auto map = match_devices(cal, parts.source->devices());
  if (!map) return std::move(map).error();
  parts.device_to_mouse = std::move(*map);
  return parts;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("odomice"));
  QCommandLineParser cli;
  cli.setApplicationDescription(QStringLiteral("odomice: watch the robot's path from its mice"));
  cli.addHelpOption();
  const QCommandLineOption simulate(QStringLiteral("simulate"), QStringLiteral("Run the built-in simulated robot"));
  const QCommandLineOption params(QStringLiteral("params"), QStringLiteral("Calibration JSON"),
                                  QStringLiteral("CAL.json"));
  const QCommandLineOption replay(QStringLiteral("replay"), QStringLiteral("Replay a recording"),
                                  QStringLiteral("REC.yaml"));
  cli.addOptions({simulate, params, replay});
  cli.process(app);

  auto parts = make_session(cli.isSet(simulate) ? QString() : cli.value(replay), cli.value(params));
  if (!parts) {
    const QString message = QString::fromStdString(parts.error().message);
    std::fprintf(stderr, "odomice-gui: %s\n", qPrintable(message));
    QMessageBox::critical(nullptr, QStringLiteral("odomice"), message);
    return 2;
  }
  odomice::ui::TrackingSession session(std::move(parts->source), std::move(parts->mice),
                                       std::move(parts->device_to_mouse));
  odomice::ui::MainWindow window(&session);
  window.show();
  session.start();
  return QApplication::exec();
}
