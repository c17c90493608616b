// SPDX-License-Identifier: MIT
// The RawFrames decoder's harness (contract in fuzz_harness.hpp): the bytes
// are one /odomice/frames message as odomice-gui receives it. The same bytes
// also go through the message-data and advertise readers (no contract beyond
// not crashing and staying within the input).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_harness.hpp"
#include "odomice/foxglove_decode.hpp"
#include "odomice/foxglove_json.hpp"

namespace odomice::fuzz {
namespace {

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz harness (RawFrames): contract broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void check_error(const Error& e) {
  if (e.message.empty()) broken("empty error message");
  if (e.message.size() > 200) broken("error message over 200 characters: " + e.message.substr(0, 80));
  for (char c : e.message) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) broken("error message with a control or non-ASCII byte: " + e.message);
  }
}

bool same(const foxglove::RawFrames& a, const foxglove::RawFrames& b) {
  if (a.t_ns != b.t_ns || a.frames != b.frames || a.devices.size() != b.devices.size()) return false;
  for (std::size_t i = 0; i < a.devices.size(); ++i)
    if (a.devices[i].name != b.devices[i].name || a.devices[i].port != b.devices[i].port ||
        a.devices[i].node != b.devices[i].node)
      return false;
  return true;
}

std::string encode(const foxglove::RawFrames& m) {
  std::string out;
  foxglove::append_raw_frames(out, m.t_ns, m.devices, m.frames);
  return out;
}

}  // namespace

Outcome run_raw_frames(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto m = foxglove::decode_message_data(bytes); m && m->payload.size() + 13 != size)
    broken("message data payload of the wrong size");
  (void)foxglove::advertised_channel_id(bytes, foxglove::kFramesTopic);

  Outcome out;
  const foxglove::RawFramesLimits limits;
  const auto decoded = foxglove::decode_raw_frames(bytes, limits);
  if (!decoded) {
    check_error(decoded.error());
    out.error = decoded.error().message;
    return out;
  }
  if (decoded->devices.size() > limits.max_devices) broken("more devices than the limit");
  if (decoded->frames.size() > limits.max_frames) broken("more frames than the limit");
  for (const Frame& f : decoded->frames)
    if (f.device >= decoded->devices.size()) broken("a frame names a device that is not listed");
  const std::string text = encode(*decoded);
  const auto again = foxglove::decode_raw_frames(text, limits);
  if (!again) broken("its own encoding does not decode: " + again.error().message);
  if (!same(*again, *decoded)) broken("encode -> decode changed the message");
  if (encode(*again) != text) broken("encode -> decode -> encode changed the bytes");
  out.accepted = true;
  out.frames = decoded->frames.size();
  return out;
}

}  // namespace odomice::fuzz
