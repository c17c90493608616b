// SPDX-License-Identifier: GPL-3.0-or-later
// odomice-gui — the desktop application. Thin: parses the command line
// (docs/design.md#command-line), picks the first source (startup_spec: the simulator when no
// mice are plugged in), builds the session and the main window.
#include <QApplication>
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QStatusBar>

#include <string_view>

#include "app_settings.hpp"
#include "main_window.hpp"
#include "startup.hpp"
#include "tracking_session.hpp"

namespace {

struct Options {
  QCommandLineOption simulate{QStringLiteral("simulate"), QStringLiteral("Run the built-in simulated robot")};
  QCommandLineOption params{QStringLiteral("params"), QStringLiteral("Calibration JSON"), QStringLiteral("CAL.json")};
  QCommandLineOption replay{QStringLiteral("replay"), QStringLiteral("Replay a recording"), QStringLiteral("REC.yaml")};
};

void declare(QCommandLineParser& cli, const Options& options) {
  cli.setApplicationDescription(QStringLiteral("odomice: watch the robot's path from its mice"));
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addOptions({options.simulate, options.params, options.replay});
}

bool asks_help_or_version(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "-h" || a == "--help" || a == "-?" || a == "--help-all" || a == "-v" || a == "--version")
      return true;
  }
  return false;
}

// --help and --version need no display: they are answered by a
// QCoreApplication, before QApplication looks for a platform plugin, so they
// work on a headless robot computer (ssh, the .deb's smoke test). process()
// prints and exits; it returns only when the flag was an option's value
// (`--params --help`), and the window starts as usual.
void answer_help_or_version(int argc, char** argv) {
  if (!asks_help_or_version(argc, argv)) return;
  QCoreApplication core(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("odomice-gui"));  // "odomice-gui X.Y.Z"
  QCoreApplication::setApplicationVersion(QStringLiteral(ODOMICE_VERSION));
  QCommandLineParser cli;
  const Options options;
  declare(cli, options);
  cli.process(core);
}

}  // namespace

int main(int argc, char** argv) {
  answer_help_or_version(argc, argv);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("odomice"));
  QApplication::setOrganizationName(QStringLiteral("odomice"));
  QApplication::setApplicationDisplayName(QStringLiteral("odomice"));
  QApplication::setApplicationVersion(QStringLiteral(ODOMICE_VERSION));
  QCommandLineParser cli;
  const Options options;
  declare(cli, options);
  cli.process(app);

  odomice::ui::StartupArgs args;
  args.simulate = cli.isSet(options.simulate);
  args.replay = cli.value(options.replay);
  args.params = cli.value(options.params);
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
