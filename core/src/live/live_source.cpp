// SPDX-License-Identifier: MIT
// live_source.cpp — the reader thread behind LiveSource (live_source.hpp).
#include "odomice/live_source.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "evdev_mouse.hpp"
#include "frame_queue.hpp"
#include "odomice/device_discovery.hpp"
#include "odomice/log.hpp"
#include "odomice/stream_clock.hpp"
#include "udev_mice.hpp"

namespace odomice {

using live::EvdevMouse;

namespace {

// How long a hotplugged node that cannot be opened yet is retried (udev may
// announce it before its permissions or, under umockdev, its ioctls are set).
constexpr std::int64_t kRetryOpenUs = 2'000'000;
constexpr int kRetryPollMs = 50;

}  // namespace

struct LiveSource::Impl {
  struct Slot {
    DeviceInfo info;
    std::unique_ptr<EvdevMouse> mouse;  // null while unplugged
    LiveDeviceState state;
    EvdevMouse::Counts counts;
  };
  struct PendingAdd {
    std::string syspath;
    std::string node;
    std::int64_t first_try_us = 0;
  };

  explicit Impl(LiveOptions o) : options(o), queue(o.queue_frames) {}
  ~Impl() {
    if (wake_fd >= 0) ::close(wake_fd);
  }

  LiveOptions options;
  live::FrameQueue queue;

  mutable std::mutex mutex;  // guards `slots` (the reader thread holds it while it works)
  std::deque<Slot> slots;    // index = DeviceIndex; deque: stable references when appending

  live::UdevPtr udev;
  live::UdevMonitorPtr monitor;
  int wake_fd = -1;
  std::thread thread;
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> late{0};

  std::mutex error_mutex;
  std::optional<Error> error;

  // reader thread only
  std::int64_t last_t_us = INT64_MIN;
  std::vector<PendingAdd> pending;

  // --- reader thread ---------------------------------------------------------

  void run() {
    std::vector<pollfd> fds;
    std::vector<std::size_t> fd_slot;
    std::vector<Frame> batch;
    batch.reserve(1024);
    while (!stopping.load()) {
      fds.clear();
      fd_slot.clear();
      fds.push_back(pollfd{wake_fd, POLLIN, 0});
      const std::size_t monitor_at = fds.size();
      if (monitor) fds.push_back(pollfd{udev_monitor_get_fd(monitor.get()), POLLIN, 0});
      const std::size_t mice_at = fds.size();
      {
        std::lock_guard lock(mutex);
        for (std::size_t i = 0; i < slots.size(); ++i)
          if (slots[i].mouse) {
            fds.push_back(pollfd{slots[i].mouse->fd(), POLLIN, 0});
            fd_slot.push_back(i);
          }
      }
      const int n = ::poll(fds.data(), fds.size(), pending.empty() ? -1 : kRetryPollMs);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail(Error{Errc::io_error, std::string("live mice: poll failed: ") + std::strerror(errno)});
        break;
      }
      if (fds[0].revents != 0) break;  // stop()

      batch.clear();
      {
        std::lock_guard lock(mutex);
        for (std::size_t k = 0; k < fd_slot.size(); ++k) {
          const short revents = fds[mice_at + k].revents;
          if (revents == 0) continue;
          Slot& slot = slots[fd_slot[k]];
          if (!slot.mouse) continue;  // removed earlier in this round
          const auto index = static_cast<DeviceIndex>(fd_slot[k]);
          bool gone = (revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
          if (revents & POLLIN) gone = slot.mouse->drain(index, batch, slot.counts) == EvdevMouse::Drain::gone || gone;
          slot.state.frames = slot.counts.frames;
          slot.state.dropped = slot.counts.dropped;
          if (gone) mark_removed(fd_slot[k], batch);
        }
        if (monitor && (fds[monitor_at].revents & POLLIN)) {
          while (udev_device* raw = udev_monitor_receive_device(monitor.get())) {
            live::UdevDevicePtr dev(raw);
            handle_uevent(dev.get(), batch);
          }
        }
        retry_pending(batch);
      }
      deliver(batch);
    }
    queue.close();
  }

  void handle_uevent(udev_device* dev, std::vector<Frame>& batch) {
    const char* action = udev_device_get_action(dev);
    const char* node = udev_device_get_devnode(dev);
    const char* sysname = udev_device_get_sysname(dev);
    const char* syspath = udev_device_get_syspath(dev);
    if (!action || !node || !sysname || !syspath || std::strncmp(sysname, "event", 5) != 0) return;
    if (std::strcmp(action, "remove") == 0) {
      for (std::size_t i = 0; i < slots.size(); ++i)
        if (slots[i].mouse && slots[i].info.node == node) mark_removed(i, batch);
      return;
    }
    if (std::strcmp(action, "add") != 0) return;
    for (const PendingAdd& p : pending)
      if (p.node == node) return;  // a repeated "add"
    consider(PendingAdd{syspath, node, monotonic_now_us()}, batch);
  }

  // A node that appeared: is it a mouse, which slot is it, can we open it?
  // Anything not ready yet (parent not in sysfs, node not openable) goes back
  // to `pending` until kRetryOpenUs has passed.
  void consider(const PendingAdd& add, std::vector<Frame>& batch) {
    for (const Slot& s : slots)
      if (s.mouse && s.info.node == add.node) return;  // already bound
    const bool may_retry = monotonic_now_us() - add.first_try_us < kRetryOpenUs;
    live::UdevDevicePtr dev(udev_device_new_from_syspath(udev.get(), add.syspath.c_str()));
    if (!dev || !live::udev_parent_ready(dev.get())) {
      if (may_retry) pending.push_back(add);
      return;
    }
    if (!live::udev_is_mouse(dev.get())) return;
    const auto udev_info = live::info_from_udev(dev.get());
    if (!udev_info) return;

    std::optional<std::size_t> target;
    for (std::size_t i = 0; i < slots.size() && !target; ++i)
      if (!slots[i].mouse && !udev_info->port.empty() && slots[i].info.port == udev_info->port) target = i;
    if (!target && !options.append_new_mice) {
      log_info(udev_info->node + ": new mouse \"" + udev_info->name + "\" on port " + udev_info->port +
               " ignored (not one of the mice this session reads)");
      return;
    }
    auto mouse = EvdevMouse::open(udev_info->node, options.grab);
    if (!mouse) {
      if (may_retry)
        pending.push_back(add);
      else
        log_warning(mouse.error().message);
      return;
    }
    if (!target) {
      if (slots.size() > UINT16_MAX) return;
      slots.emplace_back();
      target = slots.size() - 1;
    } else {
      ++slots[*target].state.rebinds;
    }
    Slot& slot = slots[*target];
    DeviceInfo info = (*mouse)->info();
    info.mouse_dpi = udev_info->mouse_dpi;
    if (info.port.empty()) info.port = udev_info->port;
    slot.info = std::move(info);
    slot.state.present = true;
    slot.state.grab_requested = (*mouse)->grabbed();
    slot.state.clock_monotonic = (*mouse)->clock_monotonic();
    slot.mouse = std::move(*mouse);
    batch.push_back(Frame{monotonic_now_us(), static_cast<DeviceIndex>(*target), FrameKind::device_added, 0, 0});
    log_info(slot.info.node + ": mouse \"" + slot.info.name + "\" on port " + slot.info.port + " is device " +
             std::to_string(*target));
  }

  void retry_pending(std::vector<Frame>& batch) {
    if (pending.empty()) return;
    std::vector<PendingAdd> again;
    again.swap(pending);
    for (const PendingAdd& p : again) consider(p, batch);
  }

  void mark_removed(std::size_t i, std::vector<Frame>& batch) {
    Slot& slot = slots[i];
    slot.mouse.reset();
    slot.state.present = false;
    slot.state.grab_requested = false;
    ++slot.state.removals;
    batch.push_back(Frame{monotonic_now_us(), static_cast<DeviceIndex>(i), FrameKind::device_removed, 0, 0});
    log_info(slot.info.node + ": mouse on port " + slot.info.port + " removed");
  }

  // One round's frames, in time order, into the queue.
  void deliver(std::vector<Frame>& batch) {
    if (batch.empty()) return;
    std::stable_sort(batch.begin(), batch.end(), [](const Frame& a, const Frame& b) { return a.t_us < b.t_us; });
    // A frame older than one already delivered (another mouse's later frame
    // was read in an earlier round) keeps its kernel stamp: rewriting it
    // would misplace its counts in time and make a good mouse disagree with
    // the others. The estimator takes it while its step is open. Counted.
    for (const Frame& f : batch) {
      if (f.t_us < last_t_us) late.fetch_add(1, std::memory_order_relaxed);
      last_t_us = std::max(last_t_us, f.t_us);
    }
    const std::size_t lost = queue.push(batch);
    if (lost > 0 && queue.overflowed() == lost)
      log_warning("live mice: the consumer is too slow; frames are being lost (queue of " +
                  std::to_string(options.queue_frames) + " frames full)");
  }

  void fail(Error e) {
    std::lock_guard lock(error_mutex);
    if (!error) error = std::move(e);
  }
};

Result<std::unique_ptr<LiveSource>> LiveSource::open(const std::vector<std::string>& nodes_in,
                                                     LiveOptions options) {
  auto impl = std::make_unique<Impl>(options);

  // The monitor first, so a mouse unplugged while we open the others is seen.
  if (options.watch_hotplug) {
    impl->udev.reset(udev_new());
    if (impl->udev) impl->monitor.reset(udev_monitor_new_from_netlink(impl->udev.get(), "udev"));
    if (impl->monitor &&
        (udev_monitor_filter_add_match_subsystem_devtype(impl->monitor.get(), "input", nullptr) < 0 ||
         udev_monitor_enable_receiving(impl->monitor.get()) < 0))
      impl->monitor.reset();
    if (!impl->monitor)
      log_warning("live mice: cannot listen to udev; unplugged mice are still noticed, replugged ones are not");
  }

  std::vector<std::string> nodes = nodes_in;
  if (nodes.empty()) {
    auto mice = discover_mice();
    if (!mice) return std::move(mice).error();
    if (mice->empty())
      return Error{Errc::not_found,
                   "no mice found: no /dev/input/event* device with REL_X and REL_Y (plugged in?)"};
    for (const auto& m : *mice) nodes.push_back(m.node);
  }
  if (nodes.size() > UINT16_MAX) return Error{Errc::invalid_argument, "too many mice"};

  for (const std::string& node : nodes) {
    for (const auto& s : impl->slots)
      if (s.info.node == node) return Error{Errc::invalid_argument, node + ": given twice"};
    auto mouse = EvdevMouse::open(node, options.grab);
    if (!mouse) return std::move(mouse).error();
    Impl::Slot slot;
    slot.info = (*mouse)->info();
    if (auto u = describe_input_node(node)) {
      slot.info.mouse_dpi = u->mouse_dpi;
      if (slot.info.port.empty()) slot.info.port = u->port;
    }
    slot.state.present = true;
    slot.state.grab_requested = (*mouse)->grabbed();
    slot.state.clock_monotonic = (*mouse)->clock_monotonic();
    slot.mouse = std::move(*mouse);
    impl->slots.push_back(std::move(slot));
  }

  impl->wake_fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (impl->wake_fd < 0)
    return Error{Errc::io_error, std::string("live mice: eventfd failed: ") + std::strerror(errno)};
  Impl* raw = impl.get();
  try {
    impl->thread = std::thread([raw] { raw->run(); });
  } catch (const std::system_error& e) {
    return Error{Errc::io_error, std::string("live mice: cannot start the reader thread: ") + e.what()};
  }
  return std::unique_ptr<LiveSource>(new LiveSource(std::move(impl)));
}

LiveSource::LiveSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

LiveSource::~LiveSource() {
  stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

void LiveSource::stop() {
  if (impl_->stopping.exchange(true)) return;
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto n = ::write(impl_->wake_fd, &one, sizeof one);
}

std::vector<DeviceInfo> LiveSource::devices() const {
  std::lock_guard lock(impl_->mutex);
  std::vector<DeviceInfo> out;
  out.reserve(impl_->slots.size());
  for (const auto& s : impl_->slots) out.push_back(s.info);
  return out;
}

Result<std::size_t> LiveSource::read(std::span<Frame> out) {
  const std::size_t n = impl_->queue.pop(out, impl_->options.read_timeout);
  if (n == 0) {
    std::lock_guard lock(impl_->error_mutex);
    if (impl_->error) return *impl_->error;
  }
  return n;
}

bool LiveSource::at_end() const { return impl_->queue.drained_and_closed(); }

std::string LiveSource::description() const {
  std::string d = "live mice";
  const auto devs = devices();
  for (std::size_t i = 0; i < devs.size(); ++i) d += (i == 0 ? " " : ", ") + devs[i].node;
  return d;
}

LiveDeviceState LiveSource::state(DeviceIndex device) const {
  std::lock_guard lock(impl_->mutex);
  if (device >= impl_->slots.size()) return {};
  return impl_->slots[device].state;
}

std::uint64_t LiveSource::overflowed_frames() const { return impl_->queue.overflowed(); }
std::uint64_t LiveSource::late_frames() const { return impl_->late.load(); }

}  // namespace odomice
