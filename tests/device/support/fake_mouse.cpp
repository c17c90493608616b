// SPDX-License-Identifier: MIT
#include "fake_mouse.hpp"

#include <linux/input.h>

#include <array>
#include <cstdio>

#include "odomice/frame.hpp"

namespace odomice::test {
namespace {

// A little-endian byte buffer of a fixed size, as the kernel fills it.
template <std::size_t N>
struct Bits {
  std::array<unsigned char, N> bytes{};
  void set(unsigned bit) { bytes.at(bit / 8) |= static_cast<unsigned char>(1u << (bit % 8)); }
};

template <std::size_t N>
std::string hex(const std::array<unsigned char, N>& bytes) {
  std::string out;
  char buf[3];
  for (unsigned char b : bytes) {
    std::snprintf(buf, sizeof buf, "%02X", b);
    out += buf;
  }
  return out;
}

// A NUL-terminated string in the 255-byte buffer libevdev passes.
std::string string_ioctl(const char* name, const std::string& value) {
  std::array<unsigned char, 255> buf{};
  for (std::size_t i = 0; i < value.size() && i + 1 < buf.size(); ++i)
    buf[i] = static_cast<unsigned char>(value[i]);
  return std::string(name) + "(0) " + std::to_string(value.size() + 1) + " " + hex(buf) + "\n";
}

std::string u16le(std::uint16_t v) {
  char buf[5];
  std::snprintf(buf, sizeof buf, "%02X%02X", v & 0xff, v >> 8);
  return buf;
}

std::string hex4(std::uint16_t v) {
  char buf[5];
  std::snprintf(buf, sizeof buf, "%04x", v);
  return buf;
}

struct Capabilities {
  Bits<8> ev, rel, abs, msc, sw, led, snd, prop;
  Bits<96> key;
  Bits<16> ff;
  // sysfs text of capabilities/ev, rel, key, abs (kernel "%lx" words, high first)
  std::string ev_text, rel_text, key_text, abs_text;
};

Capabilities capabilities(FakeKind kind) {
  Capabilities c;
  c.ev.set(EV_SYN);
  c.ev.set(EV_KEY);
  switch (kind) {
    case FakeKind::mouse:
      c.ev.set(EV_REL);
      c.ev.set(EV_MSC);
      c.rel.set(REL_X);
      c.rel.set(REL_Y);
      c.rel.set(REL_WHEEL);
      c.key.set(BTN_LEFT);
      c.key.set(BTN_RIGHT);
      c.key.set(BTN_MIDDLE);
      c.msc.set(MSC_SCAN);
      c.ev_text = "17";
      c.rel_text = "103";
      c.key_text = "70000 0 0 0 0";
      c.abs_text = "0";
      break;
    case FakeKind::keyboard:
      c.ev.set(EV_MSC);
      c.ev.set(EV_LED);
      for (unsigned k = KEY_ESC; k <= KEY_SPACE; ++k) c.key.set(k);
      c.msc.set(MSC_SCAN);
      c.led.set(LED_NUML);
      c.led.set(LED_CAPSL);
      c.ev_text = "20013";
      c.rel_text = "0";
      c.key_text = "3fffffffffffffe";  // KEY_ESC..KEY_SPACE (bits 1..57)
      c.abs_text = "0";
      break;
    case FakeKind::touchpad:
      c.ev.set(EV_ABS);
      c.abs.set(ABS_X);
      c.abs.set(ABS_Y);
      c.key.set(BTN_LEFT);
      c.key.set(BTN_TOOL_FINGER);
      c.key.set(BTN_TOUCH);
      c.prop.set(INPUT_PROP_POINTER);
      c.prop.set(INPUT_PROP_BUTTONPAD);
      c.ev_text = "b";
      c.rel_text = "0";
      c.key_text = "420 10000 0 0 0 0";
      c.abs_text = "3";
      break;
  }
  return c;
}

}  // namespace

std::string FakeDevice::usb_port() const { return port_from_phys(phys); }

std::string umockdev_description(const FakeDevice& d) {
  const std::string input = "input" + std::to_string(d.input_number);
  const std::string event = "event" + std::to_string(d.event_number);
  const std::string parent = "/devices/pci0000:00/0000:00:14.0/usb1/odomice-fake/input/" + input;
  const int minor = 64 + d.event_number;
  const Capabilities c = capabilities(d.kind);
  const std::string product = "3/" + hex4(d.vendor) + "/" + hex4(d.product) + "/111";

  std::string s;
  s += "P: " + parent + "/" + event + "\n";
  s += "N: input/" + event + "\n";
  s += "E: DEVNAME=/dev/input/" + event + "\n";
  s += "E: MAJOR=13\n";
  s += "E: MINOR=" + std::to_string(minor) + "\n";
  s += "E: SUBSYSTEM=input\n";
  s += "E: ID_INPUT=1\n";
  switch (d.kind) {
    case FakeKind::mouse: s += "E: ID_INPUT_MOUSE=1\n"; break;
    case FakeKind::keyboard: s += "E: ID_INPUT_KEY=1\nE: ID_INPUT_KEYBOARD=1\n"; break;
    case FakeKind::touchpad: s += "E: ID_INPUT_TOUCHPAD=1\n"; break;
  }
  if (d.mouse_dpi) s += "E: MOUSE_DPI=" + *d.mouse_dpi + "\n";
  s += "A: dev=13:" + std::to_string(minor) + "\n";
  s += "L: device=../../" + input + "\n\n";

  s += "P: " + parent + "\n";
  s += "E: NAME=\"" + d.name + "\"\n";
  s += "E: PHYS=\"" + d.phys + "\"\n";
  s += "E: PRODUCT=" + product + "\n";
  s += "E: EV=" + c.ev_text + "\n";
  s += "E: REL=" + c.rel_text + "\n";
  s += "E: KEY=" + c.key_text + "\n";
  s += "E: SUBSYSTEM=input\n";
  s += "A: name=" + d.name + "\n";
  s += "A: phys=" + d.phys + "\n";
  s += "A: uniq=\n";
  s += "A: id/bustype=0003\n";
  s += "A: id/vendor=" + hex4(d.vendor) + "\n";
  s += "A: id/product=" + hex4(d.product) + "\n";
  s += "A: id/version=0111\n";
  s += "A: capabilities/ev=" + c.ev_text + "\n";
  s += "A: capabilities/rel=" + c.rel_text + "\n";
  s += "A: capabilities/key=" + c.key_text + "\n";
  s += "A: capabilities/abs=" + c.abs_text + "\n";
  return s;
}

std::string ioctl_dump(const FakeDevice& d) {
  const Capabilities c = capabilities(d.kind);
  std::string s = "@DEV " + d.node() + "\n";
  s += "EVIOCGVERSION 0 01000100\n";
  s += "EVIOCGID 0 0300" + u16le(d.vendor) + u16le(d.product) + "1101\n";
  s += string_ioctl("EVIOCGNAME", d.name);
  s += string_ioctl("EVIOCGPHYS", d.phys);
  s += string_ioctl("EVIOCGUNIQ", "");
  s += "EVIOCGPROP(0) 8 " + hex(c.prop.bytes) + "\n";
  s += "EVIOCGBIT(0) 8 " + hex(c.ev.bytes) + "\n";
  s += "EVIOCGBIT(1) 96 " + hex(c.key.bytes) + "\n";
  s += "EVIOCGBIT(2) 8 " + hex(c.rel.bytes) + "\n";
  s += "EVIOCGBIT(3) 8 " + hex(c.abs.bytes) + "\n";
  s += "EVIOCGBIT(4) 8 " + hex(c.msc.bytes) + "\n";
  s += "EVIOCGBIT(5) 8 " + hex(c.sw.bytes) + "\n";
  s += "EVIOCGBIT(17) 8 " + hex(c.led.bytes) + "\n";
  s += "EVIOCGBIT(18) 8 " + hex(c.snd.bytes) + "\n";
  s += "EVIOCGBIT(21) 16 " + hex(c.ff.bytes) + "\n";
  if (d.kind == FakeKind::touchpad) {
    // struct input_absinfo: value, minimum, maximum, fuzz, flat, resolution
    s += "EVIOCGABS 0 000000000000000010270000000000000000000028000000\n";
    s += "EVIOCGABS(1) 0 000000000000000088130000000000000000000028000000\n";
  }
  s += "EVIOCGKEY(0) 96 " + hex(Bits<96>{}.bytes) + "\n";
  s += "EVIOCGLED(0) 8 " + hex(Bits<8>{}.bytes) + "\n";
  s += "EVIOCGSW(0) 8 " + hex(Bits<8>{}.bytes) + "\n";
  return s;
}

FakeDevice mouse_on_port(int event_number, int port) {
  FakeDevice d;
  d.event_number = event_number;
  d.input_number = event_number + 100;
  d.name = "Fake Mouse on port " + std::to_string(port);
  d.phys = "usb-0000:00:14.0-" + std::to_string(port) + "/input0";
  return d;
}

std::string evemu_line(std::int64_t t_us, int type, int code, int value) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "E: %lld.%06lld %04x %04x %d\n",
                static_cast<long long>(t_us / 1000000), static_cast<long long>(t_us % 1000000),
                type, code, value);
  return buf;
}

std::string evemu_motion(std::int64_t t_us, int dx, int dy) {
  std::string s;
  if (dx != 0) s += evemu_line(t_us, EV_REL, REL_X, dx);
  if (dy != 0) s += evemu_line(t_us, EV_REL, REL_Y, dy);
  s += evemu_line(t_us, EV_SYN, SYN_REPORT, 0);
  return s;
}

}  // namespace odomice::test
