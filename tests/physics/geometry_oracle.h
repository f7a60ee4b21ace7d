#pragma once
// Independent ray and distance geometry in double precision, the truth the physics,
// sensor and collision tests compare Box2D's answers against. Nothing here calls Box2D.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "sgrl/grid.h"

namespace sgrl::test {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct OrientedBox {
  Vec2 centre;
  double halfWidth, halfHeight, angle;
};
struct Circle {
  Vec2 centre;
  double radius;
};
/// Convex polygon, world coordinates, counter-clockwise.
struct ConvexPolygon {
  std::vector<Vec2> vertices;
};

inline Vec2 toLocal(const OrientedBox& box, Vec2 p) {
  const double c = std::cos(box.angle), s = std::sin(box.angle);
  const double dx = p.x - box.centre.x, dy = p.y - box.centre.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}
inline Vec2 rotate(Vec2 v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// Entry distance of the ray o + t d (|d| = 1, t >= 0) into the box; kNoHit when it
/// misses or starts inside (Box2D does not report shapes containing the start).
inline double rayBox(Vec2 o, Vec2 d, const OrientedBox& box) {
  const Vec2 lo = toLocal(box, o);
  const Vec2 ld = rotate(d, -box.angle);
  double enter = -kNoHit, exit = kNoHit;
  const double origin[2] = {lo.x, lo.y}, dir[2] = {ld.x, ld.y}, half[2] = {box.halfWidth, box.halfHeight};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(dir[axis]) < 1e-15) {
      if (std::abs(origin[axis]) > half[axis]) return kNoHit;
      continue;
    }
    double t1 = (-half[axis] - origin[axis]) / dir[axis];
    double t2 = (half[axis] - origin[axis]) / dir[axis];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
  }
  if (enter > exit || enter < 0.0) return kNoHit;
  return enter;
}

/// Axis-aligned box [min, max].
inline double rayAabb(Vec2 o, Vec2 d, Vec2 min, Vec2 max) {
  return rayBox(o, d, {{(min.x + max.x) / 2, (min.y + max.y) / 2}, (max.x - min.x) / 2, (max.y - min.y) / 2, 0.0});
}

inline double rayCircle(Vec2 o, Vec2 d, const Circle& circle) {
  const Vec2 m{o.x - circle.centre.x, o.y - circle.centre.y};
  const double b = m.x * d.x + m.y * d.y;
  const double c = m.x * m.x + m.y * m.y - circle.radius * circle.radius;
  if (c < 0.0) return kNoHit;  // starts inside
  const double disc = b * b - c;
  if (disc < 0.0) return kNoHit;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kNoHit;
}

/// Cyrus-Beck clipping against the polygon's edge half-planes.
inline double rayPolygon(Vec2 o, Vec2 d, const ConvexPolygon& polygon) {
  const auto& v = polygon.vertices;
  double enter = 0.0, exit = kNoHit;
  bool entered = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const Vec2 normal{b.y - a.y, -(b.x - a.x)};  // outward for CCW
    const double num = normal.x * (a.x - o.x) + normal.y * (a.y - o.y);
    const double den = normal.x * d.x + normal.y * d.y;
    if (std::abs(den) < 1e-15) {
      if (num < 0.0) return kNoHit;
      continue;
    }
    const double t = num / den;
    if (den < 0.0) {
      if (t > enter) {
        enter = t;
        entered = true;
      }
    } else {
      exit = std::min(exit, t);
    }
    if (exit < enter) return kNoHit;
  }
  return entered ? enter : kNoHit;
}

/// Distance from a point inside the rectangle [min, max] to its border along d.
inline double rayExitRect(Vec2 o, Vec2 d, Vec2 min, Vec2 max) {
  double t = kNoHit;
  if (d.x > 1e-15) t = std::min(t, (max.x - o.x) / d.x);
  if (d.x < -1e-15) t = std::min(t, (min.x - o.x) / d.x);
  if (d.y > 1e-15) t = std::min(t, (max.y - o.y) / d.y);
  if (d.y < -1e-15) t = std::min(t, (min.y - o.y) / d.y);
  return t;
}

/// Distance from p to the box (0 inside).
inline double pointBoxDistance(Vec2 p, const OrientedBox& box) {
  const Vec2 l = toLocal(box, p);
  const double dx = std::max(std::abs(l.x) - box.halfWidth, 0.0);
  const double dy = std::max(std::abs(l.y) - box.halfHeight, 0.0);
  return std::hypot(dx, dy);
}

inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab{b.x - a.x, b.y - a.y}, ap{p.x - a.x, p.y - a.y};
  const double t = std::clamp((ap.x * ab.x + ap.y * ab.y) / (ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
  return std::hypot(ap.x - t * ab.x, ap.y - t * ab.y);
}

/// Distance from p to the polygon (0 inside).
inline double pointPolygonDistance(Vec2 p, const ConvexPolygon& polygon) {
  const auto& v = polygon.vertices;
  bool inside = true;
  double best = kNoHit;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0.0) inside = false;
    best = std::min(best, pointSegmentDistance(p, a, b));
  }
  return inside ? 0.0 : best;
}

/// Closest ray hit against a grid's blocked cells by brute force over all cells (plus
/// the map border, since outside is blocked), from a point inside the map.
inline double rayGridBruteForce(Vec2 o, Vec2 d, const Grid& grid) {
  const double s = grid.cellSize();
  const Vec2 org = grid.origin();
  double best = rayExitRect(o, d, org, {org.x + grid.worldSize().x, org.y + grid.worldSize().y});
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.blocked(x, y))
        best =
            std::min(best, rayAabb(o, d, {org.x + x * s, org.y + y * s}, {org.x + (x + 1) * s, org.y + (y + 1) * s}));
  return best;
}

}  // namespace sgrl::test
