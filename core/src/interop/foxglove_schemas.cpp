// SPDX-License-Identifier: MIT
// The JSON Schema texts of odomice's channels (odomice/foxglove_json.hpp).
#include "odomice/foxglove_json.hpp"

namespace odomice::foxglove {
namespace {

// The schema texts of docs/remote-protocol.md, verbatim (tst_mcap_writer and
// tst_remote_messages check that they still are), so a file and the live stream look the same.
constexpr std::string_view kPoseInFrameSchema =
    R"json({"title":"foxglove.PoseInFrame","description":"The robot's pose in the world frame, one per estimator step","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"frame_id":{"type":"string"},"pose":{"type":"object","properties":{"position":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]},"orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}},"required":["x","y","z","w"]}},"required":["position","orientation"]}},"required":["timestamp","frame_id","pose"]})json";

constexpr std::string_view kMousePoseSchema =
    R"json({"title":"foxglove.PoseInFrame","description":"A mouse sensor's pose in the world frame (its position, heading along its nose), one per estimator step","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"frame_id":{"type":"string"},"pose":{"type":"object","properties":{"position":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]},"orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}},"required":["x","y","z","w"]}},"required":["position","orientation"]}},"required":["timestamp","frame_id","pose"]})json";

constexpr std::string_view kFrameTransformSchema =
    R"json({"title":"foxglove.FrameTransform","description":"world -> robot, one per estimator step","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},"translation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]},"rotation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}},"required":["x","y","z","w"]}},"required":["timestamp","parent_frame_id","child_frame_id","translation","rotation"]})json";

constexpr std::string_view kMouseHealthSchema =
    R"json({"title":"odomice.MouseHealth","description":"Per-mouse health of the latest estimator step, at most 10 Hz","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"mice":{"type":"array","items":{"type":"object","properties":{"index":{"type":"integer","description":"calibrated mouse index"},"name":{"type":"string"},"port":{"type":"string"},"status":{"type":"string","enum":["ok","outlier","silent","dropped","removed","saturated","noisy"]},"residual_m":{"type":"number","description":"|d_i - (V + Omega J m_i)| of the step, metres"},"outlier":{"type":"boolean"},"dropped_count":{"type":"integer","description":"dropped-event markers seen so far"},"reason":{"type":"string","description":"what the status means, one sentence"},"sensor_speed_mps":{"type":"number","description":"speed of its sensor over the floor implied by the step's motion, m/s"},"max_speed_mps":{"type":"number","description":"the speed up to which its sensor tracks, m/s"}},"required":["index","name","port","status","residual_m","outlier","dropped_count"]}},"coasted":{"type":"boolean","description":"no mouse was trusted: the pose continues the last motion, a guess"},"corrected":{"type":"boolean","description":"a step since the previous message refitted the past: the pose moved by a correction"}},"required":["timestamp","mice"]})json";

constexpr std::string_view kRawFramesSchema =
    R"json({"title":"odomice.RawFrames","description":"A batch of raw mouse frames (REL_X/REL_Y sums between SYN_REPORTs) with the source's device list","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"devices":{"type":"array","items":{"type":"object","properties":{"index":{"type":"integer","description":"Frame.device refers to it"},"name":{"type":"string"},"port":{"type":"string"},"node":{"type":"string"}},"required":["index","name","port","node"]}},"frames":{"type":"array","items":{"type":"object","properties":{"t_us":{"type":"integer","description":"kernel timestamp, microseconds (CLOCK_MONOTONIC)"},"device":{"type":"integer"},"kind":{"type":"string","enum":["motion","dropped","added","removed"]},"dx":{"type":"integer"},"dy":{"type":"integer"}},"required":["t_us","device","kind","dx","dy"]}}},"required":["timestamp","devices","frames"]})json";

constexpr std::string_view kServerStatsSchema =
    R"json({"title":"odomice.ServerStats","description":"Per-client queue state of the server, 1 Hz","type":"object","properties":{"timestamp":{"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]},"clients":{"type":"array","items":{"type":"object","properties":{"id":{"type":"integer"},"queued":{"type":"integer","description":"messages waiting in its queue"},"dropped_messages":{"type":"integer","description":"messages dropped (queue full, oldest first) since it connected"}},"required":["id","queued","dropped_messages"]}}},"required":["timestamp","clients"]})json";

}  // namespace

std::string_view pose_in_frame_schema() { return kPoseInFrameSchema; }
std::string_view mouse_pose_schema() { return kMousePoseSchema; }
std::string_view frame_transform_schema() { return kFrameTransformSchema; }
std::string_view mouse_health_schema() { return kMouseHealthSchema; }
std::string_view raw_frames_schema() { return kRawFramesSchema; }
std::string_view server_stats_schema() { return kServerStatsSchema; }

}  // namespace odomice::foxglove
