// SPDX-License-Identifier: MIT
// udev_discovery.cpp — enumerating mice through libudev (device_discovery.hpp).
#include <linux/input-event-codes.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "odomice/device_discovery.hpp"
#include "udev_mice.hpp"

namespace odomice {
namespace live {
namespace {

const char* prop(udev_device* d, const char* key) {
  return d ? udev_device_get_property_value(d, key) : nullptr;
}

bool prop_is_one(udev_device* d, const char* key) {
  const char* v = prop(d, key);
  return v && std::strcmp(v, "1") == 0;
}

// udev quotes NAME and PHYS ("\"Logitech USB Optical Mouse\"").
std::string unquote(const char* v) {
  std::string s = v ? v : "";
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// A sysfs capabilities/* attribute: hex words separated by spaces, most
// significant first; bit k is bit k%64 of word (n-1-k/64).
bool capability_bit(const char* text, unsigned bit) {
  if (!text) return false;
  std::vector<unsigned long long> words;
  const char* p = text;
  const char* end = text + std::strlen(text);
  while (p < end) {
    while (p < end && *p == ' ') ++p;
    if (p >= end) break;
    unsigned long long w = 0;
    const auto r = std::from_chars(p, end, w, 16);
    if (r.ec != std::errc()) return false;
    words.push_back(w);
    p = r.ptr;
  }
  const std::size_t word = bit / 64;
  if (word >= words.size()) return false;
  return (words[words.size() - 1 - word] >> (bit % 64)) & 1u;
}

std::uint16_t hex16(const char* v) {
  if (!v) return 0;
  unsigned value = 0;
  const char* end = v + std::strlen(v);
  std::from_chars(v, end, value, 16);
  return static_cast<std::uint16_t>(value);
}

// eventN → N, for ordering; nodes without a number go last.
long event_number(const std::string& node) {
  const auto pos = node.rfind("event");
  if (pos == std::string::npos) return 1L << 30;
  return std::strtol(node.c_str() + pos + 5, nullptr, 10);
}

}  // namespace

bool udev_parent_ready(udev_device* dev) {
  udev_device* parent = udev_device_get_parent_with_subsystem_devtype(dev, "input", nullptr);
  return parent && udev_device_get_sysattr_value(parent, "capabilities/rel") != nullptr;
}

bool udev_is_mouse(udev_device* dev) {
  udev_device* parent = udev_device_get_parent_with_subsystem_devtype(dev, "input", nullptr);
  const char* rel = udev_device_get_sysattr_value(parent, "capabilities/rel");
  if (!capability_bit(rel, REL_X) || !capability_bit(rel, REL_Y)) return false;
  if (prop(dev, "ID_INPUT")) {
    // udev's input_id builtin classified it: trust it, and skip every
    // pointer that is not a mouse moved over a surface.
    return prop_is_one(dev, "ID_INPUT_MOUSE") && !prop_is_one(dev, "ID_INPUT_TOUCHPAD") &&
           !prop_is_one(dev, "ID_INPUT_TABLET") && !prop_is_one(dev, "ID_INPUT_JOYSTICK") &&
           !prop_is_one(dev, "ID_INPUT_POINTINGSTICK");
  }
  // No udev database: decide from the capability bits.
  const char* key = udev_device_get_sysattr_value(parent, "capabilities/key");
  const char* abs = udev_device_get_sysattr_value(parent, "capabilities/abs");
  return capability_bit(key, BTN_LEFT) && !capability_bit(abs, ABS_X);
}

std::optional<DeviceInfo> info_from_udev(udev_device* dev) {
  const char* node = udev_device_get_devnode(dev);
  if (!node) return std::nullopt;
  DeviceInfo info;
  info.node = node;
  udev_device* parent = udev_device_get_parent_with_subsystem_devtype(dev, "input", nullptr);
  if (parent) {
    const char* name = udev_device_get_sysattr_value(parent, "name");
    info.name = name ? std::string(name) : unquote(prop(parent, "NAME"));
    const char* phys = udev_device_get_sysattr_value(parent, "phys");
    info.phys = phys ? std::string(phys) : unquote(prop(parent, "PHYS"));
    info.bustype = hex16(udev_device_get_sysattr_value(parent, "id/bustype"));
    info.vendor = hex16(udev_device_get_sysattr_value(parent, "id/vendor"));
    info.product = hex16(udev_device_get_sysattr_value(parent, "id/product"));
    info.version = hex16(udev_device_get_sysattr_value(parent, "id/version"));
    if (info.vendor == 0 && info.product == 0) {
      // PRODUCT=bus/vendor/product/version, hex
      const std::string p = prop(parent, "PRODUCT") ? prop(parent, "PRODUCT") : "";
      std::vector<std::string> parts;
      std::size_t start = 0;
      for (std::size_t i = 0; i <= p.size(); ++i)
        if (i == p.size() || p[i] == '/') {
          parts.push_back(p.substr(start, i - start));
          start = i + 1;
        }
      if (parts.size() == 4) {
        info.bustype = hex16(parts[0].c_str());
        info.vendor = hex16(parts[1].c_str());
        info.product = hex16(parts[2].c_str());
        info.version = hex16(parts[3].c_str());
      }
    }
  }
  info.port = port_from_phys(info.phys);
  if (info.port.empty())
    if (const char* group = prop(dev, "LIBINPUT_DEVICE_GROUP")) info.port = port_from_device_group(group);
  if (const char* dpi = prop(dev, "MOUSE_DPI")) info.mouse_dpi = parse_mouse_dpi(dpi);
  return info;
}

}  // namespace live

using namespace live;

std::optional<int> parse_mouse_dpi(std::string_view value) {
  std::optional<int> first;
  std::size_t i = 0;
  while (i < value.size()) {
    while (i < value.size() && value[i] == ' ') ++i;
    if (i >= value.size()) break;
    const bool is_default = value[i] == '*';
    if (is_default) ++i;
    int dpi = 0;
    const auto r = std::from_chars(value.data() + i, value.data() + value.size(), dpi);
    if (r.ec != std::errc() || dpi <= 0) return std::nullopt;
    i = static_cast<std::size_t>(r.ptr - value.data());
    if (i < value.size() && value[i] == '@') {  // @rate_hz
      ++i;
      int hz = 0;
      const auto r2 = std::from_chars(value.data() + i, value.data() + value.size(), hz);
      if (r2.ec != std::errc()) return std::nullopt;
      i = static_cast<std::size_t>(r2.ptr - value.data());
    }
    if (i < value.size() && value[i] != ' ') return std::nullopt;
    if (is_default) return dpi;
    if (!first) first = dpi;
  }
  return first;
}

namespace {

template <class Visit>
Status for_each_input_event_device(Visit&& visit) {
  UdevPtr u(udev_new());
  if (!u) return Error{Errc::io_error, "udev: cannot create a libudev context (is /sys mounted?)"};
  UdevEnumeratePtr e(udev_enumerate_new(u.get()));
  if (!e) return Error{Errc::io_error, "udev: cannot enumerate input devices"};
  udev_enumerate_add_match_subsystem(e.get(), "input");
  udev_enumerate_add_match_sysname(e.get(), "event*");
  if (udev_enumerate_scan_devices(e.get()) < 0)
    return Error{Errc::io_error, "udev: scanning /sys/class/input failed"};
  udev_list_entry* entry = nullptr;
  udev_list_entry_foreach(entry, udev_enumerate_get_list_entry(e.get())) {
    UdevDevicePtr dev(udev_device_new_from_syspath(u.get(), udev_list_entry_get_name(entry)));
    if (dev && !visit(dev.get())) break;
  }
  return {};
}

}  // namespace

Result<std::vector<DeviceInfo>> discover_mice() {
  std::vector<DeviceInfo> mice;
  auto status = for_each_input_event_device([&](udev_device* dev) {
    if (udev_is_mouse(dev))
      if (auto info = info_from_udev(dev)) mice.push_back(std::move(*info));
    return true;
  });
  if (!status) return std::move(status).error();
  std::stable_sort(mice.begin(), mice.end(), [](const DeviceInfo& a, const DeviceInfo& b) {
    return event_number(a.node) < event_number(b.node);
  });
  return mice;
}

Result<DeviceInfo> describe_input_node(const std::string& node) {
  std::optional<DeviceInfo> found;
  auto status = for_each_input_event_device([&](udev_device* dev) {
    const char* devnode = udev_device_get_devnode(dev);
    if (devnode && node == devnode) {
      found = info_from_udev(dev);
      return false;
    }
    return true;
  });
  if (!status) return std::move(status).error();
  if (!found) return Error{Errc::not_found, node + ": udev knows no input device with this node"};
  return std::move(*found);
}

Error input_node_error(const std::string& node, int errno_value, std::string_view what) {
  const std::string op(what);
  switch (errno_value) {
    case EACCES:
    case EPERM:
      return Error{Errc::permission_denied,
                   node + ": permission denied (" + op +
                       "): this user may not read input devices; add it to the 'input' group "
                       "(usermod -aG input USER, then log in again) or install the udev rule "
                       "packaging/70-odomice.rules as " + kUdevRuleInstalledPath};
    case ENOENT:
      return Error{Errc::not_found, node + ": no such device node (" + op + ")"};
    case ENODEV:
    case ENXIO:
      return Error{Errc::no_device, node + ": the device is gone (unplugged?) (" + op + ")"};
    case EBUSY:
      return Error{Errc::busy, node + ": another program has grabbed this mouse (" + op +
                                   ": device busy); close it (another odomice record?) or go "
                                   "without --grab"};
    default:
      return Error{Errc::io_error, node + ": " + op + " failed: " + std::strerror(errno_value)};
  }
}

}  // namespace odomice
