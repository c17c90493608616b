// SPDX-License-Identifier: GPL-3.0-or-later
#include "actions/simulator_actions.hpp"

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QMenuBar>

#include <tuple>

#include "actions/source_actions.hpp"
#include "tracking_session.hpp"

namespace odomice::ui {

SimulatorActions::SimulatorActions(TrackingSession* session, SourceActions* sources, QObject* parent)
    : QObject(parent), session_(session), sources_(sources) {
  connect(session, &TrackingSession::sourceChanged, this, &SimulatorActions::showSpec);
}

void SimulatorActions::addMenu(QMenuBar* bar) {
  QMenu* menu = bar->addMenu(tr("Si&mulator"));
  menu->setObjectName(QStringLiteral("simulator_menu"));
  auto* group = new QActionGroup(menu);
  const std::array<std::tuple<Scenario, QString, const char*, QString>, 3> drives{{
      {Scenario::arcs, tr("&Free drive (arcs, 0.2 m/s)"), "action_drive_arcs",
       tr("Arcs and straights at the paper's speeds")},
      {Scenario::fast, tr("F&ast match drive (1.6 m/s, 5 rad/s)"), "action_drive_fast",
       tr("Straights, fast turns in place and arcs, like a match robot: past most sensors' limit")},
      {Scenario::bumpy, tr("&Bumpy playfield (mat seams)"), "action_drive_bumpy",
       tr("Arcs at 0.4 m/s over seams every 0.5 m, where each mouse briefly loses the surface")},
  }};
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const auto& [scenario, text, name, tip] = drives[i];
    QAction* a = menu->addAction(text);
    a->setObjectName(QString::fromLatin1(name));  // tests find actions by name
    a->setToolTip(tip);
    a->setCheckable(true);
    group->addAction(a);
    const Scenario s = scenario;
    connect(a, &QAction::triggered, this, [this, s] { chooseDrive(s); });
    drives_[i] = {scenario, a};
  }
  QMenu* faults = menu->addMenu(tr("Simulated &faults"));
  faults->setObjectName(QStringLiteral("simulated_faults_menu"));
  faults->setToolTipsVisible(true);
  menu->setToolTipsVisible(true);
  const std::array<std::tuple<GuiFault, QString, const char*, QString>, 3> kinds{{
      {GuiFault::lifting_off, tr("Mouse %1 &lifting off"), "action_fault_lifting_off",
       tr("Lifts off at random while the robot drives (0.5 per second, 0.1–0.5 s): sends nothing, the motion is lost")},
      {GuiFault::too_slow, tr("Mouse %1 too &slow (0.7 m/s)"), "action_fault_too_slow",
       tr("Its sensor tracks only up to 0.7 m/s: under-reads from 0.63 m/s, loses track past it (try the fast drive)")},
      {GuiFault::wrong_height, tr("Mouse %1 at the wrong &height"), "action_fault_wrong_height",
       tr("A bent mount: 10× the count noise and 3 % short")},
  }};
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const auto& [fault, text, name, tip] = kinds[i];
    QAction* a = faults->addAction(text.arg(faulty_mouse(fault, 4) + 1));
    a->setData(text);  // "Mouse %1 …": showSpec() names the mouse of the robot that runs
    a->setObjectName(QString::fromLatin1(name));
    a->setToolTip(tip);
    a->setCheckable(true);
    const GuiFault f = fault;
    connect(a, &QAction::triggered, this, [this, f](bool on) { setFault(f, on); });
    faults_[i] = {fault, a};
  }
  showSpec();
}

bool SimulatorActions::chooseDrive(Scenario scenario) {
  return reopen(scenario, session_->spec().simulator_faults);
}

bool SimulatorActions::setFault(GuiFault fault, bool on) {
  SimulatorFaults faults = session_->spec().simulator_faults;
  faults.set(fault, on);
  return reopen(session_->spec().simulation.scenario, faults);
}

bool SimulatorActions::reopen(Scenario scenario, const SimulatorFaults& faults) {
  // The current robot (mice file or built-in) with the new choice; switching
  // from another source to the simulator tracks with its true mice, as the
  // source combo does.
  SourceSpec spec = session_->spec();
  if (spec.kind != SourceKind::simulator) spec.calibration_path.clear();
  spec.kind = SourceKind::simulator;
  spec.simulation.scenario = scenario;
  spec.simulator_faults = faults;
  const bool opened = sources_->open(spec);
  showSpec();  // a failed open leaves the previous choice checked
  return opened;
}

void SimulatorActions::showSpec() {
  const SourceSpec& spec = session_->spec();
  const bool simulating = session_->isOpen() && spec.kind == SourceKind::simulator;
  std::size_t mice = 0;
  if (auto robot = simulated_robot(spec)) mice = robot->mice.size();
  for (const auto& [scenario, action] : drives_) {
    if (!action) continue;
    const QSignalBlocker block(action);
    action->setChecked(simulating && spec.simulation.scenario == scenario);
  }
  for (const auto& [fault, action] : faults_) {
    if (!action) continue;
    const QSignalBlocker block(action);
    action->setChecked(spec.simulator_faults.on(fault));
    if (mice > 0) action->setText(action->data().toString().arg(faulty_mouse(fault, mice) + 1));
  }
}

}  // namespace odomice::ui
