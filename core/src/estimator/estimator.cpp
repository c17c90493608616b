// SPDX-License-Identifier: MIT
// Estimator: frames → aligned per-step displacements → fit → pose
// (docs/design.md#estimation).
#include "odomice/estimator.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>

#include "count_spreader.hpp"
#include "report_period.hpp"
#include "step_fit.hpp"

namespace odomice {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

struct Marker {
  double t_us;
  int mouse;
  FrameKind kind;
};

struct MouseState {
  bool mapped = false;           // some device is this mouse
  Vec2 per_count_x, per_count_y; // robot-frame metres per REL_X / REL_Y count
  double c_mean = 1.0;           // counts per metre, mean of both axes
  double c_min = 1.0;            // counts per metre, the coarser axis
  double m_per_count_x = 0.0, m_per_count_y = 0.0;  // 1 / c along REL_X, REL_Y

  est::CountSpreader counts;
  est::ReportPeriod period;
  std::int64_t t_prev_us = -1;   // last motion frame
  double rate_x = 0.0, rate_y = 0.0;  // its counts per µs
  double report_speed_mps = 0.0;      // sensor speed of its latest report

  bool removed = false;
  bool removed_in_step = false;
  double drop_begin_us = kNever, drop_end_us = kNever;  // counts incomplete here
  double last_drop_us = kNever;

  bool silent = false;
  double last_moved_us = kNever;  // end of the last step with counts
  Vec2 expected_m;                // what the fit says it should have counted since
  double expected_slack_m = 0.0;  // how much of that the others' timing leaves unsure

  double max_speed_mps = kDefaultMaxSensorSpeedMps;
  bool saturated = false;
  // Left out for sending nothing (silent, or lost track past its limit):
  // the step it comes back in holds only the part after its return.
  bool lost = false;
  double return_until_us = kNever;  // stamp of its first report after being lost
  bool return_seen = false;         // that report arrived

  // Persistent noise: its deleted residuals (against the fit of the trusted
  // others) over the last noise_steps moving steps, a ring of lengths for a
  // median (robust to the one spike of a lift-off step), and exponentially
  // weighted means of the vector and its square for the bias test.
  std::vector<double> deleted_ring_m;
  std::size_t deleted_count = 0, deleted_next = 0;
  double deleted_median_m = 0.0;  // of the ring, when half full; else 0
  Vec2 deleted_mean_m;
  double deleted_mean2_m2 = 0.0;
  bool noisy = false;
};

}  // namespace

struct Estimator::Impl {
  std::vector<MouseModel> mice;
  std::vector<int> device_to_mouse;
  EstimatorOptions options;
  double period_us;
  bool spread;  // twist: time alignment; paper: stamp binning

  std::vector<MouseState> ms;
  est::StepFitter fitter;
  std::vector<Marker> markers;
  std::size_t marker_head = 0;

  bool started = false;
  double origin_us = 0.0;
  std::int64_t next_step = 0;       // index of the next step to close
  double closed_until_us = kNever;  // end of the last closed step
  std::int64_t now_us = 0;          // stream time (latest frame)
  double latency_us = 0.0;          // how long after its end a step is closed

  Pose2 pose;
  Step step;
  // The last kHistorySteps closed steps (twist method), to correct the past
  // when a mouse is found lifted: the steps since its last report were
  // fitted with its missing counts in them.
  struct PastStep {
    double s1_us = kNever;
    Pose2 pose_before;
    StepTwist twist;
    std::vector<Vec2> d;
    std::vector<double> timing_m;
    std::vector<std::uint8_t> fit_set;  // eligible and not an outlier
  };
  static constexpr std::size_t kHistorySteps = 4;
  std::array<PastStep, kHistorySteps> past;
  std::size_t past_next = 0;
  std::vector<std::uint8_t> newly_lifted, refit_set;
  bool corrected = false;
  std::vector<Vec2> d;
  std::vector<std::uint8_t> eligible, in_drop;
  std::vector<double> timing_m;  // per mouse: displacement of uncertain timing in the step
  // Scratch of the lift-off and saturation tests.
  std::vector<std::uint8_t> others_eligible, lift_summed, scratch_outlier;
  std::vector<std::uint8_t> returning_mask;  // back from silence in this step
  std::vector<std::uint8_t> measured;  // complete counts (the window's input), trusted or not
  std::vector<Vec2> residual_vec_m;
  std::vector<double> noise_scratch;
  std::vector<Vec2> loo_pos, loo_d;   // leave-one-out fits of the noise test
  std::vector<double> loo_w;
  std::size_t noise_steps = 100;
  // The twists of the last two steps with >= 2 trusted mice: the last one
  // may hold only part of the motion (the mice lost track inside it), so
  // coasting continues the one before.
  StepTwist last_fitted_twist, before_fitted_twist;
  double last_fitted_us = kNever;
  std::size_t mapped_count = 0;
  // provisional_pose(): quantisation weights as the step fit's, and scratch.
  std::vector<double> quant_weight;
  std::vector<Vec2> prov_pos, prov_d;
  std::vector<double> prov_w;

  // Outlier window: the last window_steps steps' displacements per mouse
  // (ring, n mice per slot) and their running sums.
  std::size_t window_steps = 1, window_fill = 0, window_next = 0;
  std::vector<Vec2> ring_d;
  std::vector<double> ring_path, ring_timing;
  std::vector<std::uint8_t> ring_ok;
  std::vector<Vec2> sum_d;
  std::vector<double> sum_path, edge_timing;
  std::vector<std::uint32_t> not_ok;  // steps in the window where the mouse was no measurement
  std::vector<std::uint8_t> window_ok;

  Impl(std::vector<MouseModel> m, std::vector<int> dtm, const EstimatorOptions& o)
      : mice(std::move(m)),
        device_to_mouse(std::move(dtm)),
        options(o),
        period_us(std::clamp(o.period_s, kMinPeriodS, kMaxPeriodS) * 1e6),
        spread(o.method == Method::twist),
        ms(mice.size()),
        fitter(make_fitter(mice, o)) {
    options.period_s = period_us * 1e-6;
    const std::size_t n = mice.size();
    for (int idx : device_to_mouse)
      if (idx >= 0 && static_cast<std::size_t>(idx) < n) ms[idx].mapped = true;
    for (std::size_t i = 0; i < n; ++i) {
      mapped_count += ms[i].mapped ? 1 : 0;
      ms[i].max_speed_mps = options.max_sensor_speed_mps > 0.0 ? options.max_sensor_speed_mps
                                                               : mice[i].max_speed_mps;
    }
    for (std::size_t i = 0; i < n; ++i) {
      ms[i].per_count_x = mice[i].displacement_m(1.0, 0.0);
      ms[i].per_count_y = mice[i].displacement_m(0.0, 1.0);
      ms[i].c_mean = 0.5 * (std::abs(mice[i].counts_per_m.x) + std::abs(mice[i].counts_per_m.y));
      ms[i].c_min = std::min(std::abs(mice[i].counts_per_m.x), std::abs(mice[i].counts_per_m.y));
      ms[i].m_per_count_x = 1.0 / std::abs(mice[i].counts_per_m.x);
      ms[i].m_per_count_y = 1.0 / std::abs(mice[i].counts_per_m.y);
    }
    step.residual_m.assign(n, 0.0);
    step.outlier.assign(n, 0);
    step.health.assign(n, MouseHealth::ok);
    step.active.assign(n, 0);
    step.sensor_speed_mps.assign(n, 0.0);
    step.duration_s = options.period_s;
    d.assign(n, Vec2{});
    eligible.assign(n, 0);
    in_drop.assign(n, 0);
    timing_m.assign(n, 0.0);
    others_eligible.assign(n, 0);
    lift_summed.assign(n, 0);
    measured.assign(n, 0);
    newly_lifted.assign(n, 0);
    refit_set.assign(n, 0);
    for (PastStep& ps : past) {
      ps.d.assign(n, Vec2{});
      ps.timing_m.assign(n, 0.0);
      ps.fit_set.assign(n, 0);
    }
    returning_mask.assign(n, 0);
    residual_vec_m.assign(n, Vec2{});
    scratch_outlier.assign(n, 0);
    noise_steps = static_cast<std::size_t>(std::clamp(std::round(kNoiseWindowS / options.period_s), 20.0, 200.0));
    noise_scratch.reserve(std::max(n, noise_steps));
    loo_pos.assign(n, Vec2{});
    loo_d.assign(n, Vec2{});
    loo_w.assign(n, 0.0);
    for (MouseState& m : ms) m.deleted_ring_m.assign(noise_steps, 0.0);
    for (const MouseModel& m : mice) {
      const double cx = std::abs(m.counts_per_m.x), cy = std::abs(m.counts_per_m.y);
      quant_weight.push_back(1.0 / (1.0 / (cx * cx) + 1.0 / (cy * cy)));
    }
    prov_pos.assign(n, Vec2{});
    prov_d.assign(n, Vec2{});
    prov_w.assign(n, 0.0);
    markers.reserve(16);
    window_steps = static_cast<std::size_t>(
        std::max(1.0, std::round(std::max(0.0, options.outlier_window_s) / options.period_s)));
    ring_d.assign(window_steps * n, Vec2{});
    ring_path.assign(window_steps * n, 0.0);
    ring_timing.assign(window_steps * n, 0.0);
    ring_ok.assign(window_steps * n, 0);
    sum_d.assign(n, Vec2{});
    sum_path.assign(n, 0.0);
    edge_timing.assign(n, 0.0);
    not_ok.assign(n, 0);
    window_ok.assign(n, 0);
    update_latency();
  }

  static est::StepFitter make_fitter(const std::vector<MouseModel>& mice,
                                     const EstimatorOptions& o) {
    std::vector<Vec2> pos;
    std::vector<double> w, cmin;
    for (const MouseModel& m : mice) {
      pos.push_back(m.position_m);
      const double cx = std::abs(m.counts_per_m.x), cy = std::abs(m.counts_per_m.y);
      // Inverse variance of quantisation (1 count = 1/c metres per axis).
      w.push_back(1.0 / (1.0 / (cx * cx) + 1.0 / (cy * cy)));
      cmin.push_back(std::min(cx, cy));
    }
    return est::StepFitter(o.method, std::move(pos), std::move(w), std::move(cmin), o);
  }

  void update_latency() {
    if (!spread) {  // stamp binning: only lateness to wait for
      latency_us = reorder_window_us();
      return;
    }
    double p = 0.0;
    bool any = false;
    // A mouse whose period is not known yet may be the slowest.
    for (const MouseState& m : ms) {
      if (!m.mapped) continue;
      p = std::max(p, static_cast<double>(m.period.known() ? m.period.estimate_us()
                                                            : est::ReportPeriod::kMaxUs));
      any = true;
    }
    // Beyond the slowest report period, a frame stamped or delivered a little
    // late still finds its step open.
    latency_us = (any ? p : static_cast<double>(est::ReportPeriod::kMaxUs)) + reorder_window_us();
  }

  double reorder_window_us() const { return std::max(0.0, options.reorder_window_s) * 1e6; }

  double step_end(std::int64_t n) const {
    return origin_us + static_cast<double>(n + 1) * period_us;
  }

  void start(std::int64_t t_us) {
    started = true;
    origin_us = static_cast<double>(t_us);
    // The first frames' counts accrued before their stamps: open enough
    // steps before the first frame to hold them.
    const double back = spread ? est::ReportPeriod::kMaxUs + reorder_window_us() : 0.0;
    next_step = -std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(back / period_us)));
    closed_until_us = step_end(next_step - 1);
  }

  void push(const Frame& f, const StepCallback& cb) {
    if (!started) start(f.t_us);
    // Frames are in time order per device; across devices a live source may
    // hand one over a little late (another mouse's later frame was read
    // first). Such a frame keeps its own stamp: its counts still land in the
    // steps it belongs to while those are open (latency_us), and are never
    // lost otherwise (add_motion clamps their interval to the open steps).
    now_us = std::max(f.t_us, now_us);
    std::int64_t t = now_us;
    const int idx = f.device < device_to_mouse.size() ? device_to_mouse[f.device] : -1;
    if (idx >= 0 && static_cast<std::size_t>(idx) < ms.size()) {
      MouseState& m = ms[idx];
      t = std::max(f.t_us, m.t_prev_us);  // tolerate a stamp going back within a device
      switch (f.kind) {
        case FrameKind::motion:
          if (implausible(m, t, f.dx, f.dy))
            add_drop(m, t);  // its counts are discarded
          else
            add_motion(m, t, f.dx, f.dy);
          break;
        case FrameKind::dropped: add_drop(m, t); break;
        case FrameKind::device_added:
        case FrameKind::device_removed:
          markers.push_back(Marker{static_cast<double>(t), idx, f.kind});
          break;
      }
    }
    close_due(static_cast<double>(now_us) - latency_us, cb);
  }

  void add_motion(MouseState& m, std::int64_t t, std::int32_t dx, std::int32_t dy) {
    if (m.t_prev_us >= 0) {
      const std::int32_t before = m.period.estimate_us();
      const bool was_known = m.period.known();
      m.period.add_gap(t - m.t_prev_us);
      if (m.period.estimate_us() != before || m.period.known() != was_known) update_latency();
    }
    const double end = static_cast<double>(t);
    double begin = end;
    double unsure = 0.0;
    if (spread) {
      // Accrued since the previous poll: the previous frame when it is about
      // one period back (the mouse reported at every poll; its stamp jitters
      // with the counts, so this interval is exact), else over the last
      // report period — not the whole silence before a first frame. Never
      // before a closed step.
      const double p = m.period.estimate_us();
      begin = end - p;
      const bool continued = m.t_prev_us >= 0 && end - static_cast<double>(m.t_prev_us) <= 1.5 * p;
      if (continued) begin = static_cast<double>(m.t_prev_us);
      begin = std::max(begin, closed_until_us);
      if (begin > end) begin = end;
      // Timing uncertainty: the change of count rate from the previous frame
      // (from rest after a silence) happened somewhere inside this interval.
      // One count per axis of change is quantisation, not a rate change.
      const double len = end - begin;
      const double rx = continued ? m.rate_x : 0.0, ry = continued ? m.rate_y : 0.0;
      unsure = std::max(0.0, std::abs(dx - rx * len) - 1.0) + std::max(0.0, std::abs(dy - ry * len) - 1.0);
      m.rate_x = len > 0.0 ? dx / len : 0.0;
      m.rate_y = len > 0.0 ? dy / len : 0.0;
      // Its sensor speed over the time the report covers — not over the part
      // of it still open (closed steps clamp `begin`), which would depend on
      // when the steps were closed (a live source's idle clock) and not on
      // the mouse.
      const double covered_us = end - (continued ? static_cast<double>(m.t_prev_us) : end - p);
      m.report_speed_mps = covered_us > 0.0
          ? std::hypot(dx * m.m_per_count_x, dy * m.m_per_count_y) / covered_us * 1e6 : 0.0;
    }
    m.t_prev_us = t;
    // Back from being lost: every step this report's interval reaches holds
    // only part of its motion (or, after a USB stall, the held counts of a
    // longer time); they are left out (close_step).
    if (m.lost && !m.return_seen && (dx != 0 || dy != 0)) {
      m.return_until_us = end;
      m.return_seen = true;
    }
    if (dx != 0 || dy != 0) m.counts.add(begin, end, dx, dy, unsure);
  }

  // A report faster than kMaxSensorSpeedMps over the time it can cover
  // (estimator.hpp): squared lengths, no hypot in the per-frame path.
  static bool implausible(const MouseState& m, std::int64_t t, std::int32_t dx, std::int32_t dy) {
    constexpr double kMinWindowUs = est::ReportPeriod::kMaxUs, kMaxWindowUs = 50'000.0;
    const double gap_us = m.t_prev_us >= 0 ? static_cast<double>(t - m.t_prev_us) : kMaxWindowUs;
    const double max_m = kMaxSensorSpeedMps * 1e-6 * std::clamp(gap_us, kMinWindowUs, kMaxWindowUs);
    const double x = dx * m.m_per_count_x, y = dy * m.m_per_count_y;
    return x * x + y * y > max_m * max_m;
  }

  void add_drop(MouseState& m, std::int64_t t) {
    // Events lost before the marker: the frames within two report periods
    // either side of it are incomplete.
    const double p = spread ? 2.0 * m.period.estimate_us() : period_us;
    const double b = static_cast<double>(t) - p, e = static_cast<double>(t) + p;
    if (m.drop_end_us >= closed_until_us) {  // the previous window is still pending: merge
      m.drop_begin_us = std::min(m.drop_begin_us, b);
      m.drop_end_us = std::max(m.drop_end_us, e);
    } else {
      m.drop_begin_us = b;
      m.drop_end_us = e;
    }
    m.last_drop_us = static_cast<double>(t);
  }

  TimedPose provisional() {
    TimedPose out{static_cast<double>(now_us) * 1e-6, pose};
    if (!started) return TimedPose{0.0, pose};
    const double now = static_cast<double>(now_us);
    std::size_t k = 0;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const MouseState& m = ms[i];
      // Counts pending inside a drop window are incomplete; an outlier of
      // the last step is likely one still.
      bool removed = m.removed;  // as of the pending markers, newest last
      for (std::size_t q = marker_head; q < markers.size(); ++q)
        if (markers[q].mouse == static_cast<int>(i)) removed = markers[q].kind == FrameKind::device_removed;
      if (!m.mapped || removed || m.silent || step.outlier[i] || m.drop_end_us > closed_until_us) continue;
      double cx = 0.0, cy = 0.0;
      m.counts.pending_counts(cx, cy);
      if (spread && m.t_prev_us >= 0) {
        // What it accrued since its latest report, at its latest rate: for at
        // most one report period (no report means no motion), and not in
        // steps already closed (they counted its silence as standing still).
        const double since = std::max(static_cast<double>(m.t_prev_us), closed_until_us);
        const double until = std::min(now, static_cast<double>(m.t_prev_us) + m.period.estimate_us());
        const double ahead = until - since;
        if (ahead > 0.0) {
          cx += m.rate_x * ahead;
          cy += m.rate_y * ahead;
        }
      }
      prov_pos[k] = mice[i].position_m;
      prov_d[k] = Vec2{m.per_count_x.x * cx + m.per_count_y.x * cy, m.per_count_x.y * cx + m.per_count_y.y * cy};
      prov_w[k] = quant_weight[i];
      ++k;
    }
    out.pose = integrate_se2(pose, fit_twist(prov_pos.data(), prov_d.data(), prov_w.data(), k));
    return out;
  }

  void close_due(double complete_until_us, const StepCallback& cb) {
    // A step (s0, s1] is complete when no future frame can spread into it.
    while (step_end(next_step) < complete_until_us) close_step(cb);
  }

  void finish(const StepCallback& cb) {
    if (!started) return;
    // Every pending interval ends at or before now: close up to the step holding it.
    while (closed_until_us < static_cast<double>(now_us)) close_step(cb);
  }

  void apply_markers(double s1) {
    for (MouseState& m : ms) m.removed_in_step = m.removed;
    while (marker_head < markers.size() && markers[marker_head].t_us <= s1) {
      const Marker& mk = markers[marker_head++];
      MouseState& m = ms[mk.mouse];
      if (mk.kind == FrameKind::device_removed) {
        m.removed = true;
        m.removed_in_step = true;
      } else {
        m.removed = false;
        m.silent = false;
        m.expected_m = Vec2{};
        m.last_moved_us = mk.t_us;
        m.t_prev_us = -1;  // its first frame again spreads over one period
      }
    }
    if (marker_head == markers.size()) {
      markers.clear();  // keeps the capacity
      marker_head = 0;
    }
  }

  void update_window() {
    const std::size_t n = ms.size();
    Vec2* slot_d = &ring_d[window_next * n];
    double* slot_path = &ring_path[window_next * n];
    double* slot_timing = &ring_timing[window_next * n];
    std::uint8_t* slot_ok = &ring_ok[window_next * n];
    const bool full = window_fill == window_steps;
    for (std::size_t i = 0; i < n; ++i) {
      if (full) {  // the oldest step leaves the window
        sum_d[i].x -= slot_d[i].x;
        sum_d[i].y -= slot_d[i].y;
        sum_path[i] -= slot_path[i];
        if (!slot_ok[i]) --not_ok[i];
      }
      slot_ok[i] = measured[i];
      slot_d[i] = measured[i] ? d[i] : Vec2{};
      slot_path[i] = measured[i] ? std::hypot(d[i].x, d[i].y) : 0.0;
      sum_d[i].x += slot_d[i].x;
      sum_d[i].y += slot_d[i].y;
      sum_path[i] += slot_path[i];
      slot_timing[i] = measured[i] ? timing_m[i] : 0.0;
      if (!slot_ok[i]) ++not_ok[i];
      window_ok[i] = not_ok[i] == 0;
    }
    if (!full) ++window_fill;
    window_next = (window_next + 1) % window_steps;
    // Only the window's two ends can hold misplaced counts (inside, the
    // cumulative counts telescope): the newest and the oldest step's slack.
    const std::size_t oldest = window_fill == window_steps ? window_next : 0;
    for (std::size_t i = 0; i < n; ++i)
      edge_timing[i] = slot_timing[i] + ring_timing[oldest * n + i];
  }

  // Lift-off (estimator.hpp, Health): a mapped, measuring mouse with no
  // counts in the step is tested against the fit of the mice that moved —
  // never against a fit its own zero pulls down. What it should have counted
  // since it last moved is summed as a vector (a mouse at the rotation centre
  // sums to ~0); once that is kLiftCounts and it has not reported for two of
  // its report periods (a late report is not a lift-off), it is left out.
  void detect_lift_off(double s1) {
    const std::size_t n = ms.size();
    std::fill(newly_lifted.begin(), newly_lifted.end(), 0);
    std::size_t moving = 0, zero = 0;
    double slack_m = 0.0;  // the moving others' counts of unsure timing (a start or a stop)
    for (std::size_t i = 0; i < n; ++i) {
      others_eligible[i] = 0;
      lift_summed[i] = 0;
      if (!measured[i]) continue;
      if (d[i].x != 0.0 || d[i].y != 0.0) {
        if (!eligible[i]) continue;
        others_eligible[i] = 1;
        slack_m = std::max(slack_m, timing_m[i]);
        ++moving;
      } else {
        ++zero;
      }
    }
    if (zero == 0 || moving < 2) return;
    const est::StepFitter::Result others =
        fitter.run(d, others_eligible, timing_m, est::WindowSums{}, scratch_outlier);
    if (others.fitted < 2) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (!measured[i] || others_eligible[i] || d[i].x != 0.0 || d[i].y != 0.0) continue;
      MouseState& m = ms[i];
      const Vec2 p = others.model.predict(mice[i].position_m);
      m.expected_m.x += p.x;
      m.expected_m.y += p.y;
      m.expected_slack_m += slack_m;
      lift_summed[i] = 1;
      const Vec2 c = mice[i].counts_for(m.expected_m);
      const double slack_counts = m.expected_slack_m * m.c_mean;
      const double quiet_us = m.t_prev_us >= 0 ? s1 - static_cast<double>(m.t_prev_us) : s1 - origin_us;
      if (std::hypot(c.x, c.y) >= kLiftCounts + slack_counts && quiet_us > 2.0 * m.period.estimate_us()) {
        m.silent = m.lost = true;
        m.return_seen = false;
        eligible[i] = measured[i] = 0;
        newly_lifted[i] = 1;
      }
    }
  }

  // Saturation: a sensor the fit says moves faster than kSaturationFraction
  // of its limit under-reads or loses track; it is left out and the step
  // refitted, so the others' speed decides (at most twice: leaving a mouse
  // out can only raise the fitted speeds of the rest).
  est::StepFitter::Result fit_step(const est::WindowSums& window) {
    const std::size_t n = ms.size();
    const double dt_s = period_us * 1e-6;
    est::StepFitter::Result fit = fitter.run(d, eligible, timing_m, window, step.outlier);
    for (int pass = 0; pass < 2; ++pass) {
      std::size_t over_count = 0, trusted = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = fit.model.predict(mice[i].position_m);
        ms[i].saturated = std::hypot(p.x, p.y) > kSaturationFraction * ms[i].max_speed_mps * dt_s;
        if (!eligible[i]) continue;
        if (ms[i].saturated) ++over_count; else ++trusted;
      }
      if (over_count == 0) break;
      if (trusted < std::min<std::size_t>(2, mapped_count)) break;  // what remains: keep them
      for (std::size_t i = 0; i < n; ++i)
        if (ms[i].saturated) eligible[i] = 0;
      fit = fitter.run(d, eligible, timing_m, window, step.outlier);
    }
    return fit;
  }

  // Persistent noise (estimator.hpp, kNoisyRatio and below). Each measured,
  // moving mouse is compared with the twist fit of the OTHER trusted mice:
  // its own noise cannot hide in that fit, and a noisy mouse raises the
  // others' deleted residuals by only ~1/(k−1) of its own.
  void update_noise() {
    const std::size_t n = ms.size();
    const double alpha = std::min(1.0, period_us * 1e-6 / kNoiseWindowS);
    for (std::size_t i = 0; i < n; ++i) {
      MouseState& m = ms[i];
      if (!measured[i] || m.saturated || (d[i].x == 0.0 && d[i].y == 0.0)) continue;
      std::size_t k = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || !eligible[j] || step.outlier[j]) continue;
        loo_pos[k] = mice[j].position_m;
        loo_d[k] = d[j];
        loo_w[k] = quant_weight[j];
        ++k;
      }
      // Two others fit any rotation through them: a third far from them
      // then has a large deleted residual from geometry alone (its own
      // count dominated the rotation): judge only against three or more.
      if (k < 3) continue;
      const StepTwist t = fit_twist(loo_pos.data(), loo_d.data(), loo_w.data(), k);
      const Vec2& p = mice[i].position_m;
      // In units of one mouse's error: the others' fit extrapolated far
      // from them (a lever) adds theirs (as StepFitter's deleted residuals).
      const double gain = est::deleted_residual_gain(loo_pos.data(), k, p);
      const Vec2 r{(d[i].x - (t.vx_m - t.omega_rad * p.y)) / gain, (d[i].y - (t.vy_m + t.omega_rad * p.x)) / gain};
      m.deleted_ring_m[m.deleted_next] = std::hypot(r.x, r.y);
      m.deleted_next = (m.deleted_next + 1) % noise_steps;
      m.deleted_count = std::min(m.deleted_count + 1, noise_steps);
      m.deleted_mean_m.x += alpha * (r.x - m.deleted_mean_m.x);
      m.deleted_mean_m.y += alpha * (r.y - m.deleted_mean_m.y);
      m.deleted_mean2_m2 += alpha * (r.x * r.x + r.y * r.y - m.deleted_mean2_m2);
      if (m.deleted_count * 2 >= noise_steps) {
        noise_scratch.assign(m.deleted_ring_m.begin(),
                             m.deleted_ring_m.begin() + static_cast<std::ptrdiff_t>(m.deleted_count));
        const auto mid = noise_scratch.begin() + static_cast<std::ptrdiff_t>(noise_scratch.size() / 2);
        std::nth_element(noise_scratch.begin(), mid, noise_scratch.end());
        m.deleted_median_m = *mid;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      MouseState& m = ms[i];
      if (!m.mapped || m.deleted_median_m <= 0.0) {
        m.noisy = false;
        continue;
      }
      // The others' level: the median of their medians (noisy ones aside).
      noise_scratch.clear();
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && ms[j].mapped && ms[j].deleted_median_m > 0.0 && !ms[j].noisy)
          noise_scratch.push_back(ms[j].deleted_median_m);
      if (noise_scratch.size() < 2) {
        m.noisy = false;
        continue;
      }
      const auto mid = noise_scratch.begin() + static_cast<std::ptrdiff_t>(noise_scratch.size() / 2);
      std::nth_element(noise_scratch.begin(), mid, noise_scratch.end());
      const double others_m = *mid;
      // Noise averages out; a bias (a wrong scale: the residual follows the
      // motion) does not, and is the outlier tests' business. Random
      // residuals leave the mean vector at ~sqrt(α/2) of the RMS.
      const double bias2 = m.deleted_mean_m.x * m.deleted_mean_m.x + m.deleted_mean_m.y * m.deleted_mean_m.y;
      const bool unbiased = bias2 < kNoisyMaxBias2 * m.deleted_mean2_m2;
      const double floor_m = kNoisyMinCounts / m.c_min;
      const double ratio = m.noisy ? kNoisyClearRatio : kNoisyRatio;
      m.noisy = unbiased && m.deleted_median_m > floor_m && m.deleted_median_m > ratio * others_m;
    }
  }

  // Fewer than two trusted mice: one that remains gives the translation with
  // the last fitted rotation; none, the last twist — for at most kCoastS,
  // then the robot is taken as still.
  StepTwist coast_twist(double s1) const {
    if (last_fitted_us == kNever || s1 - last_fitted_us > kCoastS * 1e6) return StepTwist{};
    StepTwist t = before_fitted_twist;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      if (!eligible[i] || step.outlier[i]) continue;
      const Vec2& m = mice[i].position_m;  // d = V + Ω·J·m
      t.vx_m = d[i].x + t.omega_rad * m.y;
      t.vy_m = d[i].y - t.omega_rad * m.x;
      break;
    }
    return t;
  }

  // A mouse just found lifted sent nothing since its last report: the
  // closed steps after that report counted its silence as standing still.
  // Refit them without it and carry the pose forward from before the first
  // (offline exact; live, the pose moves once by the correction).
  void correct_past() {
    if (!spread) return;
    const std::size_t n = ms.size();
    std::size_t first = kHistorySteps;  // in age order: 0 = oldest
    for (std::size_t age = 0; age < kHistorySteps && first == kHistorySteps; ++age) {
      const PastStep& ps = past[(past_next + age) % kHistorySteps];
      if (ps.s1_us == kNever) continue;
      for (std::size_t i = 0; i < n; ++i)
        if (newly_lifted[i] && ps.fit_set[i] && ps.s1_us > static_cast<double>(ms[i].t_prev_us)) first = age;
    }
    if (first == kHistorySteps) return;
    Pose2 p = past[(past_next + first) % kHistorySteps].pose_before;
    for (std::size_t age = first; age < kHistorySteps; ++age) {
      PastStep& ps = past[(past_next + age) % kHistorySteps];
      std::size_t k = 0;
      bool affected = false;
      for (std::size_t i = 0; i < n; ++i) {
        const bool out = newly_lifted[i] && ps.s1_us > static_cast<double>(ms[i].t_prev_us);
        affected = affected || (out && ps.fit_set[i]);
        refit_set[i] = ps.fit_set[i] && !out;
        k += refit_set[i];
      }
      if (affected && k >= 2) {
        ps.twist = fitter.run(ps.d, refit_set, ps.timing_m, est::WindowSums{}, scratch_outlier).model.twist;
        for (std::size_t i = 0; i < n; ++i) ps.fit_set[i] = refit_set[i] && !scratch_outlier[i];
      }
      ps.pose_before = p;
      p = integrate_se2(p, ps.twist);
    }
    pose = p;
    corrected = true;
  }

  void close_step(const StepCallback& cb) {
    const double s1 = step_end(next_step);
    const double s0 = s1 - period_us;
    apply_markers(s1);
    const std::size_t n = ms.size();
    for (std::size_t i = 0; i < n; ++i) {
      MouseState& m = ms[i];
      double cx = 0.0, cy = 0.0, unsure = 0.0;
      m.counts.take_until(s1, cx, cy, unsure);
      timing_m[i] = unsure / m.c_min;
      d[i] = Vec2{m.per_count_x.x * cx + m.per_count_y.x * cy,
                  m.per_count_x.y * cx + m.per_count_y.y * cy};
      const bool moved = cx != 0.0 || cy != 0.0;
      const bool returning = (moved && m.lost) || (m.return_until_us != kNever && s0 < m.return_until_us);
      returning_mask[i] = returning;
      if (moved) {
        m.lost = false;
        m.silent = false;
        m.last_moved_us = s1;
        m.expected_m = Vec2{};
        m.expected_slack_m = 0.0;
      }
      in_drop[i] = m.drop_end_us > s0 && m.drop_begin_us < s1;
      measured[i] = m.mapped && !m.removed_in_step && !in_drop[i] && !m.silent && !returning;
      eligible[i] = measured[i] && !m.noisy;
    }
    // A sensor past its limit that now sends nothing lost track: its zero is
    // no measurement (the robot cannot stop within one step from there).
    // Its own latest report says as much when the fit does not yet (the step
    // it lost track in holds only part of the motion).
    for (std::size_t i = 0; i < n; ++i) {
      MouseState& m = ms[i];
      if (!measured[i] || d[i].x != 0.0 || d[i].y != 0.0) continue;
      const double quiet_us = m.t_prev_us >= 0 ? s1 - static_cast<double>(m.t_prev_us) : 0.0;
      if (quiet_us > 2.0 * m.period.estimate_us() &&
          m.report_speed_mps > kSaturationFraction * m.max_speed_mps)
        m.saturated = true;
      if (m.saturated) {
        eligible[i] = measured[i] = 0;
        if (!m.lost) m.return_seen = false;
        m.lost = true;
      }
    }
    detect_lift_off(s1);
    corrected = false;
    correct_past();
    update_window();
    est::WindowSums window;
    if (options.outlier_window_s > 0.0) window = est::WindowSums{&sum_d, &sum_path, &edge_timing, &window_ok};
    const est::StepFitter::Result fit = fit_step(window);
    step.coasted = fit.fitted < std::min<std::size_t>(2, mapped_count);
    est::StepModel used = fit.model;
    if (options.method == Method::twist && step.coasted) {
      used.twist = coast_twist(s1);
      // Still too fast for the mice that lost track: they stay saturated.
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = used.predict(mice[i].position_m);
        ms[i].saturated = std::hypot(p.x, p.y) > kSaturationFraction * ms[i].max_speed_mps * period_us * 1e-6;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      MouseState& m = ms[i];
      const Vec2 p = used.predict(mice[i].position_m);
      step.sensor_speed_mps[i] = std::hypot(p.x, p.y) / (period_us * 1e-6);
      if (m.mapped && !m.removed_in_step) {
        residual_vec_m[i] = Vec2{d[i].x - p.x, d[i].y - p.y};
        step.residual_m[i] = std::hypot(residual_vec_m[i].x, residual_vec_m[i].y);
        if (d[i].x == 0.0 && d[i].y == 0.0 && !in_drop[i]) {
          if (m.last_moved_us == kNever) m.last_moved_us = s0;
          if (!lift_summed[i]) {  // detect_lift_off() had no fit of moving others
            m.expected_m.x += p.x;
            m.expected_m.y += p.y;
          }
          // Silence without a fit of moving others (fewer than two moved):
          // the slow rule, against the fitted motion of everyone.
          if (!m.silent && s1 - m.last_moved_us > kSilentAfterS * 1e6 &&
              std::hypot(m.expected_m.x, m.expected_m.y) * m.c_mean >= kSilentCounts)
          {
            m.silent = m.lost = true;
            m.return_seen = false;
          }
        }
      } else {
        step.residual_m[i] = 0.0;
      }
    }
    update_noise();
    for (std::size_t i = 0; i < n; ++i) {
      MouseState& m = ms[i];
      MouseHealth h = MouseHealth::ok;
      if (step.outlier[i]) h = MouseHealth::outlier;
      if (m.noisy) h = MouseHealth::noisy;
      if (m.silent || returning_mask[i]) h = MouseHealth::silent;
      if (m.saturated) h = MouseHealth::saturated;  // a lost track past the limit is saturation
      if (in_drop[i] || (m.last_drop_us <= s1 && s1 - m.last_drop_us <= kDroppedHealthS * 1e6))
        h = MouseHealth::dropped;
      if (!m.mapped || m.removed_in_step) h = MouseHealth::removed;
      step.health[i] = h;
      step.active[i] = eligible[i];
    }
    if (options.method == Method::twist) {
      step.twist = used.twist;
      if (!step.coasted) {
        before_fitted_twist = last_fitted_twist;
        last_fitted_twist = step.twist;
        last_fitted_us = s1;
      }
      PastStep& ps = past[past_next];
      past_next = (past_next + 1) % kHistorySteps;
      ps.s1_us = s1;
      ps.pose_before = pose;
      ps.twist = step.twist;
      for (std::size_t i = 0; i < n; ++i) {
        ps.d[i] = d[i];
        ps.timing_m[i] = timing_m[i];
        ps.fit_set[i] = eligible[i] && !step.outlier[i] && !step.coasted;
      }
      pose = integrate_se2(pose, step.twist);
    } else {
      // Paper Eq. 1: φ += ω, X += R(φ_new)·T.
      const RigidTransform2& rt = fit.model.rt;
      step.twist = StepTwist{rt.t_m.x, rt.t_m.y, rt.omega_rad};
      const double phi = pose.phi_rad + rt.omega_rad;
      const double c = std::cos(phi), s = std::sin(phi);
      pose = Pose2{pose.x_m + c * rt.t_m.x - s * rt.t_m.y, pose.y_m + s * rt.t_m.x + c * rt.t_m.y,
                   wrap_angle(phi)};
    }
    step.t_s = s1 * 1e-6;
    step.pose = pose;
    step.threshold_m = fit.threshold_m;
    step.fitted_mice = fit.fitted;
    step.corrected = corrected;
    closed_until_us = s1;
    ++next_step;
    if (cb) cb(step);
  }
};

Estimator::Estimator(std::vector<MouseModel> mice, std::vector<int> device_to_mouse,
                     EstimatorOptions options)
    : impl_(std::make_unique<Impl>(std::move(mice), std::move(device_to_mouse), options)) {}
Estimator::~Estimator() = default;
Estimator::Estimator(Estimator&&) noexcept = default;
Estimator::Estimator(const Estimator& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Estimator& Estimator::operator=(const Estimator& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Estimator& Estimator::operator=(Estimator&&) noexcept = default;

void Estimator::push(const Frame& frame, const StepCallback& on_step) { impl_->push(frame, on_step); }
void Estimator::finish(const StepCallback& on_step) { impl_->finish(on_step); }
void Estimator::advance(std::int64_t t_us, const StepCallback& on_step) {
  if (!impl_->started) return;
  impl_->now_us = std::max(impl_->now_us, t_us);
  impl_->close_due(static_cast<double>(impl_->now_us) - impl_->latency_us, on_step);
}
Pose2 Estimator::pose() const noexcept { return impl_->pose; }
void Estimator::reset_pose(const Pose2& pose) { impl_->pose = pose; }
TimedPose Estimator::provisional_pose() const noexcept { return impl_->provisional(); }
const std::vector<MouseModel>& Estimator::mice() const noexcept { return impl_->mice; }
const EstimatorOptions& Estimator::options() const noexcept { return impl_->options; }

}  // namespace odomice
