// SPDX-License-Identifier: MIT
#include "merged_source.hpp"

namespace odomice::recording {

MergedSource::MergedSource(std::vector<DeviceInfo> devices, std::vector<std::unique_ptr<FrameCursor>> cursors,
                           std::string description)
    : devices_(std::move(devices)),
      cursors_(std::move(cursors)),
      heads_(cursors_.size()),
      description_(std::move(description)) {}

bool MergedSource::advance(std::size_t i) {
  Frame f;
  Result<bool> r = cursors_[i]->next(f);
  if (!r) {
    error_ = r.error();
    heads_[i].reset();
    return false;
  }
  if (*r)
    heads_[i] = f;
  else
    heads_[i].reset();
  return true;
}

Result<std::size_t> MergedSource::read(std::span<Frame> out) {
  if (error_) return *error_;
  if (!primed_) {
    primed_ = true;
    for (std::size_t i = 0; i < cursors_.size(); ++i)
      if (!advance(i)) return *error_;
  }
  std::size_t n = 0;
  while (n < out.size()) {
    // Linear scan: k is small (≤ kRecordingMaxDevices, typically 3–4),
    // cheaper than a heap at these sizes.
    std::size_t best = heads_.size();
    for (std::size_t i = 0; i < heads_.size(); ++i) {
      if (heads_[i] && (best == heads_.size() || heads_[i]->t_us < heads_[best]->t_us)) best = i;
    }
    if (best == heads_.size()) {
      at_end_ = true;
      break;
    }
    out[n++] = *heads_[best];
    if (!advance(best)) break;  // the frames already copied are delivered first
  }
  if (n == 0 && error_) return *error_;
  return n;
}

}  // namespace odomice::recording
