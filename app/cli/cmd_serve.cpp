// SPDX-License-Identifier: MIT
// odomice serve: the robot's pose, mouse health and raw frames over the
// Foxglove WebSocket protocol (docs/remote-protocol.md), from the live mice
// or a recording replayed in real time (--speed).
//
// The estimator runs on this thread; the server's network thread does the
// sending. publish() only copies into bounded per-client queues, so a slow
// or stalled viewer never delays a step (the replay reports its lag).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "live_cli.hpp"
#include "odomice/calibration_file.hpp"
#include "odomice/live_source.hpp"
#include "odomice/recording.hpp"
#include "odomice/remote/channels.hpp"
#include "odomice/remote/foxglove_server.hpp"
#include "odomice/speed_limit.hpp"
#include "odomice/tracking_run.hpp"
#include "track_sinks.hpp"

namespace odomice::cli {
namespace {

using Clock = std::chrono::steady_clock;
using remote::Channel;

// Raw frames go out in batches of this much stream time.
constexpr std::int64_t kFrameBatchUs = 10'000;
// While no frames flow (a robot standing still), an empty batch carries the
// device list this often: a viewer that connects to a still robot learns
// its mice at once instead of waiting for the first motion (odomice-gui's
// "Connect to robot…" gives up after 5 s without a frames message).
constexpr auto kIdleDeviceListPeriod = std::chrono::milliseconds(500);
// Health at most 10 Hz of stream time (protocol), stats at 1 Hz of wall time.
constexpr double kHealthPeriodS = 0.1;
constexpr auto kStatsPeriod = std::chrono::seconds(1);
// How long an ending replay (--exit-at-end) lets readers receive their queues.
constexpr auto kDrainAtEnd = std::chrono::milliseconds(2000);
constexpr auto kDrainOnSignal = std::chrono::milliseconds(200);

// "ADDR:PORT", "[v6]:PORT" or ":PORT" (loopback).
Result<remote::ServerOptions> parse_listen(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos)
    return Error{Errc::invalid_argument, "--listen " + text + ": expected ADDR:PORT"};
  std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (host.empty()) host = "127.0.0.1";
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 0 || port > 65535)
    return Error{Errc::invalid_argument, "--listen " + text + ": port must be 0-65535"};
  remote::ServerOptions options;
  options.host = host;
  options.port = static_cast<std::uint16_t>(port);
  return options;
}

// Everything the estimator's thread publishes, and its bookkeeping: a
// StepSink of the run's Tracker.
class Publisher final : public StepSink {
 public:
  Publisher(remote::FoxgloveServer& server, const Calibration& calibration, const EstimatorOptions& estimator,
            std::vector<DeviceInfo> devices, std::vector<int> device_to_mouse)
      : server_(server), devices_(std::move(devices)), device_to_mouse_(std::move(device_to_mouse)),
        dropped_(calibration.mice.size(), 0) {
    for (const MouseModel& m : calibration.mice)
      mice_.push_back({m.device.name, m.device.port, speed_limit_mps(m, estimator)});
  }

  void on_frame(const Frame& f) override {
    if (f.kind == FrameKind::dropped && f.device < device_to_mouse_.size() &&
        device_to_mouse_[f.device] >= 0)
      ++dropped_[static_cast<std::size_t>(device_to_mouse_[f.device])];
    if (!batch_.empty() && f.t_us - batch_.front().t_us >= kFrameBatchUs) flush_frames();
    if (server_.has_subscribers(channel(Channel::frames))) batch_.push_back(f);
    last_t_us_ = std::max(last_t_us_, f.t_us);
  }

  void on_step(const Step& step) override {
    ++steps_;
    const std::uint64_t t_ns = remote::log_time_ns_from_s(step.t_s);
    last_log_ns_ = std::max(last_log_ns_, t_ns);
    if (server_.has_subscribers(channel(Channel::pose)))
      server_.publish(channel(Channel::pose), t_ns, remote::encode_pose(step));
    if (server_.has_subscribers(channel(Channel::tf)))
      server_.publish(channel(Channel::tf), t_ns, remote::encode_transform(step));
    corrected_since_health_ = corrected_since_health_ || step.corrected;
    if (step.t_s - last_health_s_ >= kHealthPeriodS - 1e-9) {
      last_health_s_ = step.t_s;
      if (server_.has_subscribers(channel(Channel::health)))
        server_.publish(channel(Channel::health), t_ns,
                        remote::encode_health(step, mice_, dropped_, corrected_since_health_));
      corrected_since_health_ = false;
    }
  }

  void flush_frames() {
    if (batch_.empty()) return;
    const std::int64_t t_us = batch_.back().t_us;
    if (server_.has_subscribers(channel(Channel::frames))) {
      server_.publish(channel(Channel::frames), remote::log_time_ns(t_us),
                      remote::encode_frames(t_us, devices_, batch_.data(), batch_.size()));
      last_frames_sent_ = Clock::now();
    }
    batch_.clear();
  }

  // Idle (no frames read): flush, or send the device list in an empty batch
  // once per kIdleDeviceListPeriod, stamped with the newest frame's time
  // (log times stay in order) or 0 before any frame.
  void idle_frames() {
    flush_frames();
    if (!server_.has_subscribers(channel(Channel::frames))) return;
    const auto now = Clock::now();
    if (now - last_frames_sent_ < kIdleDeviceListPeriod) return;
    const std::int64_t t_us = last_t_us_ == std::numeric_limits<std::int64_t>::min() ? 0 : last_t_us_;
    server_.publish(channel(Channel::frames), remote::log_time_ns(t_us),
                    remote::encode_frames(t_us, devices_, nullptr, 0));
    last_frames_sent_ = now;
  }

  // /odomice/stats once per kStatsPeriod of wall time.
  void maybe_stats() {
    const auto now = Clock::now();
    if (now < next_stats_) return;
    next_stats_ = now + kStatsPeriod;
    if (server_.has_subscribers(channel(Channel::stats)))
      server_.publish(channel(Channel::stats), last_log_ns_,
                      remote::encode_stats(last_log_ns_, server_.client_stats()));
  }

  std::size_t steps() const { return steps_; }
  std::int64_t last_t_us() const { return last_t_us_; }

 private:
  static std::uint32_t channel(Channel c) { return static_cast<std::uint32_t>(c); }

  remote::FoxgloveServer& server_;
  std::vector<DeviceInfo> devices_;
  std::vector<int> device_to_mouse_;
  std::vector<remote::MouseLabel> mice_;
  bool corrected_since_health_ = false;  // a step since the last health message refitted the past
  std::vector<std::uint64_t> dropped_;
  std::vector<Frame> batch_;
  std::size_t steps_ = 0;
  double last_health_s_ = -std::numeric_limits<double>::infinity();
  std::uint64_t last_log_ns_ = 0;
  std::int64_t last_t_us_ = std::numeric_limits<std::int64_t>::min();
  Clock::time_point next_stats_ = Clock::now();
  Clock::time_point last_frames_sent_{};  // epoch: the first idle read sends the device list
};

// Sleeps until `until` in slices, so SIGINT/SIGTERM and stats stay responsive.
void sleep_until(Clock::time_point until, Publisher& pub) {
  for (;;) {
    pub.maybe_stats();
    const auto now = Clock::now();
    if (now >= until || stop_requested()) return;
    std::this_thread::sleep_for(std::min<Clock::duration>(until - now, std::chrono::milliseconds(50)));
  }
}

void print_client_summary(const remote::FoxgloveServer& server) {
  for (const remote::ClientStats& c : server.client_stats())
    std::fprintf(stderr, "odomice: client %u (%s): %llu messages sent, %llu dropped, %llu status replies\n",
                 c.id, c.remote.c_str(), static_cast<unsigned long long>(c.sent_messages),
                 static_cast<unsigned long long>(c.dropped_messages),
                 static_cast<unsigned long long>(c.status_messages));
}

}  // namespace

int run_serve(const ServeArgs& args) {
  install_stop_signals();
  std::signal(SIGPIPE, SIG_IGN);  // a viewer that vanishes must not kill the robot's server

  auto calibration = load_calibration(args.params);
  if (!calibration) return report(calibration.error());
  auto options = parse_listen(args.listen);
  if (!options) return report(options.error());

  std::unique_ptr<Source> source;
  std::string origin;
  if (args.recording.empty()) {
    auto live = LiveSource::open({});
    if (!live) return report(live.error());
    source = std::move(*live);
    origin = "live mice";
  } else {
    auto rec = open_recording(args.recording);
    if (!rec) return report(rec.error());
    source = std::move(*rec);
    origin = "recording " + args.recording;
  }
  const std::vector<DeviceInfo> devices = source->devices();
  auto device_to_mouse = match_devices(*calibration, devices);
  if (!device_to_mouse)
    return report(Error{device_to_mouse.error().code,
                        (args.recording.empty() ? std::string("live mice") : args.recording) + ": " +
                            device_to_mouse.error().message + " in " + args.params});

  auto est_options = estimator_options(args.period_ms, args.method, args.no_outliers);
  if (!est_options) return report(est_options.error());
  TrackerOptions tracker_options;
  tracker_options.estimator = *est_options;
  tracker_options.live = args.recording.empty();
  tracker_options.delivery_latency_us = source->delivery_latency_us();
  Tracker tracker(calibration->mice, *device_to_mouse, tracker_options);

  options->metadata = {{"version", ODOMICE_VERSION}, {"source", origin}};
  auto server = remote::FoxgloveServer::start(*options, remote::channel_specs());
  if (!server) return report(server.error());
  // The one line a script (or a test using port 0) waits for.
  std::printf("odomice: serving %s on ws://%s:%u (foxglove.websocket.v1)\n", origin.c_str(),
              options->host.find(':') != std::string::npos ? ("[" + options->host + "]").c_str()
                                                           : options->host.c_str(),
              static_cast<unsigned>((*server)->port()));
  std::fflush(stdout);

  Publisher pub(**server, *calibration, *est_options, devices, *device_to_mouse);
  tracker.add_sink(pub);

  while (args.wait_subscribers > 0 && (*server)->subscribed_clients() < args.wait_subscribers &&
         !stop_requested())
    sleep_until(Clock::now() + std::chrono::milliseconds(10), pub);

  const auto wall_start = Clock::now();
  // A recording replays at --speed (0: as fast as possible); live mice come
  // as they come, and the live idle rule closes steps while they are still
  // (odomice/tracker.hpp), so a viewer sees the robot stop.
  TrackingRunOptions run_options;
  run_options.speed = args.recording.empty() ? 0.0 : args.speed;
  TrackingRun run(*source, tracker, run_options);
  int exit_code = kExitOk;
  while (!stop_requested()) {
    auto r = run.round();
    if (!r) {
      exit_code = report(r.error());
      break;
    }
    if (r->ended) break;
    // Live mice still for a read timeout: the last batch must not wait for
    // the next motion (a paced replay waiting for its next frame is not idle).
    if (r->frames == 0 && r->wait.count() == 0) pub.idle_frames();
    pub.maybe_stats();
    if (r->wait.count() > 0) sleep_until(Clock::now() + r->wait, pub);
  }
  tracker.finish();
  pub.flush_frames();
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (!args.recording.empty() && exit_code == kExitOk && !stop_requested()) {
    std::fprintf(stderr, "odomice: replay: %zu steps in %.3f s (speed %g), max lag %.1f ms\n",
                 pub.steps(), wall_s, args.speed, run.max_lag_s() * 1e3);
    if (!args.exit_at_end) {
      std::fprintf(stderr, "odomice: replay finished; still serving until SIGINT/SIGTERM\n");
      while (!stop_requested()) sleep_until(Clock::now() + std::chrono::milliseconds(200), pub);
    }
  }
  // The end of a replay says so in the close (a viewer stops reconnecting).
  const bool replay_finished = !args.recording.empty() && exit_code == kExitOk && !stop_requested();
  (*server)->stop(stop_requested() ? kDrainOnSignal : kDrainAtEnd,
                  replay_finished ? remote::kReplayFinishedReason : remote::kServerStoppingReason);
  print_client_summary(**server);
  return exit_code;
}

}  // namespace odomice::cli
