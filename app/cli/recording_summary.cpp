#include "recording_summary.hpp"

namespace odomice::cli {

Result<std::vector<DeviceSummary>> summarize(Source& source) {
  std::vector<DeviceSummary> out;
  for (const auto& info : source.devices()) out.push_back(DeviceSummary{info});
  std::vector<Frame> frames(8192);
  for (;;) {
    auto n = source.read(frames);
    if (!n) return std::move(n).error();
    if (*n == 0) break;
    for (std::size_t i = 0; i < *n; ++i) {
      const Frame& f = frames[i];
      if (f.device >= out.size()) {  // a live source may add devices
        const auto devices = source.devices();
        for (std::size_t d = out.size(); d < devices.size(); ++d) out.push_back(DeviceSummary{devices[d]});
        if (f.device >= out.size()) continue;
      }
      DeviceSummary& s = out[f.device];
      if (f.kind == FrameKind::dropped) ++s.dropped;
      if (f.kind != FrameKind::motion) continue;
      if (s.frames == 0) s.first_t_us = f.t_us;
      s.last_t_us = f.t_us;
      ++s.frames;
      s.sum_rel_x += f.dx;
      s.sum_rel_y += f.dy;
    }
  }
  return out;
}

}  // namespace odomice::cli
