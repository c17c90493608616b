// SPDX-License-Identifier: MIT
#include "odomice/run_mcap.hpp"

#include <cmath>
#include <utility>

#include "odomice/foxglove_json.hpp"
#include "odomice/speed_limit.hpp"
#include "odomice/tracking_run.hpp"

namespace odomice {

struct RunMcapExporter::Impl {
  McapWriter writer;
  std::vector<DeviceInfo> devices;
  std::vector<MouseModel> mice;
  std::vector<int> device_to_mouse;
  RunMcapOptions options;

  std::vector<foxglove::MouseLabel> labels;
  std::vector<std::uint64_t> dropped_counts;  // per calibrated mouse
  std::uint16_t pose_ch = 0, tf_ch = 0, health_ch = 0, frames_ch = 0;
  std::vector<std::uint16_t> mouse_ch;

  std::vector<Frame> batch;
  std::int64_t batch_start_us = 0;
  std::string json;  // reused message buffer
  RunMcapCounts counts;

  Impl(McapWriter w, std::vector<DeviceInfo> d, std::vector<MouseModel> m, std::vector<int> map,
       RunMcapOptions o)
      : writer(std::move(w)),
        devices(std::move(d)),
        mice(std::move(m)),
        device_to_mouse(std::move(map)),
        options(std::move(o)) {
    const auto pose_schema = writer.add_schema(foxglove::kPoseInFrame, "jsonschema",
                                               foxglove::pose_in_frame_schema());
    const auto tf_schema = writer.add_schema(foxglove::kFrameTransform, "jsonschema",
                                             foxglove::frame_transform_schema());
    const auto health_schema = writer.add_schema(foxglove::kMouseHealth, "jsonschema",
                                                 foxglove::mouse_health_schema());
    pose_ch = writer.add_channel(pose_schema, foxglove::kPoseTopic, "json");
    tf_ch = writer.add_channel(tf_schema, foxglove::kTfTopic, "json");
    health_ch = writer.add_channel(health_schema, foxglove::kHealthTopic, "json");
    const auto mouse_schema =
        options.mouse_tracks
            ? writer.add_schema(foxglove::kPoseInFrame, "jsonschema", foxglove::mouse_pose_schema())
            : std::uint16_t{0};
    if (options.mouse_tracks)
      for (std::size_t i = 0; i < mice.size(); ++i)
        mouse_ch.push_back(writer.add_channel(mouse_schema, foxglove::mouse_pose_topic(i), "json",
                                              {{"port", mice[i].device.port},
                                               {"name", mice[i].device.name}}));
    if (options.raw_frames) {
      const auto frames_schema = writer.add_schema(foxglove::kRawFrames, "jsonschema",
                                                   foxglove::raw_frames_schema());
      frames_ch = writer.add_channel(frames_schema, foxglove::kFramesTopic, "json");
    }
    dropped_counts.assign(mice.size(), 0);
    relabel();
  }

  // Health names each mouse by its matched device when there is one (what
  // is plugged in), else by the calibration's record of it.
  void relabel() {
    labels.clear();
    for (const auto& m : mice) labels.push_back({m.device.name, m.device.port, m.max_speed_mps});
    for (std::size_t d = 0; d < devices.size() && d < device_to_mouse.size(); ++d) {
      const int i = device_to_mouse[d];
      if (i < 0 || std::size_t(i) >= labels.size()) continue;
      if (!devices[d].name.empty()) labels[std::size_t(i)].name = devices[d].name;
      if (!devices[d].port.empty()) labels[std::size_t(i)].port = devices[d].port;
    }
  }

  void flush_batch() {
    if (batch.empty() || !options.raw_frames) return;
    json.clear();
    const std::uint64_t t_ns = foxglove::us_to_ns(batch.back().t_us);
    foxglove::append_raw_frames(json, t_ns, devices, batch);
    writer.write_message(frames_ch, t_ns, t_ns, json);
    ++counts.frame_batches;
    counts.frames += batch.size();
    batch.clear();
  }
};

RunMcapExporter::RunMcapExporter(McapWriter writer, std::vector<DeviceInfo> devices,
                                 std::vector<MouseModel> mice, std::vector<int> device_to_mouse,
                                 RunMcapOptions options)
    : impl_(std::make_unique<Impl>(std::move(writer), std::move(devices), std::move(mice),
                                   std::move(device_to_mouse), std::move(options))) {}

Result<RunMcapExporter> RunMcapExporter::create(const std::string& path,
                                                std::vector<DeviceInfo> devices,
                                                std::vector<MouseModel> mice,
                                                std::vector<int> device_to_mouse,
                                                RunMcapOptions options) {
  auto writer = McapWriter::create_file(path, options.mcap);
  if (!writer) return std::move(writer).error();
  return RunMcapExporter(std::move(*writer), std::move(devices), std::move(mice),
                         std::move(device_to_mouse), std::move(options));
}

RunMcapExporter::RunMcapExporter(RunMcapExporter&&) noexcept = default;
RunMcapExporter& RunMcapExporter::operator=(RunMcapExporter&&) noexcept = default;
RunMcapExporter::~RunMcapExporter() = default;

void RunMcapExporter::set_devices(std::vector<DeviceInfo> devices, std::vector<int> device_to_mouse) {
  Impl& x = *impl_;
  x.flush_batch();  // frames already batched refer to the old list
  x.devices = std::move(devices);
  x.device_to_mouse = std::move(device_to_mouse);
  x.relabel();
}

void RunMcapExporter::add_frame(const Frame& frame) {
  Impl& x = *impl_;
  if (frame.kind == FrameKind::dropped && frame.device < x.device_to_mouse.size()) {
    const int i = x.device_to_mouse[frame.device];
    if (i >= 0 && std::size_t(i) < x.dropped_counts.size()) ++x.dropped_counts[std::size_t(i)];
  }
  if (!x.options.raw_frames) return;
  const auto batch_us = std::int64_t(std::llround(x.options.frames_batch_s * 1e6));
  if (!x.batch.empty() && frame.t_us >= x.batch_start_us + batch_us) x.flush_batch();
  if (x.batch.empty()) x.batch_start_us = frame.t_us;
  x.batch.push_back(frame);
}

void RunMcapExporter::add_step(const Step& step) {
  Impl& x = *impl_;
  const std::uint64_t t_ns = foxglove::to_ns(step.t_s);
  x.json.clear();
  foxglove::append_pose_in_frame(x.json, t_ns, step.pose);
  x.writer.write_message(x.pose_ch, t_ns, t_ns, x.json);
  x.json.clear();
  foxglove::append_frame_transform(x.json, t_ns, step.pose);
  x.writer.write_message(x.tf_ch, t_ns, t_ns, x.json);
  x.json.clear();
  foxglove::append_mouse_health(x.json, t_ns, step, x.labels, x.dropped_counts);
  x.writer.write_message(x.health_ch, t_ns, t_ns, x.json);
  ++x.counts.steps;

  // Each sensor's world position: the robot pose composed with its mount.
  const double c = std::cos(step.pose.phi_rad), s = std::sin(step.pose.phi_rad);
  for (std::size_t i = 0; i < x.mouse_ch.size(); ++i) {
    const Vec2& m = x.mice[i].position_m;
    const Pose2 world{step.pose.x_m + c * m.x - s * m.y, step.pose.y_m + s * m.x + c * m.y,
                      step.pose.phi_rad + x.mice[i].theta_rad};
    x.json.clear();
    foxglove::append_pose_in_frame(x.json, t_ns, world);
    x.writer.write_message(x.mouse_ch[i], t_ns, t_ns, x.json);
    ++x.counts.mouse_poses;
  }
}

Status RunMcapExporter::finish() {
  impl_->flush_batch();
  return impl_->writer.finish();
}

const RunMcapCounts& RunMcapExporter::counts() const noexcept { return impl_->counts; }

Status export_run_mcap(const std::string& path, Source& source, const std::vector<MouseModel>& mice,
                       const std::vector<int>& device_to_mouse, const EstimatorOptions& estimator_options,
                       RunMcapOptions options, double until_s) {
  auto exporter = RunMcapExporter::create(path, source.devices(), with_speed_limits(mice, estimator_options),
                                          device_to_mouse, std::move(options));
  if (!exporter) return std::move(exporter).error();
  TrackerOptions tracker_options;
  tracker_options.estimator = estimator_options;
  Tracker tracker(mice, device_to_mouse, tracker_options);
  tracker.add_sink(*exporter);
  TrackingRunOptions run_options;  // as fast as possible
  if (until_s >= 0) run_options.stop_after_us = std::int64_t(std::llround(until_s * 1e6));
  TrackingRun run(source, tracker, run_options);
  // On an error the temporary file is removed with the exporter.
  if (Status st = run.run([](std::chrono::microseconds) { return true; }); !st) return st;
  return exporter->finish();
}

}  // namespace odomice
