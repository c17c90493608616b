// The Foxglove JSON builders are a public header of odomice::core now:
// include "odomice/foxglove_json.hpp". This file only keeps the tests that
// include it by its old path (tst_mcap_writer, tst_remote_source) building.
#pragma once
#include "odomice/foxglove_json.hpp"
