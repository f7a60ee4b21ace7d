// Coverage of grid cells by obstacle shapes (shape_cells.h).
#include "world/shape_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/shape_validation.h"
#include "sgrl/portable_math.h"

namespace sgrl::detail {
namespace {

struct Box {
  double x0, y0, x1, y1;
};

/// The shape's vertices in world coordinates (box and polygon), counter-clockwise or not.
std::vector<Vec2> worldVertices(const std::vector<Vec2>& local, Placement placement) {
  const double c = portableCos(placement.angle), s = portableSin(placement.angle);
  std::vector<Vec2> out;
  out.reserve(local.size());
  for (const Vec2& v : local)
    out.push_back({placement.position.x + c * v.x - s * v.y, placement.position.y + s * v.x + c * v.y});
  return out;
}

/// Separating-axis test: the convex polygon and the square overlap with positive area
/// unless an axis (the square's two, or a polygon edge normal) separates them, touching
/// included.
bool polygonOverlapsSquare(const std::vector<Vec2>& polygon, const Box& square) {
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  for (const Vec2& v : polygon) {
    minX = std::min(minX, v.x), maxX = std::max(maxX, v.x);
    minY = std::min(minY, v.y), maxY = std::max(maxY, v.y);
  }
  if (maxX <= square.x0 || minX >= square.x1 || maxY <= square.y0 || minY >= square.y1) return false;
  const Vec2 corners[4] = {
      {square.x0, square.y0}, {square.x1, square.y0}, {square.x1, square.y1}, {square.x0, square.y1}};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const Vec2 normal{b.y - a.y, a.x - b.x};
    double polygonMin = std::numeric_limits<double>::infinity(), polygonMax = -polygonMin;
    for (const Vec2& v : polygon) {
      const double p = normal.x * v.x + normal.y * v.y;
      polygonMin = std::min(polygonMin, p), polygonMax = std::max(polygonMax, p);
    }
    double squareMin = std::numeric_limits<double>::infinity(), squareMax = -squareMin;
    for (const Vec2& v : corners) {
      const double p = normal.x * v.x + normal.y * v.y;
      squareMin = std::min(squareMin, p), squareMax = std::max(squareMax, p);
    }
    if (polygonMax <= squareMin || squareMax <= polygonMin) return false;
  }
  return true;
}

/// The disk's interior meets the square's interior: the nearest point of the square to
/// the centre lies strictly inside the circle.
bool circleOverlapsSquare(Vec2 centre, double radius, const Box& square) {
  const double dx = centre.x - std::clamp(centre.x, square.x0, square.x1);
  const double dy = centre.y - std::clamp(centre.y, square.y0, square.y1);
  return dx * dx + dy * dy < radius * radius;
}

template <class Overlaps>
std::vector<CellRun> scanRows(const Grid& grid, Box bounds, Overlaps&& overlaps) {
  std::vector<CellRun> runs;
  const double size = grid.cellSize();
  const Vec2 origin = grid.origin();
  const auto cellIndex = [&](double world, double originCoordinate) {
    return std::floor((world - originCoordinate) / size);
  };
  // Clamped while still double: a shape far outside the map must not overflow the casts.
  const auto first = [&](double world, double originCoordinate, int cells) {
    return static_cast<int>(std::clamp(cellIndex(world, originCoordinate), 0.0, static_cast<double>(cells)));
  };
  const auto last = [&](double world, double originCoordinate, int cells) {
    return static_cast<int>(std::clamp(cellIndex(world, originCoordinate), -1.0, static_cast<double>(cells - 1)));
  };
  const int xFrom = first(bounds.x0, origin.x, grid.width()), xTo = last(bounds.x1, origin.x, grid.width());
  const int yFrom = first(bounds.y0, origin.y, grid.height()), yTo = last(bounds.y1, origin.y, grid.height());
  for (int y = yFrom; y <= yTo; ++y) {
    CellRun run{y, 0, 0};
    bool open = false;
    for (int x = xFrom; x <= xTo; ++x) {
      const Box square{origin.x + x * size, origin.y + y * size, origin.x + (x + 1) * size, origin.y + (y + 1) * size};
      if (!overlaps(square)) continue;
      if (!open) run.x0 = x, open = true;
      run.x1 = x + 1;
    }
    if (open) runs.push_back(run);
  }
  return runs;
}

}  // namespace

std::vector<CellRun> coveredCells(const Grid& grid, const ObstacleShape& shape, Placement placement) {
  if (grid.cellCount() == 0) return {};
  if (const auto* circle = std::get_if<CircleShape>(&shape)) {
    const Vec2 c = placement.position;
    const double r = circle->radius;
    return scanRows(grid, {c.x - r, c.y - r, c.x + r, c.y + r},
                    [&](const Box& square) { return circleOverlapsSquare(c, r, square); });
  }
  const std::vector<Vec2> polygon = worldVertices(physics::localVertices(shape), placement);
  Box bounds{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& v : polygon) {
    bounds.x0 = std::min(bounds.x0, v.x), bounds.y0 = std::min(bounds.y0, v.y);
    bounds.x1 = std::max(bounds.x1, v.x), bounds.y1 = std::max(bounds.y1, v.y);
  }
  return scanRows(grid, bounds, [&](const Box& square) { return polygonOverlapsSquare(polygon, square); });
}

}  // namespace sgrl::detail
