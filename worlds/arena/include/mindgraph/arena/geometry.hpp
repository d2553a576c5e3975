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
#include <cmath>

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
double sweep_circle(Vec2 p, Vec2 d, Vec2 center, double radius);

/// The same for the rectangle grown by `radius` (rounded corners: the Minkowski sum of the
/// rectangle and a disc).
double sweep_rect(Vec2 p, Vec2 d, Vec2 lo, Vec2 hi, double radius);

/// The disc of radius `radius` moving along p + t d against `shape`.
double sweep(Vec2 p, Vec2 d, const Shape& shape, double radius);

/// The disc inside the walls [0, w] x [0, h]: the largest t in [0, 1] that keeps its
/// center within [radius, w - radius] x [radius, h - radius] (p is inside).
double sweep_walls(Vec2 p, Vec2 d, double w, double h, double radius);

/// Whether a disc of radius `radius` at p overlaps `shape` (touching excluded).
bool overlaps(Vec2 p, const Shape& shape, double radius);

}  // namespace mindgraph::arena
