// SPDX-License-Identifier: MIT
// decode_raw_frames: an odomice.RawFrames message → devices and frames
// (contract: odomice/foxglove_decode.hpp). A SAX handler over nlohmann's
// iterative parser, so no document tree is built and nothing is allocated
// beyond the limits: the state is which of the schema's few objects we are
// in, and how deep inside a value of an unknown key (skipped).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "odomice/foxglove_decode.hpp"
#include "odomice/foxglove_json.hpp"

namespace odomice::foxglove {
namespace {

using json = nlohmann::json;

// Where the parser is: the schema's objects and arrays.
enum class In { start, top, timestamp, devices, device, frames, frame, done };

// The known keys of each object, as bits of `seen`.
constexpr unsigned kTopTimestamp = 1, kTopDevices = 2, kTopFrames = 4;
constexpr unsigned kSec = 1, kNsec = 2;
constexpr unsigned kIndex = 1, kName = 2, kPort = 4, kNode = 8;
constexpr unsigned kTUs = 1, kDevice = 2, kKind = 4, kDx = 8, kDy = 16;

constexpr std::uint64_t kNsPerS = 1'000'000'000u;

// At most 40 printable ASCII characters of the input, for error messages.
std::string quote(std::string_view text) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < 40; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > 40) out += "...";
  return out + "'";
}

class Decoder {
 public:
  Decoder(const RawFramesLimits& limits, std::size_t size) : limits_(limits), size_(size) {}

  // nlohmann's SAX interface.
  bool null() { return scalar("null"); }
  bool boolean(bool) { return scalar("a boolean"); }
  bool number_integer(json::number_integer_t v) { return integer(v, false); }
  bool number_unsigned(json::number_unsigned_t v) {
    constexpr auto kMax = static_cast<json::number_unsigned_t>(std::numeric_limits<std::int64_t>::max());
    return v > kMax ? integer(0, true) : integer(static_cast<std::int64_t>(v), false);
  }
  bool number_float(json::number_float_t, const std::string& text) {
    return scalar(("the number " + quote(text)).c_str());
  }
  bool binary(json::binary_t&) { return scalar("binary"); }
  bool string(std::string& s);
  bool key(std::string& k);
  bool start_object(std::size_t);
  bool end_object();
  bool start_array(std::size_t);
  bool end_array();
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception&) {
    // nlohmann's own text quotes the input: name the place instead (its
    // position counts the bytes read, the end of the input included).
    if (error_.empty())
      error_ = "not valid JSON (near byte " + std::to_string(std::min(position, size_)) + " of " +
               std::to_string(size_) + ")";
    return false;
  }

  Result<RawFrames> finish(bool parsed);

 private:
  bool fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
    return false;
  }
  // The path of the current value, e.g. "frames[3].dx".
  std::string where() const;
  std::string expected(const char* what, const char* got) const {
    return where() + ": expected " + what + ", got " + got;
  }
  // True when the current value is ignored (unknown key, or inside one).
  bool skipping_scalar() {
    if (skip_depth_ > 0) return true;
    if (skip_next_) {
      skip_next_ = false;
      return true;
    }
    return false;
  }
  bool skipping_container() {
    if (skip_depth_ > 0) {
      ++skip_depth_;
      return true;
    }
    if (skip_next_) {
      skip_next_ = false;
      skip_depth_ = 1;
      return true;
    }
    return false;
  }
  bool scalar(const char* got);
  bool integer(std::int64_t v, bool beyond_int64);
  // "missing \"a\" \"b\"" for the keys whose bits are not in `seen`; "" when none is.
  static std::string missing(unsigned seen, const char* const* names, std::size_t count);

  const RawFramesLimits& limits_;
  std::size_t size_;
  std::string error_;
  In in_ = In::start;
  int skip_depth_ = 0;
  bool skip_next_ = false;
  unsigned key_ = 0;  // the current key's bit in its object
  unsigned top_seen_ = 0, seen_ = 0;
  std::uint64_t sec_ = 0, nsec_ = 0;
  DeviceInfo device_;
  Frame frame_;
  std::int64_t device_index_ = 0;
  RawFrames out_;
};

std::string Decoder::where() const {
  const char* key = "";
  switch (in_) {
    case In::timestamp: key = key_ == kSec ? "sec" : "nsec"; return std::string("timestamp.") + key;
    case In::device:
      key = key_ == kIndex ? "index" : key_ == kName ? "name" : key_ == kPort ? "port" : "node";
      return "devices[" + std::to_string(out_.devices.size()) + "]." + key;
    case In::frame:
      key = key_ == kTUs ? "t_us" : key_ == kDevice ? "device" : key_ == kKind ? "kind" : key_ == kDx ? "dx" : "dy";
      return "frames[" + std::to_string(out_.frames.size()) + "]." + key;
    case In::devices: return "devices[" + std::to_string(out_.devices.size()) + "]";
    case In::frames: return "frames[" + std::to_string(out_.frames.size()) + "]";
    case In::top: return key_ == kTopTimestamp ? "timestamp" : key_ == kTopDevices ? "devices" : "frames";
    case In::start:
    case In::done: break;
  }
  return "message";
}

bool Decoder::scalar(const char* got) {
  if (skipping_scalar()) return true;
  switch (in_) {
    case In::start: return fail(expected("an object", got));
    case In::top:
      return fail(expected(key_ == kTopTimestamp ? "an object {\"sec\", \"nsec\"}" : "an array", got));
    case In::devices:
    case In::frames: return fail(expected("an object", got));
    case In::timestamp: return fail(expected("an integer", got));
    case In::device: return fail(expected(key_ == kIndex ? "an integer" : "a string", got));
    case In::frame: return fail(expected(key_ == kKind ? "a string" : "an integer", got));
    case In::done: break;
  }
  return fail("trailing data after the message");
}

bool Decoder::integer(std::int64_t v, bool beyond_int64) {
  if (skipping_scalar()) return true;
  const auto in_range = [&](std::int64_t lo, std::int64_t hi) { return !beyond_int64 && v >= lo && v <= hi; };
  const auto range = [&](const std::string& r) {
    return fail(where() + ": " + (beyond_int64 ? std::string("a number beyond int64") : std::to_string(v)) +
                " is outside " + r);
  };
  constexpr std::int64_t kI32Min = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t kI32Max = std::numeric_limits<std::int32_t>::max();
  constexpr std::int64_t kI64Max = std::numeric_limits<std::int64_t>::max();
  switch (in_) {
    case In::timestamp:
      if (key_ == kSec) {
        if (!in_range(0, kI64Max)) return range("[0, 2^63)");
        sec_ = static_cast<std::uint64_t>(v);
      } else {
        if (!in_range(0, 999'999'999)) return range("[0, 999999999]");
        nsec_ = static_cast<std::uint64_t>(v);
      }
      seen_ |= key_;
      return true;
    case In::device:
      if (key_ != kIndex) return fail(expected("a string", "an integer"));
      if (beyond_int64) return range("int64");
      device_index_ = v;
      seen_ |= key_;
      return true;
    case In::frame:
      switch (key_) {
        case kTUs:
          if (beyond_int64) return range("int64");
          frame_.t_us = v;
          break;
        case kDevice:
          if (!in_range(0, std::numeric_limits<DeviceIndex>::max())) return range("[0, 65535]");
          frame_.device = static_cast<DeviceIndex>(v);
          break;
        case kKind: return fail(expected("a string", "an integer"));
        default:
          if (!in_range(kI32Min, kI32Max)) return range("int32");
          (key_ == kDx ? frame_.dx : frame_.dy) = static_cast<std::int32_t>(v);
      }
      seen_ |= key_;
      return true;
    default: return scalar("an integer");
  }
}

bool Decoder::string(std::string& s) {
  if (skipping_scalar()) return true;
  if (in_ == In::device && key_ != kIndex) {
    if (s.size() > limits_.max_string_bytes)
      return fail(where() + ": longer than " + std::to_string(limits_.max_string_bytes) + " bytes");
    (key_ == kName ? device_.name : key_ == kPort ? device_.port : device_.node) = std::move(s);
    seen_ |= key_;
    return true;
  }
  if (in_ == In::frame && key_ == kKind) {
    const auto kind = frame_kind_from_name(s);
    if (!kind) return fail(where() + ": expected motion, dropped, added or removed, got " + quote(s));
    frame_.kind = *kind;
    seen_ |= key_;
    return true;
  }
  return scalar("a string");
}

bool Decoder::key(std::string& k) {
  if (skip_depth_ > 0) return true;
  unsigned bit = 0;
  switch (in_) {
    case In::top:
      bit = k == "timestamp" ? kTopTimestamp : k == "devices" ? kTopDevices : k == "frames" ? kTopFrames : 0;
      break;
    case In::timestamp: bit = k == "sec" ? kSec : k == "nsec" ? kNsec : 0; break;
    case In::device:
      bit = k == "index" ? kIndex : k == "name" ? kName : k == "port" ? kPort : k == "node" ? kNode : 0;
      break;
    case In::frame:
      bit = k == "t_us" ? kTUs : k == "device" ? kDevice : k == "kind" ? kKind : k == "dx" ? kDx : k == "dy" ? kDy : 0;
      break;
    default: break;
  }
  if (bit == 0) skip_next_ = true;  // readers ignore unknown keys
  else key_ = bit;
  return true;
}

bool Decoder::start_object(std::size_t) {
  if (skipping_container()) return true;
  switch (in_) {
    case In::start: in_ = In::top; return true;
    case In::top:
      if (key_ != kTopTimestamp) return fail(expected("an array", "an object"));
      in_ = In::timestamp;
      seen_ = 0;
      return true;
    case In::devices:
      if (out_.devices.size() >= limits_.max_devices)
        return fail("devices: more than " + std::to_string(limits_.max_devices));
      in_ = In::device;
      seen_ = 0;
      device_ = DeviceInfo{};
      return true;
    case In::frames:
      if (out_.frames.size() >= limits_.max_frames)
        return fail("frames: more than " + std::to_string(limits_.max_frames));
      in_ = In::frame;
      seen_ = 0;
      frame_ = Frame{};
      return true;
    case In::done: return fail("trailing data after the message");
    default: return scalar("an object");
  }
}

bool Decoder::start_array(std::size_t) {
  if (skipping_container()) return true;
  if (in_ == In::top && key_ == kTopDevices) {
    in_ = In::devices;
    return true;
  }
  if (in_ == In::top && key_ == kTopFrames) {
    in_ = In::frames;
    return true;
  }
  return scalar("an array");
}

std::string Decoder::missing(unsigned seen, const char* const* names, std::size_t count) {
  std::string message;
  for (std::size_t i = 0; i < count; ++i)
    if (!(seen & (1u << i))) message += std::string(message.empty() ? "missing" : "") + " \"" + names[i] + "\"";
  return message;
}

bool Decoder::end_object() {
  if (skip_depth_ > 0) {
    --skip_depth_;
    return true;
  }
  switch (in_) {
    case In::top: {
      static const char* const kNames[] = {"timestamp", "devices", "frames"};
      if (auto m = missing(top_seen_, kNames, 3); !m.empty()) return fail(m);
      in_ = In::done;
      return true;
    }
    case In::timestamp: {
      static const char* const kNames[] = {"sec", "nsec"};
      if (auto m = missing(seen_, kNames, 2); !m.empty()) return fail("timestamp: " + m);
      if (sec_ > (std::numeric_limits<std::uint64_t>::max() - nsec_) / kNsPerS)
        return fail("timestamp: beyond 2^64 ns");
      out_.t_ns = sec_ * kNsPerS + nsec_;
      top_seen_ |= kTopTimestamp;
      in_ = In::top;
      return true;
    }
    case In::device: {
      static const char* const kNames[] = {"index", "name", "port", "node"};
      if (auto m = missing(seen_, kNames, 4); !m.empty())
        return fail("devices[" + std::to_string(out_.devices.size()) + "]: " + m);
      if (device_index_ != static_cast<std::int64_t>(out_.devices.size())) {
        key_ = kIndex;
        return fail(where() + ": expected " + std::to_string(out_.devices.size()) +
                    " (its position in the list), got " + std::to_string(device_index_));
      }
      device_.phys = device_.port;
      out_.devices.push_back(std::move(device_));
      in_ = In::devices;
      return true;
    }
    case In::frame: {
      static const char* const kNames[] = {"t_us", "device", "kind", "dx", "dy"};
      if (auto m = missing(seen_, kNames, 5); !m.empty())
        return fail("frames[" + std::to_string(out_.frames.size()) + "]: " + m);
      out_.frames.push_back(frame_);
      in_ = In::frames;
      return true;
    }
    default: return fail("unbalanced object");  // the parser does not let this happen
  }
}

bool Decoder::end_array() {
  if (skip_depth_ > 0) {
    --skip_depth_;
    return true;
  }
  if (in_ == In::devices) {
    top_seen_ |= kTopDevices;
  } else if (in_ == In::frames) {
    top_seen_ |= kTopFrames;
  } else {
    return fail("unbalanced array");  // the parser does not let this happen
  }
  in_ = In::top;
  return true;
}

Result<RawFrames> Decoder::finish(bool parsed) {
  const auto bad = [](std::string m) { return Error{Errc::parse_error, "RawFrames: " + std::move(m)}; };
  if (!parsed || !error_.empty()) return bad(error_.empty() ? std::string("not valid JSON") : error_);
  // "frames" may come before "devices": the indices are checked at the end.
  for (std::size_t i = 0; i < out_.frames.size(); ++i)
    if (out_.frames[i].device >= out_.devices.size())
      return bad("frames[" + std::to_string(i) + "].device: " + std::to_string(out_.frames[i].device) +
                 " is not an index of devices (" + std::to_string(out_.devices.size()) + " listed)");
  return std::move(out_);
}

}  // namespace

Result<RawFrames> decode_raw_frames(std::string_view text, const RawFramesLimits& limits) {
  if (text.size() > limits.max_bytes)
    return Error{Errc::invalid_argument, "RawFrames: message of " + std::to_string(text.size()) +
                                             " bytes exceeds the limit of " +
                                             std::to_string(limits.max_bytes) + " bytes"};
  Decoder decoder(limits, text.size());
  const bool parsed = json::sax_parse(text.begin(), text.end(), &decoder);
  return decoder.finish(parsed);
}

}  // namespace odomice::foxglove
