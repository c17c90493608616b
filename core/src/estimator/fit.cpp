// SPDX-License-Identifier: MIT
// The two per-step fits (docs/design.md#the-twist-fit): the linear twist fit and the paper's
// Lu–Milios point-pair fit. Both closed form, O(k), no allocation.
#include <cmath>
#include <string>

#include "odomice/estimator.hpp"

namespace odomice {

const char* to_string(Method method) noexcept {
  switch (method) {
    case Method::twist: return "twist";
    case Method::paper: return "paper";
  }
  return "unknown";
}

Result<Method> parse_method(std::string_view text) {
  for (Method m : {Method::twist, Method::paper})
    if (text == to_string(m)) return m;
  return Error{Errc::invalid_argument,
               "method '" + std::string(text) + "': expected twist or paper"};
}

const char* to_string(MouseHealth health) noexcept {
  switch (health) {
    case MouseHealth::ok: return "ok";
    case MouseHealth::outlier: return "outlier";
    case MouseHealth::silent: return "silent";
    case MouseHealth::dropped: return "dropped";
    case MouseHealth::removed: return "removed";
    case MouseHealth::saturated: return "saturated";
    case MouseHealth::noisy: return "noisy";
  }
  return "unknown";
}

const char* explain(MouseHealth health) noexcept {
  switch (health) {
    case MouseHealth::ok: return "agrees with the other mice";
    case MouseHealth::outlier:
      return "disagrees with the other mice in this step and is left out of it";
    case MouseHealth::silent:
      return "sends no counts while the other mice say it moved: lifted off the surface "
             "(a seam, a bump, too high) or stuck";
    case MouseHealth::dropped:
      return "the kernel dropped some of its events; its counts around them are left out";
    case MouseHealth::removed: return "unplugged";
    case MouseHealth::saturated:
      return "its sensor moves faster than it can track (its max_speed_mps): it under-reads "
             "or loses track, and is left out until the robot slows down";
    case MouseHealth::noisy:
      return "its counts stay much noisier than the other mice's (sensor too high, a bent "
             "mount, a poor surface) and are left out";
  }
  return "unknown state";
}

StepTwist fit_twist(const Vec2* m, const Vec2* d, const double* w, std::size_t k) noexcept {
  // Weighted means first: the centred sums below are then well conditioned
  // (no |m|² − k·m̄² cancellation).
  double sw = 0.0, mx = 0.0, my = 0.0, dx = 0.0, dy = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double wi = w ? w[i] : 1.0;
    sw += wi;
    mx += wi * m[i].x;
    my += wi * m[i].y;
    dx += wi * d[i].x;
    dy += wi * d[i].y;
  }
  if (!(sw > 0.0)) return {};
  mx /= sw;
  my /= sw;
  dx /= sw;
  dy /= sw;
  // Ω = Σ w (a × e) / Σ w |a|²: the normal equation of Σ w |e − Ω J a|².
  double saa = 0.0, sae = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double wi = w ? w[i] : 1.0;
    const double ax = m[i].x - mx, ay = m[i].y - my;
    const double ex = d[i].x - dx, ey = d[i].y - dy;
    saa += wi * (ax * ax + ay * ay);
    sae += wi * (ax * ey - ay * ex);
  }
  // Positions closer than ~1 nm to their mean carry no rotation information.
  const double omega = saa > 1e-18 * sw ? sae / saa : 0.0;
  // V = d̄ − Ω·J·m̄, J·m̄ = (−m̄y, m̄x).
  return StepTwist{dx + omega * my, dy - omega * mx, omega};
}

RigidTransform2 fit_point_pairs(const Vec2* p, const Vec2* q, std::size_t k) noexcept {
  if (k == 0) return {};
  double px = 0.0, py = 0.0, qx = 0.0, qy = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    px += p[i].x;
    py += p[i].y;
    qx += q[i].x;
    qy += q[i].y;
  }
  const double inv_k = 1.0 / static_cast<double>(k);
  px *= inv_k;
  py *= inv_k;
  qx *= inv_k;
  qy *= inv_k;
  // Paper Eq. 4–5 with its index typos fixed: every S pairs the centred
  // P coordinate with the centred Q coordinate it names.
  double s_cross = 0.0, s_dot = 0.0;  // S_xy' − S_yx',  S_xx' + S_yy'
  for (std::size_t i = 0; i < k; ++i) {
    const double ax = p[i].x - px, ay = p[i].y - py;
    const double bx = q[i].x - qx, by = q[i].y - qy;
    s_cross += ax * by - ay * bx;
    s_dot += ax * bx + ay * by;
  }
  // atan2 (not the printed arctan of a ratio) keeps the quadrant; k = 1
  // gives atan2(0, 0) = 0.
  const double omega = std::atan2(s_cross, s_dot);
  const double c = std::cos(omega), s = std::sin(omega);
  return RigidTransform2{omega, Vec2{qx - (c * px - s * py), qy - (s * px + c * py)}};
}

}  // namespace odomice
