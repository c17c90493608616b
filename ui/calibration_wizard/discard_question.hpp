// SPDX-License-Identifier: GPL-3.0-or-later
// The one question before the wizard throws recorded maneuvers away (Cancel,
// Esc, closing its window): pushing a robot along a tape and spinning it
// takes minutes, a slipped key must not cost them.
#pragma once

class QWidget;

namespace odomice::ui {

// "Discard N recorded maneuvers?" with Discard / Keep, Keep the default
// (Enter and Esc keep them). True when the user chose Discard.
bool confirmDiscard(QWidget* parent, int maneuvers);

}  // namespace odomice::ui
