// SPDX-License-Identifier: MIT
// solve_calibration: checks the maneuvers, runs the chosen method, derives
// uncertainties and residuals, and says what the user should worry about.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "odomice/calibration_solver.hpp"
#include "odomice/estimator.hpp"
#include "odomice/log.hpp"
#include "odomice/pose.hpp"
#include "issue_text.hpp"
#include "tracking_check.hpp"
#include "paper_method.hpp"
#include "problem.hpp"

namespace odomice {
namespace {

using calib::Problem;

constexpr double kDeg = std::numbers::pi / 180.0;

// A push counts as crooked when, tracked with the solved calibration, the
// robot turned more than this or left the straight line by more than the
// larger of 5 mm and 2 % of the push. Noise alone (0.5 mm/√m per sensor on
// a ~0.2 m baseline) stays an order of magnitude below both.
constexpr double kCrookedHeadingRad = 1.0 * kDeg;
constexpr double kCrookedOffsetM = 5e-3;
constexpr double kCrookedOffsetFraction = 0.02;

// A mouse is "silent" in a maneuver when its path is below this fraction of
// the median of the other mice's (a lifted or unplugged mouse sends ~0).
constexpr double kSilentFraction = 0.05;
// In the forward push, raw counts are compared (resolutions unknown yet);
// mice of 400 and 3200 DPI differ by 8x, so the bar is lower.
constexpr double kSilentForwardFraction = 0.01;

// udev's MOUSE_DPI is a nominal value; sensors on a real surface differ by
// several per cent, a wrong distance unit (cm for m) by 100x.
constexpr double kDpiMismatchFraction = 0.25;

// With c_x = c_y enforced (no lateral push, or the paper's method) the
// reported uncertainty includes the unknown axis ratio: the untied problem
// at the tied solution with the prior "a sensor's axes agree within 2 %"
// (the simulated mice: 0.6–2 %; paper Tables 1 and 3: resolutions within
// ±3 %). Without it the σ of a tied fit is that of the noise alone: over 20
// seeds without a lateral push the θ errors were 16× the σ it gave.
constexpr double kAxisRatioSigma = 0.02;

// A layout is nearly collinear when the smaller principal spread of the
// sensor positions is below 1 % of the larger (variance ratio 1e-4).
constexpr double kCollinearRatio = 1e-2;

using calib::fmt;
using calib::mouse_name;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

using Code = CalibrationIssueCode;

CalibrationIssue make_issue(Code code, std::optional<ManeuverKind> maneuver, std::string message) {
  return CalibrationIssue{code, maneuver, std::move(message)};
}

// Which maneuvers a mouse lifted off or went too fast in (tracking_check.hpp):
// those are not used.
struct Rejections {
  std::vector<std::vector<calib::TrackingFault>> faults;  // per maneuver
  explicit Rejections(const CalibrationInput& in) {
    for (const Maneuver& m : in.maneuvers) faults.push_back(calib::tracking_faults(in, m));
  }
  bool usable(std::size_t j) const { return faults[j].empty(); }
};

// The first usable maneuver of a kind, else the first of that kind
// (check_shape() made sure there is one; check_required() that it is usable).
const Maneuver& first(const CalibrationInput& in, const Rejections& rejected, ManeuverKind kind) {
  const Maneuver* any = nullptr;
  for (std::size_t j = 0; j < in.maneuvers.size(); ++j) {
    if (in.maneuvers[j].kind != kind) continue;
    if (rejected.usable(j)) return in.maneuvers[j];
    if (!any) any = &in.maneuvers[j];
  }
  return any ? *any : in.maneuvers.front();
}

CalibrationIssue fault_issue(const calib::TrackingFault& f, Code lifted, Code over_speed, ManeuverKind kind,
                             std::string message) {
  CalibrationIssue issue = make_issue(f.over_speed ? over_speed : lifted, kind, std::move(message));
  issue.mouse = f.mouse;
  issue.at_s = f.at_s;
  return issue;
}

// A forward push and a spin are needed: when a mouse lifted off or went too
// fast in every one recorded, nothing can be calibrated.
std::optional<CalibrationIssue> check_required(const CalibrationInput& in, const Rejections& rejected) {
  for (ManeuverKind kind : {ManeuverKind::forward, ManeuverKind::spin}) {
    std::optional<std::size_t> rejected_one;
    bool usable = false;
    for (std::size_t j = 0; j < in.maneuvers.size(); ++j) {
      if (in.maneuvers[j].kind != kind) continue;
      if (rejected.usable(j)) usable = true;
      else if (!rejected_one) rejected_one = j;
    }
    if (usable || !rejected_one) continue;
    const calib::TrackingFault& f = rejected.faults[*rejected_one].front();
    return fault_issue(f, Code::lifted_in_required, Code::over_speed_in_required, kind,
                       f.what + "; without a usable " + to_string(kind) + " nothing can be calibrated: " + f.remedy +
                           ", then record the " + to_string(kind) + " again");
  }
  return std::nullopt;
}

// The shape of the input: mice, vector sizes, values, the maneuvers needed.
std::optional<CalibrationIssue> check_shape(const CalibrationInput& in) {
  const std::size_t k = in.mice.size();
  if (k == 0) return make_issue(Code::no_mice, std::nullopt, "calibration: no mice to calibrate");
  if (!in.mouse_dpi.empty() && in.mouse_dpi.size() != k)
    return make_issue(Code::mouse_dpi_count, std::nullopt, "calibration: mouse_dpi must be empty or one per mouse");
  for (const Maneuver& m : in.maneuvers) {
    const std::string where = m.origin + " (" + to_string(m.kind) + ")";
    if (m.total.size() != k || m.path_counts.size() != k)
      return make_issue(Code::wrong_mouse_count, m.kind,
                   where + ": counts for " + std::to_string(m.total.size()) + " mice, expected " + std::to_string(k));
    for (const auto& s : m.steps)
      if (s.size() != k) return make_issue(Code::wrong_mouse_count, m.kind, where + ": a step has the wrong mouse count");
    if ((m.kind == ManeuverKind::forward || m.kind == ManeuverKind::lateral) &&
        !(std::isfinite(m.distance_m) && m.distance_m != 0.0))
      return make_issue(Code::bad_distance, m.kind, where + ": the measured distance must be finite and non-zero");
    if (m.kind == ManeuverKind::spin && !(std::isfinite(m.turns) && m.turns != 0.0))
      return make_issue(Code::bad_turns, m.kind, where + ": the number of turns must be finite and non-zero");
  }
  auto has = [&](ManeuverKind kind) {
    return std::any_of(in.maneuvers.begin(), in.maneuvers.end(),
                       [kind](const Maneuver& m) { return m.kind == kind; });
  };
  if (!has(ManeuverKind::forward))
    return make_issue(Code::missing_forward, ManeuverKind::forward,
                 "calibration: a forward push of measured length is required");
  if (!has(ManeuverKind::spin))
    return make_issue(Code::missing_spin, ManeuverKind::spin,
                 "calibration: a spin of N turns about the robot origin is required");
  return std::nullopt;
}

// A mouse silent in the forward push has no θ: nothing to calibrate.
std::optional<CalibrationIssue> check_forward_counts(const CalibrationInput& in, const Rejections& rejected) {
  const std::size_t k = in.mice.size();
  const Maneuver& forward = first(in, rejected, ManeuverKind::forward);
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<double> others;
    for (std::size_t o = 0; o < k; ++o)
      if (o != i) others.push_back(forward.path_counts[o]);
    const double typical = others.empty() ? 1e300 : median(others);
    if (std::hypot(forward.total[i].dx, forward.total[i].dy) < 1.0 ||
        (!others.empty() && forward.path_counts[i] < kSilentForwardFraction * typical))
      return make_issue(Code::silent_in_forward, ManeuverKind::forward,
                   forward.origin + ": " + mouse_name(in, i) +
                       " sent (almost) no counts during the forward push (lifted? unplugged?); record it again");
  }
  return std::nullopt;
}

// Collects the warnings of one solve; each message also goes to the log
// (the CLI prints them from there).
class Warnings {
 public:
  explicit Warnings(std::vector<CalibrationIssue>& out) : out_(out) {}
  void operator()(Code code, std::optional<ManeuverKind> maneuver, std::string message,
                  std::optional<std::size_t> mouse = std::nullopt, std::optional<double> at_s = std::nullopt) {
    log_warning(message);
    out_.push_back(make_issue(code, maneuver, std::move(message)));
    out_.back().mouse = mouse;
    out_.back().at_s = at_s;
  }

 private:
  std::vector<CalibrationIssue>& out_;
};

// Levenberg–Marquardt on the weighted residuals; returns the iterations.
int levenberg_marquardt(const Problem& problem, Eigen::VectorXd& p) {
  Eigen::VectorXd r, rn;
  problem.residuals(p, r);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  int it = 0;
  for (; it < 100; ++it) {
    const Eigen::MatrixXd jac = problem.jacobian(p);
    const Eigen::MatrixXd a = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool improved = false, converged = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd damped = a;
      damped.diagonal() += lambda * a.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd delta = damped.ldlt().solve(-g);
      const Eigen::VectorXd pn = p + delta;
      problem.residuals(pn, rn);
      const double cn = rn.squaredNorm();
      if (std::isfinite(cn) && cn <= cost) {
        converged = cost - cn <= 1e-12 * cost || delta.norm() <= 1e-12;
        p = pn;
        r = rn;
        cost = cn;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved || converged) break;
  }
  return it + 1;
}

// The factor s² on the noise model's covariance. The weights are that model,
// so s² = 1 while the weighted residuals' χ² is consistent with it; above
// its 99 % quantile (the data are noisier than the model, or the model is
// wrong) s² = χ² / dof. The residual variance alone is a poor estimate with
// the few degrees of freedom of push + lateral + spin (1 per mouse: with 4
// mice χ²₄ / 4 spans 0.12–2.8 at 95 %): measured over 20 seeds of the
// issue-3 setup, the θ errors were 1.23 of the σ it gave, 1.01 of this one.
double variance_factor(double chi2, double dof) {
  if (dof < 1.0) return 1.0;
  // Wilson–Hilferty: χ²_p(k) ≈ k·(1 − 2/(9k) + z_p·√(2/(9k)))³, z_0.99 = 2.326.
  const double a = 2.0 / (9.0 * dof);
  const double q99 = dof * std::pow(1.0 - a + 2.326 * std::sqrt(a), 3.0);
  return chi2 > q99 ? chi2 / dof : 1.0;
}

// 1σ from s² · (JᵀJ)⁻¹ (J of the weighted residuals), s² from variance_factor().
std::vector<MouseSigma> uncertainties(const Problem& problem, const Eigen::VectorXd& p,
                                      bool& singular) {
  Eigen::VectorXd r;
  problem.residuals(p, r);
  const Eigen::MatrixXd jac = problem.jacobian(p);
  const Eigen::MatrixXd a = jac.transpose() * jac;
  const auto dof = static_cast<double>(problem.residual_count() - problem.parameter_count()) -
                   static_cast<double>(problem.eliminated_count());
  const double s2 = variance_factor(r.squaredNorm(), dof);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  singular = !lu.isInvertible();
  const Eigen::MatrixXd cov = singular ? Eigen::MatrixXd::Constant(a.rows(), a.cols(), NAN)
                                       : Eigen::MatrixXd(s2 * lu.inverse());
  std::vector<MouseSigma> out(problem.mouse_count());
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto sd = [&](int k) {
      const Eigen::Index j = problem.index(i, k);
      return std::sqrt(std::max(0.0, cov(j, j)));
    };
    // c = c_ref / u  ⇒  σ_c = c_ref · σ_u / u².
    auto sd_c = [&](int k) {
      const double u = p[problem.index(i, k)];
      return problem.c_ref(i) * sd(k) / (u * u);
    };
    out[i] = MouseSigma{sd(0), Vec2{sd(1), sd(2)}, Vec2{sd_c(3), sd_c(4)}};
  }
  return out;
}

// Tracks a push with the solved mice and warns when it was not straight.
void check_straight(const CalibrationInput& in, const Maneuver& m, const std::vector<MouseModel>& mice,
                    const std::vector<bool>& active, Warnings& warn) {
  std::vector<Vec2> pos, disp;
  for (std::size_t i = 0; i < mice.size(); ++i)
    if (active[i]) pos.push_back(mice[i].position_m);
  if (pos.size() < 2) return;
  disp.resize(pos.size());
  Pose2 pose;
  double max_heading = 0.0, max_offset = 0.0;
  for (const auto& step : m.steps) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < mice.size(); ++i) {
      if (!active[i]) continue;
      disp[n++] = mice[i].displacement_m(step[i].dx, step[i].dy);
    }
    pose = integrate_se2(pose, fit_twist(pos.data(), disp.data(), nullptr, n));
    max_heading = std::max(max_heading, std::abs(pose.phi_rad));
    max_offset = std::max(max_offset, std::abs(m.kind == ManeuverKind::forward ? pose.y_m : pose.x_m));
  }
  (void)in;
  const double offset_limit = std::max(kCrookedOffsetM, kCrookedOffsetFraction * std::abs(m.distance_m));
  if (max_heading > kCrookedHeadingRad || max_offset > offset_limit)
    warn(Code::crooked_push, m.kind,
         m.origin + ": the " + to_string(m.kind) + " was not straight: the robot turned up to " +
         fmt("%.2f", max_heading / kDeg) + " deg and left the line by up to " +
         fmt("%.1f", max_offset * 1e3) + " mm; the calibration assumes a straight push, so push it again along a ruler");
}

}  // namespace

const char* to_string(CalibrationMethod method) noexcept {
  return method == CalibrationMethod::paper ? "paper" : "joint";
}

Result<CalibrationMethod> parse_calibration_method(const std::string& name) {
  if (name == "joint") return CalibrationMethod::joint;
  if (name == "paper") return CalibrationMethod::paper;
  return Error{Errc::invalid_argument, "unknown calibration method '" + name + "' (joint or paper)"};
}

std::vector<CalibrationIssue> maneuver_tracking_issues(const CalibrationInput& in, const Maneuver& m) {
  std::vector<CalibrationIssue> out;
  for (const calib::TrackingFault& f : calib::tracking_faults(in, m))
    out.push_back(fault_issue(f, Code::lifted_mouse, Code::over_speed_mouse, m.kind,
                              f.what + "; this " + to_string(m.kind) + " is not used: " + f.remedy +
                                  ", then record it again"));
  return out;
}

std::optional<CalibrationIssue> check_calibration_input(const CalibrationInput& in) {
  if (auto shape = check_shape(in)) return shape;
  const Rejections rejected(in);
  // A mouse silent throughout the push says more than its silences do.
  if (auto silent = check_forward_counts(in, rejected)) return silent;
  return check_required(in, rejected);
}

Result<CalibrationResult> solve_calibration(const CalibrationInput& in, CalibrationMethod method) {
  if (auto refused = check_calibration_input(in)) return Error{Errc::invalid_argument, std::move(refused->message)};
  const std::size_t k = in.mice.size();
  CalibrationResult result;
  result.method = method;
  Warnings warn(result.warnings);
  const Rejections rejected(in);
  const Maneuver& forward = first(in, rejected, ManeuverKind::forward);
  const Maneuver& spin = first(in, rejected, ManeuverKind::spin);

  const std::vector<MouseModel> start = calib::paper_solution(forward, spin);

  // Silent mice elsewhere: left out of lateral pushes and drives; kept in a
  // spin (a sensor at the centre of rotation legitimately barely moves).
  std::vector<std::vector<bool>> active(in.maneuvers.size(), std::vector<bool>(k, true));
  for (std::size_t j = 0; j < in.maneuvers.size(); ++j) {
    if (rejected.usable(j)) continue;
    active[j].assign(k, false);
    for (CalibrationIssue& issue : maneuver_tracking_issues(in, in.maneuvers[j]))
      warn(issue.code, issue.maneuver, std::move(issue.message), issue.mouse, issue.at_s);
  }
  for (std::size_t j = 0; j < in.maneuvers.size(); ++j) {
    const Maneuver& m = in.maneuvers[j];
    if (m.kind == ManeuverKind::forward || !rejected.usable(j)) continue;
    std::vector<double> path(k);
    for (std::size_t i = 0; i < k; ++i) path[i] = m.path_counts[i] / start[i].counts_per_m.x;
    for (std::size_t i = 0; i < k; ++i) {
      std::vector<double> others;
      for (std::size_t o = 0; o < k; ++o)
        if (o != i) others.push_back(path[o]);
      if (others.empty() || path[i] >= kSilentFraction * median(others) || median(others) < 0.01) continue;
      if (m.kind == ManeuverKind::spin) {
        warn(Code::mouse_at_spin_centre, m.kind,
             m.origin + ": " + mouse_name(in, i) + " barely moved during the spin (" +
             fmt("%.1f", path[i] * 1e3) + " mm): it is at the centre of rotation, or it was lifted");
      } else {
        active[j][i] = false;
        warn(Code::silent_mouse, m.kind,
             m.origin + ": " + mouse_name(in, i) + " was silent during the " + to_string(m.kind) +
             " (lifted? unplugged?); its counts there are not used");
      }
    }
  }

  bool has_lateral = false;
  for (std::size_t j = 0; j < in.maneuvers.size(); ++j)
    has_lateral = has_lateral || (in.maneuvers[j].kind == ManeuverKind::lateral && rejected.usable(j));
  std::vector<MouseModel> mice = start;
  bool singular = false;
  if (method == CalibrationMethod::paper) {
    result.axes_tied = true;
    // Uncertainty of the exactly determined push + spin system.
    const std::vector<Maneuver> used{forward, spin};
    std::vector<std::vector<bool>> used_active(2, std::vector<bool>(k, true));
    const Problem problem(used, used_active, mice, /*tied=*/false, kAxisRatioSigma);
    result.sigma = uncertainties(problem, problem.pack(mice), singular);
    const Problem all(in.maneuvers, active, mice, /*tied=*/true);
    result.residuals = all.maneuver_residuals(mice);
  } else {
    result.axes_tied = !has_lateral;
    if (result.axes_tied)
      warn(Code::axes_tied, ManeuverKind::lateral,
           "no lateral push: c_x = c_y is enforced for every mouse, because a common stretch of the robot's "
           "lateral axis is (nearly) invisible to a robot that never moves sideways (docs/design.md#why-a-lateral-push); "
           "record a sideways (lateral) push to fit both axes");
    const Problem problem(in.maneuvers, active, start, result.axes_tied);
    Eigen::VectorXd p = problem.pack(start);
    result.iterations = levenberg_marquardt(problem, p);
    problem.unpack(p, mice);
    if (result.axes_tied) {
      const Problem open_axes(in.maneuvers, active, mice, /*tied=*/false, kAxisRatioSigma);
      result.sigma = uncertainties(open_axes, open_axes.pack(mice), singular);
    } else {
      result.sigma = uncertainties(problem, p, singular);
    }
    result.residuals = problem.maneuver_residuals(mice);
  }
  for (MouseModel& m : mice) m.theta_rad = wrap_angle(m.theta_rad);
  if (singular)
    warn(Code::undetermined, std::nullopt,
         "some parameters are not determined by these maneuvers; their uncertainty is unknown (NaN)");

  for (std::size_t i = 0; i < k; ++i) mice[i].device = in.mice[i];
  result.calibration.surface = in.surface;
  result.calibration.mice = mice;

  // Layout and geometry warnings.
  if (k == 1)
    warn(Code::one_mouse, std::nullopt,
         "only 1 mouse: the robot's rotation cannot be measured while tracking; mount at least 2 (3 to detect faults)");
  if (k == 2)
    warn(Code::two_mice, std::nullopt,
         "2 mice: a scale error of one mouse is indistinguishable from yaw, so a faulty mouse cannot be "
         "detected; mount a third mouse");
  if (k >= 3) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const MouseModel& m : mice) mean += Eigen::Vector2d(m.position_m.x, m.position_m.y);
    mean /= double(k);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const MouseModel& m : mice) {
      const Eigen::Vector2d a = Eigen::Vector2d(m.position_m.x, m.position_m.y) - mean;
      scatter += a * a.transpose();
    }
    const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues();
    if (ev[1] > 0 && std::sqrt(std::max(0.0, ev[0]) / ev[1]) < kCollinearRatio)
      warn(Code::collinear_mice, std::nullopt,
           "the mice are (nearly) on one line: outliers along that line cannot be told from rotation; "
           "spread the mice over the robot's underside");
  }
  for (std::size_t j = 0; j < in.maneuvers.size(); ++j) result.residuals[j].used = rejected.usable(j);
  for (std::size_t j = 0; j < in.maneuvers.size(); ++j) {
    const Maneuver& m = in.maneuvers[j];
    if (!rejected.usable(j)) continue;
    if (m.kind == ManeuverKind::forward || m.kind == ManeuverKind::lateral)
      check_straight(in, m, mice, active[j], warn);
    // A spin's own counts cannot tell N: scaling every position by s and Ω
    // by 1/s fits it (and any drive) equally well; nor can a push's tell its
    // length. Both are taken on trust unless a known resolution disagrees.
    if (auto typed = check_typed_value(in, m)) warn(typed->code, typed->maneuver, std::move(typed->message));
  }
  for (std::size_t i = 0; i < k && i < in.mouse_dpi.size(); ++i) {
    if (!in.mouse_dpi[i] || *in.mouse_dpi[i] <= 0) continue;
    const double nominal = *in.mouse_dpi[i] / 0.0254;  // counts per metre
    const double fitted = 0.5 * (mice[i].counts_per_m.x + mice[i].counts_per_m.y);
    if (std::abs(fitted / nominal - 1.0) > kDpiMismatchFraction)
      // The resolution is the forward push's counts over its measured length,
      // so that length (a wrong unit, a typo) is the first thing to check.
      warn(Code::dpi_mismatch, ManeuverKind::forward,
           mouse_name(in, i) + ": fitted resolution " + fmt("%.0f", fitted) + " counts/m is " +
           fmt("%.0f", 100.0 * (fitted / nominal - 1.0)) + " % off udev's MOUSE_DPI (" +
           std::to_string(*in.mouse_dpi[i]) + " dpi = " + fmt("%.0f", nominal) +
           " counts/m); check the measured push distance (in metres) and the push");
  }
  return result;
}

std::vector<MouseDifference> compare_calibrations(const Calibration& now, const Calibration& before) {
  std::vector<MouseDifference> out;
  std::vector<bool> taken(before.mice.size(), false);
  std::vector<int> match(now.mice.size(), -1);
  for (std::size_t i = 0; i < now.mice.size(); ++i)
    for (std::size_t j = 0; j < before.mice.size(); ++j)
      if (!taken[j] && !now.mice[i].device.port.empty() && now.mice[i].device.port == before.mice[j].device.port) {
        match[i] = static_cast<int>(j);
        taken[j] = true;
        break;
      }
  for (std::size_t i = 0; i < now.mice.size(); ++i) {
    if (match[i] >= 0) continue;
    for (std::size_t j = 0; j < before.mice.size(); ++j)
      if (!taken[j] && (now.mice[i].device.port.empty() || before.mice[j].device.port.empty())) {
        match[i] = static_cast<int>(j);
        taken[j] = true;
        break;
      }
  }
  for (std::size_t i = 0; i < now.mice.size(); ++i) {
    MouseDifference d;
    d.mouse = i;
    d.previous = match[i];
    if (match[i] >= 0) {
      const MouseModel& a = now.mice[i];
      const MouseModel& b = before.mice[static_cast<std::size_t>(match[i])];
      d.theta_rad = wrap_angle(a.theta_rad - b.theta_rad);
      d.position_m = Vec2{a.position_m.x - b.position_m.x, a.position_m.y - b.position_m.y};
      d.counts_per_m_rel = Vec2{a.counts_per_m.x / b.counts_per_m.x - 1.0, a.counts_per_m.y / b.counts_per_m.y - 1.0};
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace odomice
