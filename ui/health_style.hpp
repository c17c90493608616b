// SPDX-License-Identifier: GPL-3.0-or-later
// How a mouse's health looks, the same in every view (the mice table's
// status light, the health timeline, the speed gauge): one colour and one
// short label per MouseHealth state, and the tooltip sentence.
#pragma once

#include <QColor>
#include <QString>

#include "odomice/estimator.hpp"

namespace odomice::ui {

QColor health_color(MouseHealth health);
// A word or two for a table cell or a legend ("lifted" for silent, "too
// fast" for saturated: what the user sees, not the estimator's word).
QString health_label(MouseHealth health);
// explain(): what the state means and what to check, one sentence.
QString health_reason(MouseHealth health);

// Every state, in the order a legend lists them (ok first, then by how
// often a user meets them).
inline constexpr MouseHealth kHealthLegendOrder[] = {MouseHealth::ok,       MouseHealth::outlier,
                                                     MouseHealth::silent,   MouseHealth::saturated,
                                                     MouseHealth::noisy,    MouseHealth::dropped,
                                                     MouseHealth::removed};

}  // namespace odomice::ui
