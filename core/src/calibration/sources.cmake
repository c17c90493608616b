# SPDX-License-Identifier: MIT
# Calibration area: maneuvers, the paper's and the joint solver, export, steps.
target_sources(odomice_core PRIVATE
  src/calibration/issue.cpp
  src/calibration/maneuver.cpp
  src/calibration/tracking_evidence.cpp
  src/calibration/tracking_check.cpp
  src/calibration/problem.cpp
  src/calibration/paper_method.cpp
  src/calibration/solver.cpp
  src/calibration/typed_value.cpp
  src/calibration/export.cpp
  src/calibration/steps.cpp
  src/calibration/umbmark.cpp)
