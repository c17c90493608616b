// SPDX-License-Identifier: MIT
#include "fake_testbed.hpp"

#include <linux/input.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <umockdev.h>

namespace odomice::test {
namespace {

std::string event_syspath(const FakeDevice& d) {
  return "/sys/devices/pci0000:00/0000:00:14.0/usb1/odomice-fake/input/input" +
         std::to_string(d.input_number) + "/event" + std::to_string(d.event_number);
}

std::string parent_syspath(const FakeDevice& d) {
  return "/sys/devices/pci0000:00/0000:00:14.0/usb1/odomice-fake/input/input" +
         std::to_string(d.input_number);
}

}  // namespace

std::int64_t monotonic_now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

FakeTestbed::FakeTestbed() {
  bed_ = umockdev_testbed_new();
  char tmpl[] = "/tmp/odomice-fake-XXXXXX";
  if (mkdtemp(tmpl)) scratch_ = tmpl;
}

FakeTestbed::~FakeTestbed() {
  if (bed_) g_object_unref(bed_);
  if (!scratch_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(scratch_, ec);
  }
}

bool FakeTestbed::add(const FakeDevice& device, bool announce) {
  GError* err = nullptr;
  if (!umockdev_testbed_add_from_string(bed_, umockdev_description(device).c_str(), &err)) {
    error_ = std::string("add_from_string: ") + (err ? err->message : "?");
    if (err) g_error_free(err);
    return false;
  }
  const std::string ioctl_file = scratch_ + "/event" + std::to_string(device.event_number) + ".ioctl";
  {
    std::ofstream out(ioctl_file);
    out << ioctl_dump(device);
  }
  if (!umockdev_testbed_load_ioctl(bed_, device.node().c_str(), ioctl_file.c_str(), &err)) {
    error_ = std::string("load_ioctl: ") + (err ? err->message : "?");
    if (err) g_error_free(err);
    return false;
  }
  if (announce) umockdev_testbed_uevent(bed_, event_syspath(device).c_str(), "add");
  return true;
}

void FakeTestbed::remove(const FakeDevice& device) {
  umockdev_testbed_uevent(bed_, event_syspath(device).c_str(), "remove");
  umockdev_testbed_remove_device(bed_, event_syspath(device).c_str());
  umockdev_testbed_remove_device(bed_, parent_syspath(device).c_str());
}

namespace {

input_event make_event(std::int64_t t_us, int type, int code, int value) {
  input_event ev{};
  ev.input_event_sec = static_cast<decltype(ev.input_event_sec)>(t_us / 1000000);
  ev.input_event_usec = static_cast<decltype(ev.input_event_usec)>(t_us % 1000000);
  ev.type = static_cast<__u16>(type);
  ev.code = static_cast<__u16>(code);
  ev.value = value;
  return ev;
}

}  // namespace

bool FakeTestbed::write_events(const FakeDevice& device, const input_event* events, std::size_t n) {
  const int fd = umockdev_testbed_get_dev_fd(bed_, device.node().c_str());
  if (fd < 0) {
    error_ = device.node() + ": no emulated node";
    return false;
  }
  // One write() per frame: the pty then hands whole frames to the reader.
  const char* p = reinterpret_cast<const char*>(events);
  std::size_t left = n * sizeof(input_event);
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      error_ = device.node() + ": write: " + std::strerror(errno);
      return false;
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  return true;
}

bool FakeTestbed::write_event(const FakeDevice& device, std::int64_t t_us, int type, int code,
                              int value) {
  const input_event ev = make_event(t_us, type, code, value);
  return write_events(device, &ev, 1);
}

bool FakeTestbed::write_motion(const FakeDevice& device, std::int64_t t_us, int dx, int dy) {
  input_event evs[3];
  std::size_t n = 0;
  if (dx != 0) evs[n++] = make_event(t_us, EV_REL, REL_X, dx);
  if (dy != 0) evs[n++] = make_event(t_us, EV_REL, REL_Y, dy);
  evs[n++] = make_event(t_us, EV_SYN, SYN_REPORT, 0);
  return write_events(device, evs, n);
}

bool FakeTestbed::write_dropped(const FakeDevice& device, std::int64_t t_us) {
  return write_event(device, t_us, EV_SYN, SYN_DROPPED, 0);
}

std::string FakeTestbed::root_dir() const {
  gchar* root = umockdev_testbed_get_root_dir(bed_);
  std::string out = root ? root : "";
  g_free(root);
  return out;
}

std::string FakeTestbed::node_path(const FakeDevice& device) const { return root_dir() + device.node(); }

}  // namespace odomice::test
