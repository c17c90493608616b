// SPDX-License-Identifier: MIT
#include "recording_summary.hpp"

namespace odomice::cli {

Result<std::vector<DeviceSummary>> summarize(Source& source) {
  std::vector<DeviceSummary> out;
  for (const auto& info : source.devices()) out.push_back(DeviceSummary{info});
  const Status st = for_each_frame(source, [&](const Frame& f) {
    if (f.device >= out.size()) {  // a live source may add devices
      const auto devices = source.devices();
      for (std::size_t d = out.size(); d < devices.size(); ++d) out.push_back(DeviceSummary{devices[d]});
      if (f.device >= out.size()) return;
    }
    DeviceSummary& s = out[f.device];
    if (f.kind == FrameKind::dropped) ++s.dropped;
    if (f.kind != FrameKind::motion) return;
    if (s.frames == 0) s.first_t_us = f.t_us;
    s.last_t_us = f.t_us;
    ++s.frames;
    s.sum_rel_x += f.dx;
    s.sum_rel_y += f.dy;
  });
  if (!st) return std::move(st).error();
  return out;
}

}  // namespace odomice::cli
