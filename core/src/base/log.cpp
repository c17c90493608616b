// SPDX-License-Identifier: MIT
#include "odomice/log.hpp"

#include <memory>
#include <mutex>

namespace odomice {
namespace {

std::mutex& handler_mutex() {
  static std::mutex m;
  return m;
}

// Held by shared_ptr so a message being logged on one thread survives a
// concurrent set_log_handler() on another.
std::shared_ptr<const LogHandler>& handler_slot() {
  static std::shared_ptr<const LogHandler> slot;
  return slot;
}

}  // namespace

const char* to_string(LogLevel level) noexcept {
  switch (level) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warning: return "warning";
    case LogLevel::error: return "error";
  }
  return "unknown";
}

void set_log_handler(LogHandler handler) {
  auto next = handler ? std::make_shared<const LogHandler>(std::move(handler)) : nullptr;
  std::lock_guard lock(handler_mutex());
  handler_slot() = std::move(next);
}

void log(LogLevel level, std::string_view message) {
  std::shared_ptr<const LogHandler> handler;
  {
    std::lock_guard lock(handler_mutex());
    handler = handler_slot();
  }
  if (handler) (*handler)(level, message);
}

}  // namespace odomice
