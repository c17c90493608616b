// SPDX-License-Identifier: MIT
// odomice/log.hpp — the core's only way to say something.
//
// The core never writes to stdout/stderr. Warnings that do not stop an
// operation (a recording cut off mid-frame, a clock that could not be set)
// go through one process-wide handler that the application installs. With
// no handler installed, messages are dropped. The handler may be called
// from any thread; it must be thread-safe.
#pragma once

#include <functional>
#include <string_view>

namespace odomice {

enum class LogLevel { debug, info, warning, error };

const char* to_string(LogLevel level) noexcept;

using LogHandler = std::function<void(LogLevel, std::string_view message)>;

// Installs the handler (replacing any previous one); pass {} to remove it.
void set_log_handler(LogHandler handler);

void log(LogLevel level, std::string_view message);
inline void log_warning(std::string_view message) { log(LogLevel::warning, message); }
inline void log_info(std::string_view message) { log(LogLevel::info, message); }

}  // namespace odomice
