#include "render/layers.h"

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

namespace sgrl::tools {

Color distanceColor(double distance, double maxDistance) {
  const double fraction = maxDistance > 0.0 ? std::clamp(distance / maxDistance, 0.0, 1.0) : 1.0;
  const auto grey =
      static_cast<std::uint8_t>(std::lround(palette::kDistanceMinGrey + (255 - palette::kDistanceMinGrey) * fraction));
  return {grey, grey, grey, 255};
}

double defaultLineWidth(const Canvas& canvas) {
  const int longSide = std::max(canvas.image().width(), canvas.image().height());
  // At least 2 px so that a line along a pixel boundary still has fully covered pixels.
  return std::clamp(longSide / 450.0, 2.0, 4.0);
}

void drawGridLayer(Canvas& canvas, const Grid& grid) {
  canvas.fillCells(grid, [&](int x, int y) { return grid.blocked(x, y) ? palette::kBlocked : palette::kFree; });
}

void drawDistanceLayer(Canvas& canvas, const Grid& grid, std::span<const double> distances) {
  if (distances.size() < grid.cellCount()) return;
  double maxDistance = 0.0;
  for (double d : distances.first(grid.cellCount()))
    if (std::isfinite(d)) maxDistance = std::max(maxDistance, d);
  canvas.fillCells(grid, [&](int x, int y) {
    return grid.blocked(x, y) ? palette::kBlocked : distanceColor(distances[grid.index(x, y)], maxDistance);
  });
}

void drawAlertLayer(Canvas& canvas, const Grid& obstacles, const Grid& planning) {
  if (obstacles.width() != planning.width() || obstacles.height() != planning.height()) return;
  canvas.fillCells(obstacles, [&](int x, int y) {
    if (obstacles.blocked(x, y)) return palette::kBlocked;
    return planning.blocked(x, y) ? palette::kAlert : palette::kFree;
  });
}

void drawCellLinesLayer(Canvas& canvas, const Grid& grid) {
  const double savedWidth = canvas.strokeWidth();
  canvas.setStrokeWidth(1.0);
  const Vec2 lo = grid.origin();
  const Vec2 hi{lo.x + grid.worldSize().x, lo.y + grid.worldSize().y};
  for (int x = 0; x <= grid.width(); ++x) {
    const double wx = lo.x + x * grid.cellSize();
    canvas.drawSegment({wx, lo.y}, {wx, hi.y}, palette::kCellLine);
  }
  for (int y = 0; y <= grid.height(); ++y) {
    const double wy = lo.y + y * grid.cellSize();
    canvas.drawSegment({lo.x, wy}, {hi.x, wy}, palette::kCellLine);
  }
  canvas.setStrokeWidth(savedWidth);
}

void drawSubgoalLayer(Canvas& canvas, const Grid& grid, std::span<const Cell> subgoals) {
  for (Cell cell : subgoals) drawCell(canvas, grid, cell, palette::kSubgoal);
}

void drawEdgeLayer(Canvas& canvas, const Grid& grid, std::span<const CellEdge> edges) {
  const double savedWidth = canvas.strokeWidth();
  canvas.setStrokeWidth(std::max(2.0, 0.7 * defaultLineWidth(canvas)));
  for (const CellEdge& edge : edges)
    canvas.drawSegment(grid.cellCenter(edge.a.x, edge.a.y), grid.cellCenter(edge.b.x, edge.b.y), palette::kEdge);
  canvas.setStrokeWidth(savedWidth);
}

void drawPathLayer(Canvas& canvas, std::span<const Vec2> points) {
  const double savedWidth = canvas.strokeWidth();
  canvas.setStrokeWidth(defaultLineWidth(canvas));
  drawPolyline(canvas, points, palette::kPath);
  canvas.setStrokeWidth(savedWidth);
}

void drawTrajectoryLayer(Canvas& canvas, std::span<const Vec2> points) {
  if (points.empty()) return;
  const double savedWidth = canvas.strokeWidth();
  const double width = defaultLineWidth(canvas);
  canvas.setStrokeWidth(width);
  drawPolyline(canvas, points, palette::kTrajectory);
  // Markers are sized in pixels so they stay visible at any map scale.
  const double markerPixels = 3.0 * width;
  const double markerWorld = markerPixels / canvas.pixelsPerUnit();
  canvas.drawCircle(points.front(), markerWorld, palette::kStart, true);
  // Finish line: across the direction of the last non-degenerate step.
  const Vec2 end = points.back();
  Vec2 direction{1.0, 0.0};
  for (std::size_t i = points.size(); i-- > 1;) {
    const double dx = points[i].x - points[i - 1].x;
    const double dy = points[i].y - points[i - 1].y;
    const double length = std::hypot(dx, dy);
    if (length > 0.0) {
      direction = {dx / length, dy / length};
      break;
    }
  }
  const Vec2 across{-direction.y * markerWorld, direction.x * markerWorld};
  canvas.setStrokeWidth(1.5 * width);
  canvas.drawSegment({end.x - across.x, end.y - across.y}, {end.x + across.x, end.y + across.y}, palette::kFinish);
  canvas.setStrokeWidth(savedWidth);
}

namespace {

// A shape's outline in world units, at its placement (local frame rotated, then moved).
std::vector<Vec2> placedOutline(const PlacedObstacle& obstacle) {
  std::vector<Vec2> local;
  if (const auto* box = std::get_if<BoxShape>(&obstacle.shape)) {
    local = {{-box->halfWidth, -box->halfHeight},
             {box->halfWidth, -box->halfHeight},
             {box->halfWidth, box->halfHeight},
             {-box->halfWidth, box->halfHeight}};
  } else if (const auto* polygon = std::get_if<PolygonShape>(&obstacle.shape)) {
    local = polygon->vertices;
  }
  const double c = std::cos(obstacle.placement.angle), s = std::sin(obstacle.placement.angle);
  const Vec2 at = obstacle.placement.position;
  for (Vec2& p : local) p = {at.x + (c * p.x - s * p.y), at.y + (s * p.x + c * p.y)};
  return local;
}

}  // namespace

void drawObstacleLayer(Canvas& canvas, std::span<const PlacedObstacle> obstacles) {
  for (const PlacedObstacle& obstacle : obstacles) {
    if (const auto* circle = std::get_if<CircleShape>(&obstacle.shape)) {
      canvas.drawCircle(obstacle.placement.position, circle->radius, palette::kObstacle, true);
      continue;
    }
    const std::vector<Vec2> outline = placedOutline(obstacle);
    canvas.drawPolygon(outline, palette::kObstacle, true);
  }
}

void drawGoalLayer(Canvas& canvas, std::span<const Vec2> goals) {
  const double savedWidth = canvas.strokeWidth();
  const double width = defaultLineWidth(canvas);
  canvas.setStrokeWidth(width);
  const double radius = 3.0 * width / canvas.pixelsPerUnit();
  for (Vec2 goal : goals) canvas.drawCircle(goal, radius, palette::kGoal, false);
  canvas.setStrokeWidth(savedWidth);
}

}  // namespace sgrl::tools
