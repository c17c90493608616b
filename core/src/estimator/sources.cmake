# SPDX-License-Identifier: MIT
# Sources of the estimator area; owned by that area (target_sources on odomice_core).
target_sources(odomice_core PRIVATE
  src/estimator/fit.cpp
  src/estimator/step_fit.cpp
  src/estimator/estimator.cpp)
