// SPDX-License-Identifier: MIT
// UMBmark: per-run end errors, centres of gravity, E_max,syst; kept in the
// calibration JSON under "umbmark".
#include "odomice/umbmark.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "odomice/tracking_run.hpp"

namespace odomice {
namespace {

using nlohmann::json;

bool finite(const Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

json vec_json(const Vec2& v) { return json::array({v.x, v.y}); }

// Field readers for umbmark_of(); errors carry the JSON path.
struct FieldError {
  std::string path, expected;
};

Vec2 vec_of(const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end()) throw FieldError{path + key, "is missing"};
  if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number())
    throw FieldError{path + key, "must be an array of 2 numbers"};
  const Vec2 v{(*it)[0].get<double>(), (*it)[1].get<double>()};
  if (!finite(v)) throw FieldError{path + key, "must be finite"};
  return v;
}

}  // namespace

const char* to_string(UmbmarkDirection direction) noexcept {
  return direction == UmbmarkDirection::cw ? "cw" : "ccw";
}

Result<UmbmarkResult> evaluate_umbmark(const std::vector<UmbmarkRun>& runs, double side_m) {
  UmbmarkResult r;
  r.runs = runs;
  r.side_m = side_m;
  std::size_t n_cw = 0, n_ccw = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const UmbmarkRun& run = runs[i];
    if (!finite(run.estimated_end_m) || !finite(run.measured_end_m))
      return Error{Errc::invalid_argument, "umbmark: run " + std::to_string(i + 1) + " (" +
                                               to_string(run.direction) + ") has a non-finite end position"};
    const Vec2 e{run.estimated_end_m.x - run.measured_end_m.x, run.estimated_end_m.y - run.measured_end_m.y};
    r.error_m.push_back(e);
    Vec2& cg = run.direction == UmbmarkDirection::cw ? r.cg_cw_m : r.cg_ccw_m;
    cg.x += e.x;
    cg.y += e.y;
    ++(run.direction == UmbmarkDirection::cw ? n_cw : n_ccw);
  }
  if (n_cw == 0 || n_ccw == 0)
    return Error{Errc::invalid_argument, std::string("umbmark: needs at least one clockwise and one counter-clockwise run (got ") +
                                             std::to_string(n_cw) + " cw, " + std::to_string(n_ccw) + " ccw)"};
  r.cg_cw_m = {r.cg_cw_m.x / double(n_cw), r.cg_cw_m.y / double(n_cw)};
  r.cg_ccw_m = {r.cg_ccw_m.x / double(n_ccw), r.cg_ccw_m.y / double(n_ccw)};
  r.r_cg_cw_m = std::hypot(r.cg_cw_m.x, r.cg_cw_m.y);
  r.r_cg_ccw_m = std::hypot(r.cg_ccw_m.x, r.cg_ccw_m.y);
  r.e_max_syst_m = std::max(r.r_cg_cw_m, r.r_cg_ccw_m);
  return r;
}

struct UmbmarkRunTracker::Impl {
  Tracker tracker;
};

UmbmarkRunTracker::UmbmarkRunTracker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UmbmarkRunTracker::UmbmarkRunTracker(UmbmarkRunTracker&&) noexcept = default;
UmbmarkRunTracker& UmbmarkRunTracker::operator=(UmbmarkRunTracker&&) noexcept = default;
UmbmarkRunTracker::~UmbmarkRunTracker() = default;

Result<UmbmarkRunTracker> UmbmarkRunTracker::create(const Calibration& calibration,
                                                    const std::vector<DeviceInfo>& devices) {
  auto tracker = Tracker::create(calibration, devices);
  if (!tracker) return std::move(tracker).error();
  return UmbmarkRunTracker(std::make_unique<Impl>(Impl{std::move(*tracker)}));
}

void UmbmarkRunTracker::push(const Frame& frame) { impl_->tracker.push(frame); }

Pose2 UmbmarkRunTracker::pose() const noexcept { return impl_->tracker.pose(); }

Pose2 UmbmarkRunTracker::finish() {
  impl_->tracker.finish();
  return impl_->tracker.pose();
}

Result<Pose2> track_end_pose(Source& source, const Calibration& calibration) {
  auto tracker = Tracker::create(calibration, source.devices());
  if (!tracker) return std::move(tracker).error();
  TrackingRun run(source, *tracker);  // as fast as possible, to the end
  if (Status st = run.run([](std::chrono::microseconds) { return true; }); !st) return std::move(st).error();
  return tracker->pose();
}

Calibration with_umbmark(const Calibration& calibration, const UmbmarkResult& r) {
  json doc = calibration.preserved_json.empty() ? json::object()
                                                : json::parse(calibration.preserved_json, nullptr, false);
  if (!doc.is_object()) doc = json::object();
  json runs = json::array();
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const Vec2 e = i < r.error_m.size() ? r.error_m[i] : Vec2{};
    runs.push_back({{"direction", to_string(r.runs[i].direction)},
                    {"estimated_end_m", vec_json(r.runs[i].estimated_end_m)},
                    {"measured_end_m", vec_json(r.runs[i].measured_end_m)},
                    {"error_m", vec_json(e)}});
  }
  doc["umbmark"] = {{"runs", runs},
                    {"cg_cw_m", vec_json(r.cg_cw_m)},
                    {"cg_ccw_m", vec_json(r.cg_ccw_m)},
                    {"r_cg_cw_m", r.r_cg_cw_m},
                    {"r_cg_ccw_m", r.r_cg_ccw_m},
                    {"e_max_syst_m", r.e_max_syst_m},
                    {"side_m", r.side_m},
                    {"checked", r.checked}};
  Calibration out = calibration;
  out.preserved_json = doc.dump();
  return out;
}

Result<std::optional<UmbmarkResult>> umbmark_of(const Calibration& calibration) {
  if (calibration.preserved_json.empty()) return std::optional<UmbmarkResult>{};
  const json doc = json::parse(calibration.preserved_json, nullptr, false);
  if (!doc.is_object() || !doc.contains("umbmark")) return std::optional<UmbmarkResult>{};
  const json& u = doc["umbmark"];
  try {
    if (!u.is_object()) throw FieldError{"umbmark", "must be an object"};
    auto runs_it = u.find("runs");
    if (runs_it == u.end() || !runs_it->is_array()) throw FieldError{"umbmark.runs", "must be an array"};
    std::vector<UmbmarkRun> runs;
    for (std::size_t i = 0; i < runs_it->size(); ++i) {
      const json& jr = (*runs_it)[i];
      const std::string path = "umbmark.runs[" + std::to_string(i) + "].";
      if (!jr.is_object()) throw FieldError{path.substr(0, path.size() - 1), "must be an object"};
      auto d = jr.find("direction");
      if (d == jr.end() || !d->is_string() || (*d != "cw" && *d != "ccw"))
        throw FieldError{path + "direction", "must be \"cw\" or \"ccw\""};
      runs.push_back(UmbmarkRun{*d == "cw" ? UmbmarkDirection::cw : UmbmarkDirection::ccw,
                                vec_of(jr, path, "estimated_end_m"), vec_of(jr, path, "measured_end_m")});
    }
    double side = 0.0;
    if (auto s = u.find("side_m"); s != u.end() && s->is_number()) side = s->get<double>();
    auto r = evaluate_umbmark(runs, side);
    if (!r) throw FieldError{"umbmark.runs", "must hold finite cw and ccw runs"};
    if (auto c = u.find("checked"); c != u.end() && c->is_string()) r->checked = c->get<std::string>();
    return std::optional<UmbmarkResult>(std::move(*r));
  } catch (const FieldError& e) {
    return Error{Errc::parse_error, "calibration: field " + e.path + " " + e.expected};
  }
}

}  // namespace odomice
