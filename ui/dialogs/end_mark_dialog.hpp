// SPDX-License-Identifier: GPL-3.0-or-later
// ask_end_mark: the measured true end position of a run (tape measure on the
// playfield, as the paper's Table 2), in metres in the world frame.
#pragma once

#include <optional>

#include "odomice/mouse_model.hpp"

class QWidget;

namespace odomice::ui {

std::optional<Vec2> ask_end_mark(QWidget* parent, const Vec2& initial_m);

}  // namespace odomice::ui
