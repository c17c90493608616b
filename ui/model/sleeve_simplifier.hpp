// SPDX-License-Identifier: GPL-3.0-or-later
// SleeveSimplifier: streaming polyline simplification with a bounded error
// (Zhao & Saalfeld's sleeve fitting), what CachedCurve runs on the
// PathDecimator level it draws. The level keeps a point every ~2 px
// (min-distance: it bounds spacing, not deviation), which on smooth arcs is
// 10–20× more segments than the eye needs, and stroking them is what a
// replot of an hour of path costs. Here a point is dropped while every
// point since the last kept one (the anchor) stays within `tolerance` of
// the line from the anchor: the directions still allowed form a cone that
// each point narrows by ±asin(tol / d); the first point outside it (or one
// coming back towards the anchor by more than tol) makes the previous point
// the new anchor. Every dropped point lies within √2 · tol of the segment
// between the kept points around it (tol across, tol along for a path that
// turns back). No trigonometry: the cone's edges are unit vectors.
// Deterministic and streaming: feeding a sequence in pieces keeps exactly
// the points feeding it at once keeps.
#pragma once

#include <cmath>

namespace odomice::ui {

class SleeveSimplifier {
 public:
  explicit SleeveSimplifier(double tolerance = 0.0) { reset(tolerance); }

  void reset(double tolerance) {
    tol_ = tolerance;
    started_ = false;
    pending_ = false;
  }

  // Offers the next point. Returns true when a point is kept — the first
  // one, or the previous point when this one left the sleeve — and sets
  // (kx, ky) to it.
  bool add(double x, double y, double& kx, double& ky) {
    if (!started_) {
      started_ = true;
      anchor(x, y);
      kx = x;
      ky = y;
      return true;
    }
    if (fits(x, y)) {
      take(x, y);
      return false;
    }
    // (x, y) is outside: the last point that fitted is kept and anchors the next sleeve.
    kx = px_;
    ky = py_;
    anchor(px_, py_);
    take(x, y);  // within tol of a new anchor's line by construction (the cone is open)
    return true;
  }

  // The last point offered when it is not kept yet (the provisional end).
  bool pending(double& x, double& y) const {
    x = px_;
    y = py_;
    return pending_;
  }

 private:
  void anchor(double x, double y) {
    ax_ = x;
    ay_ = y;
    px_ = x;
    py_ = y;
    cone_ = false;
    pending_ = false;
    max_d_ = 0.0;
  }

  bool fits(double x, double y) const {
    const double dx = x - ax_, dy = y - ay_;
    const double d = std::hypot(dx, dy);
    if (d + tol_ < max_d_) return false;  // came back towards the anchor
    if (!cone_ || d <= tol_) return true;
    // Inside the cone: right edge → v → left edge counter-clockwise.
    return rx_ * dy - ry_ * dx >= 0.0 && dx * ly_ - dy * lx_ >= 0.0;
  }

  void take(double x, double y) {
    const double dx = x - ax_, dy = y - ay_;
    const double d = std::hypot(dx, dy);
    px_ = x;
    py_ = y;
    pending_ = true;
    if (d > max_d_) max_d_ = d;
    if (d <= tol_) return;  // any line from the anchor passes within tol
    // This point's own cone: its direction ± asin(tol / d).
    const double ux = dx / d, uy = dy / d;
    const double s = tol_ / d, c = std::sqrt(1.0 - s * s);
    const double lx = ux * c - uy * s, ly = ux * s + uy * c;   // rotated +half
    const double rx = ux * c + uy * s, ry = -ux * s + uy * c;  // rotated −half
    if (!cone_) {
      lx_ = lx;
      ly_ = ly;
      rx_ = rx;
      ry_ = ry;
      cone_ = true;
      return;
    }
    // Intersect: the tighter edge on each side (both cones hold v).
    if (lx * ly_ - ly * lx_ > 0.0) {  // the old left edge is counter-clockwise of the new one
      lx_ = lx;
      ly_ = ly;
    }
    if (rx_ * ry - ry_ * rx > 0.0) {  // the new right edge is counter-clockwise of the old one
      rx_ = rx;
      ry_ = ry;
    }
  }

  double tol_ = 0.0;
  bool started_ = false, pending_ = false, cone_ = false;
  double ax_ = 0.0, ay_ = 0.0, px_ = 0.0, py_ = 0.0, max_d_ = 0.0;
  double lx_ = 0.0, ly_ = 0.0, rx_ = 0.0, ry_ = 0.0;  // the cone's left / right edges (unit vectors)
};

}  // namespace odomice::ui
