// SPDX-License-Identifier: GPL-3.0-or-later
// build_window_actions: the main window's toolbars (Source, View) and menus
// (File, View, Analysis, Simulator, Calibration, Window) — which action sits
// where and which part it triggers. The parts do the work (SourceActions,
// ExportActions, AbCompareAction, CalibrationActions, RecordAction, the
// views; the Simulator menu's SimulatorActions is made here, on the session
// and SourceActions);
// this only places and connects their actions.
#pragma once

#include <QList>

class QAction;
class QMainWindow;

namespace odomice::ui {

class AbCompareAction;
class CalibrationActions;
class ExportActions;
class PathView;
class RecordAction;
class ReplayBar;
class ResidualPlot;
class SourceActions;
class SourceCombo;
class TrackingSession;
class TwistPlot;

struct WindowParts {
  TrackingSession* session = nullptr;
  PathView* path_view = nullptr;
  ResidualPlot* residual_plot = nullptr;
  TwistPlot* twist_plot = nullptr;
  SourceCombo* source_combo = nullptr;
  ReplayBar* replay_bar = nullptr;
  SourceActions* sources = nullptr;
  ExportActions* exports = nullptr;
  AbCompareAction* ab = nullptr;
  CalibrationActions* calibration = nullptr;
  RecordAction* record = nullptr;
  QList<QAction*> dock_toggles;  // the Window menu
};

void build_window_actions(QMainWindow* window, const WindowParts& parts);

}  // namespace odomice::ui
