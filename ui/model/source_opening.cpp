// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/source_opening.hpp"

#include <filesystem>

#include "odomice/calibration_file.hpp"
#include "odomice/device_discovery.hpp"
#include "odomice/live_source.hpp"
#include "odomice/recording.hpp"
#include "remote/remote_source.hpp"

namespace odomice::ui {

const char* to_string(SourceKind kind) noexcept {
  switch (kind) {
    case SourceKind::simulator: return "simulator";
    case SourceKind::recording: return "recording";
    case SourceKind::live: return "live mice";
    case SourceKind::remote: return "robot";
  }
  return "?";
}

namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

Result<std::unique_ptr<Source>> open_origin(const SourceSpec& spec, std::vector<MouseModel>& true_mice,
                                            std::function<LiveCounters()>& live_counters) {
  switch (spec.kind) {
    case SourceKind::simulator: {
      auto robot = simulated_robot(spec);
      if (!robot) return std::move(robot).error();
      true_mice = calibration_of(*robot).mice;
      return make_simulator(*robot, spec.simulation);
    }
    case SourceKind::recording:
      if (spec.recording_path.empty()) return Error{Errc::invalid_argument, "no recording chosen"};
      return open_recording(spec.recording_path);
    case SourceKind::live: {
      auto live = LiveSource::open({});
      if (!live) return std::move(live).error();
      const LiveSource* reader = live->get();  // owned by the returned Source, which outlives its users
      live_counters = [reader] { return LiveCounters{reader->overflowed_frames(), reader->late_frames()}; };
      return std::unique_ptr<Source>(std::move(*live));
    }
    case SourceKind::remote: {
      auto remote = RemoteSource::connect(spec.remote_address);
      if (!remote) return std::move(remote).error();
      const RemoteSource* client = remote->get();  // owned by the returned Source
      live_counters = [client] {
        LiveCounters c;
        c.overflowed_frames = client->status().dropped_frames;
        return c;
      };
      return std::unique_ptr<Source>(std::move(*remote));
    }
  }
  return Error{Errc::internal, "unknown source kind"};
}

}  // namespace

Result<SimulatedRobot> simulated_robot(const SourceSpec& spec) {
  SimulatedRobot robot = default_simulated_robot();
  if (!spec.simulator_mice_path.empty()) {
    auto loaded = load_simulated_robot(spec.simulator_mice_path);
    if (!loaded) return std::move(loaded).error();
    robot = std::move(*loaded);
  }
  return with_faults(std::move(robot), spec.simulator_faults);
}

Result<OpenedSource> open_source(const SourceSpec& spec) {
  OpenedSource opened;
  std::vector<MouseModel> true_mice;
  auto source = open_origin(spec, true_mice, opened.live_counters);
  if (!source) return std::move(source).error();
  opened.source = std::move(*source);
  opened.real_time = spec.kind == SourceKind::live || spec.kind == SourceKind::remote;

  Calibration calibration;
  if (!spec.calibration_path.empty()) {
    auto loaded = load_calibration(spec.calibration_path);
    if (!loaded) return std::move(loaded).error();
    calibration = std::move(*loaded);
    opened.calibration_label = file_name(spec.calibration_path);
  } else if (spec.kind == SourceKind::simulator) {
    calibration.mice = true_mice;
    opened.calibration_label = "true mice (simulator)";
  } else {
    return Error{Errc::invalid_argument,
                 std::string("tracking ") + to_string(spec.kind) + " needs a calibration file (Calibration… or --params)"};
  }
  auto map = match_devices(calibration, opened.source->devices());
  if (!map) {
    const std::string where = spec.calibration_path.empty() ? std::string("the simulator's mice")
                                                            : file_name(spec.calibration_path);
    return Error{map.error().code, map.error().message + " (calibration " + where + ")"};
  }
  opened.device_to_mouse = std::move(*map);
  opened.mice = std::move(calibration.mice);
  opened.description = opened.source->description();
  return opened;
}

bool live_mice_present() {
  auto mice = discover_mice();
  return mice && !mice->empty();
}

}  // namespace odomice::ui
