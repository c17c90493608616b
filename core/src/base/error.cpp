// SPDX-License-Identifier: MIT
#include "odomice/error.hpp"

namespace odomice {

const char* to_string(Errc code) noexcept {
  switch (code) {
    case Errc::invalid_argument: return "invalid_argument";
    case Errc::parse_error: return "parse_error";
    case Errc::io_error: return "io_error";
    case Errc::not_found: return "not_found";
    case Errc::permission_denied: return "permission_denied";
    case Errc::busy: return "busy";
    case Errc::unsupported: return "unsupported";
    case Errc::device_mismatch: return "device_mismatch";
    case Errc::no_device: return "no_device";
    case Errc::internal: return "internal";
  }
  return "unknown";
}

bool is_bad_input(Errc code) noexcept {
  switch (code) {
    case Errc::invalid_argument:
    case Errc::parse_error:
    case Errc::not_found:
    case Errc::unsupported:
    case Errc::device_mismatch:
      return true;
    default:
      return false;
  }
}

}  // namespace odomice
