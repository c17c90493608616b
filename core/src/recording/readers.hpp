// SPDX-License-Identifier: MIT
// readers.hpp — the format-specific openers behind odomice::open_recording().
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "odomice/error.hpp"
#include "odomice/source.hpp"

namespace odomice::recording {

// libinput-record YAML v1 (see libinput_reader.cpp).
Result<std::unique_ptr<Source>> open_libinput_recording(const std::string& path);

// evemu: `events_path` holds the E: lines; `desc_path` the N:/I: header
// (the same file for a single .evemu file).
Result<std::unique_ptr<Source>> open_evemu_recording(const std::string& desc_path,
                                                     const std::string& events_path);

// udev MOUSE_DPI ("800@125", "400 *800 1600@1000") → the default DPI,
// following libinput's parse_mouse_dpi_property(): the starred entry, else
// the last one. nullopt when malformed.
std::optional<int> parse_mouse_dpi(std::string_view value);

// "FILE:LINE: what"
std::string at_line(const std::string& path, std::uint64_t line, std::string_view what);

// A parse_error naming FILE:LINE.
inline Error parse_error(const std::string& path, std::uint64_t line, std::string_view what) {
  return Error{Errc::parse_error, at_line(path, line, what)};
}

std::string base_name(const std::string& path);

}  // namespace odomice::recording
