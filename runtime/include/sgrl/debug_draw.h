#pragma once
// Debug drawing: a small interface runtime objects draw themselves through
// (in the spirit of Recast's duDebugDraw). Everything is in WORLD coordinates
// (docs/conventions.md section 1: x right, y up, world units); the implementation decides
// pixels, line widths and the y flip. The editor tools' PNG canvas implements it;
// a game can implement it on top of its own renderer.
//
// Header-only and dependency-free so that any runtime module may use it.

#include <cstddef>
#include <cstdint>

#include "sgrl/grid.h"
#include "sgrl/span.h"

namespace sgrl {

/// An 8-bit RGBA colour, not premultiplied. a = 255 is opaque, 0 invisible.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  friend constexpr bool operator==(const Color& c, const Color& d) {
    return c.r == d.r && c.g == d.g && c.b == d.b && c.a == d.a;
  }
  friend constexpr bool operator!=(const Color& c, const Color& d) { return !(c == d); }

  /// The same colour with alpha replaced by `alpha` (0..255).
  constexpr Color withAlpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};

/// Drawing primitives in world coordinates. Implementations must accept any
/// finite input (degenerate segments, zero radius, fewer than 3 polygon
/// vertices) without failing: they draw what is sensible, or nothing.
class DebugDraw {
 public:
  virtual ~DebugDraw() = default;

  /// A straight line from a to b (world units). Its on-screen width is the
  /// implementation's current stroke width.
  virtual void drawSegment(Vec2 a, Vec2 b, Color color) = 0;

  /// A circle of `radius` world units (>= 0) around `centre`; filled, or only its outline.
  virtual void drawCircle(Vec2 centre, double radius, Color color, bool filled) = 0;

  /// A closed polygon through `vertices` (world units, either winding; simple
  /// polygons only when filled). Filled, or only its outline.
  virtual void drawPolygon(Span<const Vec2> vertices, Color color, bool filled) = 0;

 protected:
  DebugDraw() = default;
  DebugDraw(const DebugDraw&) = default;
  DebugDraw& operator=(const DebugDraw&) = default;
};

/// An open polyline through `points` (world units): consecutive segments.
inline void drawPolyline(DebugDraw& draw, Span<const Vec2> points, Color color) {
  for (std::size_t i = 1; i < points.size(); ++i) draw.drawSegment(points[i - 1], points[i], color);
}

/// Fills the world square covered by `cell` of `grid` (its cell size and origin).
inline void drawCell(DebugDraw& draw, const Grid& grid, Cell cell, Color color) {
  const double s = grid.cellSize();
  const Vec2 lo{grid.origin().x + cell.x * s, grid.origin().y + cell.y * s};
  const Vec2 square[4] = {lo, {lo.x + s, lo.y}, {lo.x + s, lo.y + s}, {lo.x, lo.y + s}};
  draw.drawPolygon(square, color, true);
}

}  // namespace sgrl
