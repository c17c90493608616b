// SPDX-License-Identifier: GPL-3.0-or-later
// SimulatorActions: the Simulator menu — which drive the GUI's simulator
// runs (free arcs, a fast match drive, a bumpy playfield with mat seams) and
// which simulated faults its robot has (one mouse lifting off, one too slow,
// one at the wrong height: model/simulator_faults.hpp). Each choice reopens
// the simulator (through SourceActions, like the source combo) with the
// current robot and the new choice; the checks follow whatever spec the
// session runs, however it was opened.
#pragma once

#include <QObject>

#include <array>
#include <utility>

#include "model/simulator_faults.hpp"
#include "odomice/simulator.hpp"

class QAction;
class QActionGroup;
class QMenuBar;

namespace odomice::ui {

class SourceActions;
class TrackingSession;

class SimulatorActions : public QObject {
  Q_OBJECT
 public:
  SimulatorActions(TrackingSession* session, SourceActions* sources, QObject* parent);

  void addMenu(QMenuBar* bar);
  // What the menu's actions do; false (error in the status line) when the
  // simulator could not be opened.
  bool chooseDrive(Scenario scenario);
  bool setFault(GuiFault fault, bool on);

 private:
  bool reopen(Scenario scenario, const SimulatorFaults& faults);
  void showSpec();

  TrackingSession* session_;
  SourceActions* sources_;
  std::array<std::pair<Scenario, QAction*>, 3> drives_{};
  std::array<std::pair<GuiFault, QAction*>, 3> faults_{};
};

}  // namespace odomice::ui
