# SPDX-License-Identifier: GPL-3.0-or-later
# The calibration wizard (issue 6): one page per file, all bound to the
# core's CalibrationSteps through CalibrationContext.
target_sources(odomice_ui PRIVATE
  calibration_wizard/frame_feed.cpp calibration_wizard/frame_feed.hpp
  calibration_wizard/wizard_context.cpp calibration_wizard/wizard_context.hpp
  calibration_wizard/issue_advice.cpp calibration_wizard/issue_advice.hpp
  calibration_wizard/surface_store.cpp calibration_wizard/surface_store.hpp
  calibration_wizard/step_panel.cpp calibration_wizard/step_panel.hpp
  calibration_wizard/robot_picture.cpp calibration_wizard/robot_picture.hpp
  calibration_wizard/laser_illustration.cpp calibration_wizard/laser_illustration.hpp
  calibration_wizard/mice_page.cpp calibration_wizard/mice_page.hpp
  calibration_wizard/maneuver_page.cpp calibration_wizard/maneuver_page.hpp
  calibration_wizard/forward_page.cpp calibration_wizard/forward_page.hpp
  calibration_wizard/spin_page.cpp calibration_wizard/spin_page.hpp
  calibration_wizard/lateral_page.cpp calibration_wizard/lateral_page.hpp
  calibration_wizard/drive_page.cpp calibration_wizard/drive_page.hpp
  calibration_wizard/results_page.cpp calibration_wizard/results_page.hpp
  calibration_wizard/save_page.cpp calibration_wizard/save_page.hpp
  calibration_wizard/export_page.cpp calibration_wizard/export_page.hpp
  calibration_wizard/umbmark_page.cpp calibration_wizard/umbmark_page.hpp
  calibration_wizard/discard_question.cpp calibration_wizard/discard_question.hpp
  calibration_wizard/calibration_wizard.cpp calibration_wizard/calibration_wizard.hpp
  calibration_wizard/surface_menu.cpp calibration_wizard/surface_menu.hpp)
