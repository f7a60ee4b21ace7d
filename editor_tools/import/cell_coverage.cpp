#include "import/cell_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sgrl::tools::detail {
namespace {

enum class Axis { X, Y };

double coordinate(const PlanePoint& p, Axis axis) { return axis == Axis::X ? p.x : p.y; }

// Keeps the part of the polygon with coordinate >= bound (keepAbove) or <= bound.
// Points made on the clip line get exactly `bound` on that axis, so a shape whose side
// lies on a cell border yields a zero-width sliver (area 0), not a rounding error.
std::vector<PlanePoint> clipHalfPlane(const std::vector<PlanePoint>& polygon, Axis axis, double bound, bool keepAbove) {
  std::vector<PlanePoint> out;
  if (polygon.empty()) return out;
  out.reserve(polygon.size() + 2);
  const auto inside = [&](const PlanePoint& p) {
    return keepAbove ? coordinate(p, axis) >= bound : coordinate(p, axis) <= bound;
  };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const PlanePoint& a = polygon[i];
    const PlanePoint& b = polygon[(i + 1) % polygon.size()];
    const bool aIn = inside(a), bIn = inside(b);
    if (aIn) out.push_back(a);
    if (aIn != bIn) {
      const double t = (bound - coordinate(a, axis)) / (coordinate(b, axis) - coordinate(a, axis));
      PlanePoint cut{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      (axis == Axis::X ? cut.x : cut.y) = bound;
      out.push_back(cut);
    }
  }
  return out;
}

std::vector<PlanePoint> clipSlab(const std::vector<PlanePoint>& polygon, Axis axis, double low, double high) {
  return clipHalfPlane(clipHalfPlane(polygon, axis, low, true), axis, high, false);
}

// The first and one-past-last unit cell index that [low, high] touches, clamped to
// [from, to] while still a double (coordinates far outside must not overflow a cast).
std::pair<std::int64_t, std::int64_t> cellSpan(double low, double high, std::int64_t from, std::int64_t to) {
  const double first = std::clamp(std::floor(low), static_cast<double>(from), static_cast<double>(to));
  const double last = std::clamp(std::ceil(high), static_cast<double>(from), static_cast<double>(to));
  return {static_cast<std::int64_t>(first), static_cast<std::int64_t>(last)};
}

}  // namespace

double polygonArea(const std::vector<PlanePoint>& polygon) {
  if (polygon.size() < 3) return 0.0;
  // Relative to the first vertex: small cells far from the origin keep their precision.
  const PlanePoint base = polygon.front();
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const double ax = polygon[i].x - base.x, ay = polygon[i].y - base.y;
    const double bx = polygon[i + 1].x - base.x, by = polygon[i + 1].y - base.y;
    twice += ax * by - bx * ay;
  }
  return std::abs(twice) / 2.0;
}

void forEachCoveredCell(const std::vector<PlanePoint>& polygon, const CellWindow& window,
                        const std::function<void(std::int64_t column, std::int64_t row, double area)>& visit) {
  if (polygon.size() < 3 || window.x0 >= window.x1 || window.y0 >= window.y1) return;
  double minY = std::numeric_limits<double>::infinity(), maxY = -minY;
  for (const PlanePoint& p : polygon) minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  const auto [rowFrom, rowTo] = cellSpan(minY, maxY, window.y0, window.y1);
  // One strip per row first, so each cell clips only the few vertices of its row.
  for (std::int64_t row = rowFrom; row < rowTo; ++row) {
    const std::vector<PlanePoint> strip =
        clipSlab(polygon, Axis::Y, static_cast<double>(row), static_cast<double>(row + 1));
    if (strip.size() < 3) continue;
    double minX = std::numeric_limits<double>::infinity(), maxX = -minX;
    for (const PlanePoint& p : strip) minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    const auto [columnFrom, columnTo] = cellSpan(minX, maxX, window.x0, window.x1);
    for (std::int64_t column = columnFrom; column < columnTo; ++column) {
      const double area =
          polygonArea(clipSlab(strip, Axis::X, static_cast<double>(column), static_cast<double>(column + 1)));
      if (area > 0.0) visit(column, row, std::min(area, 1.0));
    }
  }
}

}  // namespace sgrl::tools::detail
