// SPDX-License-Identifier: MIT
// odomice/error.hpp — the one error type of the core library.
//
// The core never prints and never throws across its public API: every
// operation that can fail returns Result<T>, holding either the value or an
// Error (a code from the enum below plus a one-line, user-facing message that
// already names the file / line / field concerned). Applications decide how
// to show it; the CLI maps codes to exit status via is_bad_input().
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace odomice {

enum class Errc {
  invalid_argument,   // a caller passed a value outside the contract
  parse_error,        // malformed input file (recording, calibration, CSV)
  io_error,           // open/read/write/rename failed
  not_found,          // file, device or key does not exist
  permission_denied,  // device or file not accessible to this user
  busy,               // device grabbed by another process (EBUSY)
  unsupported,        // valid input we cannot handle (e.g. a new version)
  device_mismatch,    // recording devices do not match the calibration
  no_device,          // device vanished (unplugged)
  internal,           // a bug: should never happen
};

// Stable lower-case name of the code, e.g. "parse_error".
const char* to_string(Errc code) noexcept;

// True for codes caused by bad user input (exit status 2 in the CLI).
bool is_bad_input(Errc code) noexcept;

struct Error {
  Errc code = Errc::internal;
  std::string message;
};

// A value or an Error. Minimal on purpose (std::expected is C++23).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}                 // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}             // NOLINT
  Result(Errc code, std::string message) : v_(Error{code, std::move(message)}) {}

  bool ok() const noexcept { return v_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const& { return std::get<1>(v_); }
  Error&& error() && { return std::get<1>(std::move(v_)); }

 private:
  std::variant<T, Error> v_;
};

// Result of an operation that produces no value.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : err_(std::move(error)), failed_(true) {}  // NOLINT
  Result(Errc code, std::string message) : err_{code, std::move(message)}, failed_(true) {}

  bool ok() const noexcept { return !failed_; }
  explicit operator bool() const noexcept { return ok(); }
  const Error& error() const& { return err_; }
  Error&& error() && { return std::move(err_); }

 private:
  Error err_;
  bool failed_ = false;
};

using Status = Result<void>;

}  // namespace odomice
