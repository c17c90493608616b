// SPDX-License-Identifier: MIT
#include "evdev_mouse.hpp"

#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "odomice/device_discovery.hpp"
#include "odomice/log.hpp"

namespace odomice::live {
namespace {

std::int64_t event_time_us(const input_event& ev) {
  return static_cast<std::int64_t>(ev.input_event_sec) * 1'000'000 + ev.input_event_usec;
}

}  // namespace

Result<std::unique_ptr<EvdevMouse>> EvdevMouse::open(const std::string& node, bool grab) {
  std::unique_ptr<EvdevMouse> m(new EvdevMouse);
  m->node_ = node;
  m->fd_ = ::open(node.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (m->fd_ < 0) return input_node_error(node, errno, "open");

  const int rc = libevdev_new_from_fd(m->fd_, &m->dev_);
  if (rc < 0) {
    m->dev_ = nullptr;
    if (-rc == ENOTTY || -rc == EINVAL)
      return Error{Errc::invalid_argument, node + ": not an evdev input device"};
    return input_node_error(node, -rc, "reading the device description");
  }
  if (!libevdev_has_event_code(m->dev_, EV_REL, REL_X) || !libevdev_has_event_code(m->dev_, EV_REL, REL_Y))
    return Error{Errc::invalid_argument,
                 node + ": \"" + libevdev_get_name(m->dev_) + "\" is not a mouse (no REL_X / REL_Y axes)"};

  // Right after open, so every event we read is on the shared clock.
  const int clock_rc = libevdev_set_clock_id(m->dev_, CLOCK_MONOTONIC);
  m->clock_monotonic_ = clock_rc == 0;
  if (clock_rc < 0)
    log_warning(node + ": the device refused CLOCK_MONOTONIC timestamps (EVIOCSCLOCKID: " +
                std::strerror(-clock_rc) + "); its events keep the device's default clock");

  if (grab) {
    const int grab_rc = libevdev_grab(m->dev_, LIBEVDEV_GRAB);
    if (grab_rc < 0) return input_node_error(node, -grab_rc, "EVIOCGRAB");
    m->grabbed_ = true;
    log(LogLevel::debug, node + ": grabbed (EVIOCGRAB)");
  }
  return m;
}

EvdevMouse::~EvdevMouse() {
  if (dev_) {
    if (grabbed_) libevdev_grab(dev_, LIBEVDEV_UNGRAB);  // fails harmlessly when unplugged
    libevdev_free(dev_);
  }
  if (fd_ >= 0) ::close(fd_);
}

DeviceInfo EvdevMouse::info() const {
  DeviceInfo info;
  info.node = node_;
  if (const char* name = libevdev_get_name(dev_)) info.name = name;
  if (const char* phys = libevdev_get_phys(dev_)) info.phys = phys;
  info.port = port_from_phys(info.phys);
  info.bustype = static_cast<std::uint16_t>(libevdev_get_id_bustype(dev_));
  info.vendor = static_cast<std::uint16_t>(libevdev_get_id_vendor(dev_));
  info.product = static_cast<std::uint16_t>(libevdev_get_id_product(dev_));
  info.version = static_cast<std::uint16_t>(libevdev_get_id_version(dev_));
  return info;
}

EvdevMouse::Drain EvdevMouse::drain(DeviceIndex index, std::vector<Frame>& out, Counts& counts) {
  for (;;) {
    input_event ev{};
    int rc = libevdev_next_event(dev_, LIBEVDEV_READ_FLAG_NORMAL, &ev);
    if (rc == -EAGAIN) return Drain::ok;
    if (rc == LIBEVDEV_READ_STATUS_SYNC) {
      // The kernel dropped events (ev is the SYN_DROPPED). The frame being
      // summed is incomplete: discard it, mark the gap, let libevdev resync
      // (for a mouse the delta is only button state, which we do not use).
      out.push_back(Frame{event_time_us(ev), index, FrameKind::dropped, 0, 0});
      ++counts.dropped;
      dx_ = dy_ = 0;
      has_motion_ = false;
      while (rc == LIBEVDEV_READ_STATUS_SYNC) rc = libevdev_next_event(dev_, LIBEVDEV_READ_FLAG_SYNC, &ev);
      if (rc == -EAGAIN) continue;
    }
    if (rc == -ENODEV) return Drain::gone;
    if (rc < 0) {
      log_warning(node_ + ": reading events failed (" + std::strerror(-rc) + "); treating the mouse as removed");
      return Drain::gone;
    }
    if (ev.type == EV_REL) {
      if (ev.code == REL_X) {
        dx_ += ev.value;
        has_motion_ = true;
      } else if (ev.code == REL_Y) {
        dy_ += ev.value;
        has_motion_ = true;
      }
    } else if (ev.type == EV_SYN && ev.code == SYN_REPORT) {
      if (has_motion_) {
        out.push_back(Frame{event_time_us(ev), index, FrameKind::motion, dx_, dy_});
        ++counts.frames;
      }
      dx_ = dy_ = 0;
      has_motion_ = false;
    }
  }
}

}  // namespace odomice::live
