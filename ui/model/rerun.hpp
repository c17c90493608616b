// SPDX-License-Identifier: GPL-3.0-or-later
// rerun: track a source to its end (or to `until_s`) as fast as
// possible, the way `odomice track` does, and return the path — what the
// A/B comparison overlays. Qt-free; runs on any thread.
#pragma once

#include <atomic>
#include <vector>

#include "odomice/error.hpp"
#include "odomice/pose.hpp"
#include "model/source_opening.hpp"

namespace odomice::ui {

// `cancel` (optional) is polled between reads.
Result<std::vector<TimedPose>> rerun(const SourceSpec& spec, double until_s = -1.0,
                                     const std::atomic<bool>* cancel = nullptr);

}  // namespace odomice::ui
