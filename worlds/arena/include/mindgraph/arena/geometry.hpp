#pragma once
// The arena's plane geometry: points, the two obstacle shapes (axis-aligned rectangles and
// circles), and the two queries the world needs, each exact and without allocation:
//
//   sweep: how far a disc of radius r (the robot) moves along a segment before it touches
//          a shape (a shape grown by r: a rounded rectangle, a larger circle), so that no
//          speed can carry it through a wall or an obstacle (no tunnelling);
//   cast:  how far a ray travels before it meets a shape (the proximity sensors).
//
// Both return a fraction t in [0, 1] of the segment (1: nothing in the way).
#include <algorithm>
#include <cmath>
#include <limits>

namespace mindgraph::arena {

struct Vec2 {
  double x = 0;
  double y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double length(Vec2 a) { return std::sqrt(dot(a, a)); }

/// An obstacle: a rectangle [x0, x1] x [y0, y1] or a circle (center, radius).
struct Shape {
  enum class Kind { Rect, Circle } kind = Kind::Rect;
  Vec2 lo;       // Rect: the lower corner; Circle: the center
  Vec2 hi;       // Rect: the upper corner
  double r = 0;  // Circle: the radius
};

/// The first t in [0, 1] at which p + t d lies within `radius` of the circle's center
/// (distance <= c.r + radius); 1 when never. A start already inside or touching that is
/// moving inwards gives 0; moving outwards, 1 (a body touching a shape can leave it).
inline double sweep_circle(Vec2 p, Vec2 d, Vec2 center, double radius);

/// The same for the rectangle grown by `radius` (rounded corners: the Minkowski sum of the
/// rectangle and a disc).
inline double sweep_rect(Vec2 p, Vec2 d, Vec2 lo, Vec2 hi, double radius);

/// The disc of radius `radius` moving along p + t d against `shape`.
inline double sweep(Vec2 p, Vec2 d, const Shape& shape, double radius);

/// The disc inside the walls [0, w] x [0, h]: the largest t in [0, 1] that keeps its
/// center within [radius, w - radius] x [radius, h - radius] (p is inside).
inline double sweep_walls(Vec2 p, Vec2 d, double w, double h, double radius);

/// Whether a disc of radius `radius` at p overlaps `shape` (touching excluded).
inline bool overlaps(Vec2 p, const Shape& shape, double radius);

// --- definitions (inline: called per ray and per step) ------------------------------

namespace detail {

// The first t in [0, 1] at which p + t d enters the box [lo, hi]; 1 when it does not.
// p is outside the box (the callers handle a start inside).
inline double enter_box(Vec2 p, Vec2 d, Vec2 lo, Vec2 hi) {
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  const double ps[2] = {p.x, p.y}, ds[2] = {d.x, d.y}, los[2] = {lo.x, lo.y}, his[2] = {hi.x, hi.y};
  for (int i = 0; i < 2; ++i) {
    if (ds[i] == 0.0) {
      if (ps[i] < los[i] || ps[i] > his[i]) return 1.0;
      continue;
    }
    double a = (los[i] - ps[i]) / ds[i];
    double b = (his[i] - ps[i]) / ds[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t1 < t0 || t0 < 0.0 || t0 > 1.0) return 1.0;
  return t0;
}

// The point of the box [lo, hi] closest to p.
inline Vec2 closest_in_box(Vec2 p, Vec2 lo, Vec2 hi) {
  return {std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y)};
}

}  // namespace detail

inline double sweep_circle(Vec2 p, Vec2 d, Vec2 center, double radius) {
  const Vec2 m = p - center;
  const double b = dot(m, d);
  const double c = dot(m, m) - radius * radius;
  if (c <= 0.0) return b < 0.0 ? 0.0 : 1.0;  // inside or touching: only leaving is free
  const double a = dot(d, d);
  if (a == 0.0 || b >= 0.0) return 1.0;  // not moving, or moving away
  const double disc = b * b - a * c;
  if (disc < 0.0) return 1.0;
  const double t = (-b - std::sqrt(disc)) / a;
  return t <= 1.0 ? std::max(t, 0.0) : 1.0;
}

inline double sweep_rect(Vec2 p, Vec2 d, Vec2 lo, Vec2 hi, double radius) {
  // A start within `radius` of the rectangle: only a move away from it is free.
  const Vec2 q = detail::closest_in_box(p, lo, hi);
  Vec2 out = p - q;
  if (dot(out, out) <= radius * radius) {
    if (out.x == 0.0 && out.y == 0.0) {  // inside the rectangle itself: the nearest face's normal
      const double dl = p.x - lo.x, dr = hi.x - p.x, db = p.y - lo.y, dt = hi.y - p.y;
      const double m = std::min({dl, dr, db, dt});
      out = m == dl ? Vec2{-1, 0} : m == dr ? Vec2{1, 0} : m == db ? Vec2{0, -1} : Vec2{0, 1};
    }
    return dot(out, d) < 0.0 ? 0.0 : 1.0;
  }
  double t = detail::enter_box(p, d, {lo.x - radius, lo.y}, {hi.x + radius, hi.y});
  t = std::min(t, detail::enter_box(p, d, {lo.x, lo.y - radius}, {hi.x, hi.y + radius}));
  if (radius > 0.0) {
    t = std::min(t, sweep_circle(p, d, lo, radius));
    t = std::min(t, sweep_circle(p, d, hi, radius));
    t = std::min(t, sweep_circle(p, d, {lo.x, hi.y}, radius));
    t = std::min(t, sweep_circle(p, d, {hi.x, lo.y}, radius));
  }
  return t;
}

inline double sweep(Vec2 p, Vec2 d, const Shape& shape, double radius) {
  return shape.kind == Shape::Kind::Circle ? sweep_circle(p, d, shape.lo, shape.r + radius)
                                           : sweep_rect(p, d, shape.lo, shape.hi, radius);
}

inline double sweep_walls(Vec2 p, Vec2 d, double w, double h, double radius) {
  double t = 1.0;
  if (d.x > 0.0) t = std::min(t, (w - radius - p.x) / d.x);
  if (d.x < 0.0) t = std::min(t, (radius - p.x) / d.x);
  if (d.y > 0.0) t = std::min(t, (h - radius - p.y) / d.y);
  if (d.y < 0.0) t = std::min(t, (radius - p.y) / d.y);
  return std::max(t, 0.0);
}

inline bool overlaps(Vec2 p, const Shape& shape, double radius) {
  if (shape.kind == Shape::Kind::Circle) {
    const Vec2 m = p - shape.lo;
    const double r = shape.r + radius;
    return dot(m, m) < r * r;
  }
  const Vec2 m = p - detail::closest_in_box(p, shape.lo, shape.hi);
  const bool inside = p.x > shape.lo.x && p.x < shape.hi.x && p.y > shape.lo.y && p.y < shape.hi.y;
  return inside || dot(m, m) < radius * radius;
}

}  // namespace mindgraph::arena
