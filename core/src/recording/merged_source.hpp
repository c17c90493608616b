// SPDX-License-Identifier: MIT
// merged_source.hpp — a finite Source over one cursor per device, merged by time.
//
// Each device of a recording is read by its own FrameCursor (its own file
// handle and buffer), whose frames are non-decreasing in time. The source
// emits the earliest head of all cursors (a k-way merge; ties go to the
// lower device index), so memory is one buffer per device and the stream is
// in time order across devices.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "odomice/source.hpp"

namespace odomice::recording {

class FrameCursor {
 public:
  virtual ~FrameCursor() = default;
  // The next frame of this device: true (out filled), false at its end, or an error.
  virtual Result<bool> next(Frame& out) = 0;
};

class MergedSource final : public Source {
 public:
  MergedSource(std::vector<DeviceInfo> devices, std::vector<std::unique_ptr<FrameCursor>> cursors,
               std::string description);

  std::vector<DeviceInfo> devices() const override { return devices_; }
  Result<std::size_t> read(std::span<Frame> out) override;
  bool at_end() const override { return at_end_; }
  std::string description() const override { return description_; }

 private:
  bool advance(std::size_t i);  // refills heads_[i]; false on error

  std::vector<DeviceInfo> devices_;
  std::vector<std::unique_ptr<FrameCursor>> cursors_;
  std::vector<std::optional<Frame>> heads_;
  std::string description_;
  bool primed_ = false;
  bool at_end_ = false;
  std::optional<Error> error_;
};

}  // namespace odomice::recording
