// SPDX-License-Identifier: MIT
// Evidence that a mouse did not track, from the mice's own reports: the
// mice's positions are not known before calibration, so the estimator's
// rigid fit cannot say what a mouse should have counted. What can: over a
// short stretch of one rigid motion (a push, a spin, one arc of a drive)
// every mouse's counts grow in proportion, each along its own fixed
// direction. So the others' counts over a silence, against theirs in the
// windows around it, give the factor by which this mouse's counts in those
// windows should have grown meanwhile.
#include "tracking_evidence.hpp"

#include <algorithm>
#include <cmath>

namespace odomice::calib {
namespace {

// A silence is looked at when longer than both (a 125 Hz mouse: 80 ms;
// a lift-off over a seam or a bump lasts 0.1–1 s).
constexpr double kMinGapUs = 50'000.0;
constexpr double kMinGapPeriods = 10.0;
// The windows before and after a silence that give each mouse's share of
// the motion: long enough for tens of counts at a slow push, short enough
// to stay within one motion primitive.
constexpr double kWindowUs = 200'000.0;
// Below this many counts (all other mice, both windows) the shares are
// quantisation noise: no prediction.
constexpr double kMinWindowCounts = 10.0;
// The others' counts over the silence must be their window counts scaled
// by one factor to within this (relative RMS): otherwise the motion changed
// (a drive went from straight to turning) and shares do not carry over.
constexpr double kShapeTolerance = 0.25;
// Missing: at least this many counts (quantisation and a noisy share are a
// few counts) and at least this fraction of what was expected (a slow mouse
// reporting late sends the whole motion in its next report: none missing).
constexpr double kMinMissingCounts = 8.0;
constexpr double kMinMissingFraction = 0.5;
// After its last report, also at least this fraction of the mouse's whole
// path in the maneuver: USB may still hold its last counts when the
// recording ends (a stall at the end loses 15–30 counts of a 35 000-count
// push, 0.04 %), and less than this biases its resolution by less than the
// calibration's own accuracy (0.1–0.3 %). Within the maneuver held counts
// come in the next report, so no such bar is needed there (in a minute of
// driving it would hide lift-offs of 0.3 s).
constexpr double kMinTailMissingPathFraction = 1e-3;

struct Counts {
  double dx = 0.0, dy = 0.0;
  Counts operator-(const Counts& o) const { return {dx - o.dx, dy - o.dy}; }
  Counts operator+(const Counts& o) const { return {dx + o.dx, dy + o.dy}; }
  double dot(const Counts& o) const { return dx * o.dx + dy * o.dy; }
  double norm() const { return std::hypot(dx, dy); }
};

// One mouse's counts accrued by time t (each frame's spread evenly over
// its interval, as the recorder's time alignment does).
class Cumulative {
 public:
  explicit Cumulative(const std::vector<Interval>& iv) : iv_(iv), prefix_(iv.size() + 1) {
    for (std::size_t n = 0; n < iv.size(); ++n) prefix_[n + 1] = prefix_[n] + Counts{iv[n].dx, iv[n].dy};
  }
  Counts at(double t_us) const {
    const std::size_t n = ended_by(t_us);
    Counts c = prefix_[n];
    if (n < iv_.size() && iv_[n].begin_us < t_us && iv_[n].end_us > iv_[n].begin_us) {
      const double f = (t_us - iv_[n].begin_us) / (iv_[n].end_us - iv_[n].begin_us);
      c = c + Counts{f * iv_[n].dx, f * iv_[n].dy};
    }
    return c;
  }
  Counts over(double a_us, double b_us) const { return at(b_us) - at(a_us); }
  // Reports stamped in (a, b].
  std::size_t reports_in(double a_us, double b_us) const { return ended_by(b_us) - ended_by(a_us); }

 private:
  std::size_t ended_by(double t_us) const {
    return static_cast<std::size_t>(std::upper_bound(iv_.begin(), iv_.end(), t_us,
                                                     [](double t, const Interval& v) { return t < v.end_us; }) -
                                    iv_.begin());
  }
  const std::vector<Interval>& iv_;
  std::vector<Counts> prefix_;
};

// What mouse i should have counted over (a, b], from the others' motion;
// negative when it cannot be told (nobody else reported, too little motion
// in the windows, or the motion changed shape).
double expected_counts(const std::vector<Cumulative>& cum, std::size_t i, double a_us, double b_us) {
  double num = 0.0, den = 0.0, window_counts = 0.0, gap_sq = 0.0;
  std::vector<std::pair<Counts, Counts>> others;  // (over the silence, in the windows)
  auto windows = [&](const Cumulative& c) { return c.over(a_us - kWindowUs, a_us) + c.over(b_us, b_us + kWindowUs); };
  for (std::size_t o = 0; o < cum.size(); ++o) {
    if (o == i || cum[o].reports_in(a_us, b_us) == 0) continue;  // only mice that kept reporting
    const Counts g = cum[o].over(a_us, b_us), w = windows(cum[o]);
    num += g.dot(w);
    den += w.dot(w);
    window_counts += w.norm();
    gap_sq += g.dot(g);
    others.emplace_back(g, w);
  }
  if (others.empty() || window_counts < kMinWindowCounts || den <= 0.0 || gap_sq <= 0.0) return -1.0;
  const double scale = num / den;
  if (scale <= 0.0) return -1.0;
  double misfit_sq = 0.0;
  for (const auto& [g, w] : others) {
    const Counts e = g - Counts{scale * w.dx, scale * w.dy};
    misfit_sq += e.dot(e);
  }
  if (std::sqrt(misfit_sq / gap_sq) > kShapeTolerance) return -1.0;
  return scale * windows(cum[i]).norm();
}

}  // namespace

std::vector<TrackingGap> find_tracking_gaps(const std::vector<MouseReports>& mice, double start_us, double end_us) {
  std::vector<Cumulative> cum;
  cum.reserve(mice.size());
  for (const MouseReports& m : mice) cum.emplace_back(m.intervals);
  std::vector<TrackingGap> gaps;
  for (std::size_t i = 0; i < mice.size(); ++i) {
    const auto& iv = mice[i].intervals;
    if (iv.empty()) continue;  // silent throughout: the solver's silent-mouse checks say so
    const double bar_us = std::max(kMinGapUs, kMinGapPeriods * mice[i].period_us);
    double path_counts = 0.0;
    for (const Interval& v : iv) path_counts += std::hypot(v.dx, v.dy);
    // Silences: before its first report, between reports, after its last.
    auto look = [&](double a_us, double b_us, bool tail = false) {
      if (b_us - a_us <= bar_us) return;
      const double expected = expected_counts(cum, i, a_us, b_us);
      if (expected < 0.0) return;
      const double reported = cum[i].over(a_us, b_us).norm();
      const double missing = expected - reported;
      const double tail_bar = tail ? kMinTailMissingPathFraction * path_counts : 0.0;
      if (missing < std::max({kMinMissingCounts, kMinMissingFraction * expected, tail_bar})) return;
      gaps.push_back(TrackingGap{i, (a_us - start_us) * 1e-6, (b_us - a_us) * 1e-6, expected, reported});
    };
    // A silence ends with the burst of reports USB may deliver after a
    // stall (stamped closer than a quarter period: no poll is that quick).
    auto burst_end = [&](std::size_t n) {
      while (n + 1 < iv.size() && iv[n + 1].end_us - iv[n].end_us < 0.25 * mice[i].period_us) ++n;
      return n;
    };
    look(start_us, iv[burst_end(0)].end_us);
    for (std::size_t n = 1; n < iv.size(); ++n) look(iv[n - 1].end_us, iv[burst_end(n)].end_us);
    look(iv.back().end_us, end_us, /*tail=*/true);
  }
  std::sort(gaps.begin(), gaps.end(), [](const TrackingGap& x, const TrackingGap& y) { return x.begin_s < y.begin_s; });
  return gaps;
}

std::vector<std::vector<double>> peak_count_rates(const std::vector<MouseReports>& mice, double steps_begin_us,
                                                  double step_us, std::size_t n_steps) {
  std::vector<std::vector<double>> peak(n_steps, std::vector<double>(mice.size(), 0.0));
  if (n_steps == 0) return peak;
  constexpr auto K = static_cast<std::size_t>(kSpeedWindowReports);
  for (std::size_t i = 0; i < mice.size(); ++i) {
    const auto& iv = mice[i].intervals;
    double sum = 0.0;
    for (std::size_t j = 0; j < iv.size(); ++j) {
      sum += std::hypot(iv[j].dx, iv[j].dy);
      if (j < K) continue;
      sum -= std::hypot(iv[j - K].dx, iv[j - K].dy);
      // Reports j−K+1 .. j accrued after report j−K; a burst of reports
      // held back by USB and stamped close together still took K periods.
      const double start = iv[j - K].end_us;
      const double span = std::max(iv[j].end_us - start, double(K) * mice[i].period_us);
      const double k = std::floor((start - steps_begin_us) / step_us);
      const auto s = static_cast<std::size_t>(std::clamp(k, 0.0, double(n_steps - 1)));
      peak[s][i] = std::max(peak[s][i], sum / span * 1e6);
    }
  }
  return peak;
}

}  // namespace odomice::calib
