// odomice-gui — the desktop application. Thin: parses the command line
// (DESIGN.md §6), picks the first source (startup_spec: the simulator when no
// mice are plugged in), builds the session and the main window.
#include <QApplication>
#include <QCommandLineParser>
#include <QStatusBar>

#include <string_view>

#include "app_settings.hpp"
#include "main_window.hpp"
#include "startup.hpp"
#include "tracking_session.hpp"

namespace {

// --help needs no display: without one, it is answered on Qt's offscreen
// platform, so it works on a headless robot computer (ssh, the .deb's smoke
// test) instead of aborting for want of a platform plugin.
bool wants_help_only(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "-h" || a == "--help" || a == "-?" || a == "--help-all") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (wants_help_only(argc, argv) && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("odomice"));
  QApplication::setOrganizationName(QStringLiteral("odomice"));
  QApplication::setApplicationDisplayName(QStringLiteral("odomice"));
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

  odomice::ui::StartupArgs args;
  args.simulate = cli.isSet(simulate);
  args.replay = cli.value(replay);
  args.params = cli.value(params);
  args.last_calibration = odomice::ui::AppSettings().lastCalibration();
  const bool mice = !args.simulate && args.replay.isEmpty() && odomice::ui::live_mice_present();

  odomice::ui::TrackingSession session;
  odomice::ui::MainWindow window(&session);
  window.show();
  // A source that fails to open (bad calibration, unreadable recording)
  // leaves the window up with the error in its status bar; the simulator
  // then keeps every view alive.
  if (!window.openSource(odomice::ui::startup_spec(args, mice)) && !session.isOpen()) {
    odomice::ui::SourceSpec fallback;
    const QString error = window.statusBar()->currentMessage();
    window.openSource(fallback);
    window.showError(error.mid(error.indexOf(QLatin1Char(' ')) + 1) + QStringLiteral(" — running the simulator instead"));
  }
  return QApplication::exec();
}
