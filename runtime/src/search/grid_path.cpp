#include "sgrl/grid_path.h"

#include <algorithm>
#include <cstdlib>

#include "search/path_query.h"
#include "sgrl/octile.h"

namespace sgrl {

std::string_view toString(PathStatus status) {
  switch (status) {
    case PathStatus::Found: return "found";
    case PathStatus::StartBlocked: return "start is blocked";
    case PathStatus::GoalBlocked: return "goal is blocked";
    case PathStatus::Unreachable: return "unreachable";
  }
  return "unknown";
}

std::optional<Cell> snapToFreeCell(const Grid& grid, Cell cell, int radius) {
  if (grid.free(cell.x, cell.y)) return cell;
  std::optional<Cell> best;
  int bestSquared = radius * radius + 1;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int squared = dx * dx + dy * dy;
      if (squared < bestSquared && grid.free(cell.x + dx, cell.y + dy)) {
        bestSquared = squared;
        best = Cell{cell.x + dx, cell.y + dy};
      }
    }
  return best;
}

double waypointLength(const std::vector<Cell>& waypoints) {
  // Count moves as integers so that the sum is exact up to one final rounding.
  long long cardinal = 0, diagonal = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const long long ax = std::abs(waypoints[i].x - waypoints[i - 1].x);
    const long long ay = std::abs(waypoints[i].y - waypoints[i - 1].y);
    const long long lo = ax < ay ? ax : ay;
    diagonal += lo;
    cardinal += (ax + ay) - 2 * lo;
  }
  return static_cast<double>(cardinal) + kSqrt2 * static_cast<double>(diagonal);
}

void appendDiagonalFirstSegment(Cell a, Cell b, std::vector<Cell>& cells) {
  const int sx = b.x > a.x ? 1 : (b.x < a.x ? -1 : 0);
  const int sy = b.y > a.y ? 1 : (b.y < a.y ? -1 : 0);
  Cell c = a;
  while (c.x != b.x && c.y != b.y) {
    c.x += sx;
    c.y += sy;
    cells.push_back(c);
  }
  while (c.x != b.x) {
    c.x += sx;
    cells.push_back(c);
  }
  while (c.y != b.y) {
    c.y += sy;
    cells.push_back(c);
  }
}

std::vector<Cell> refineToCells(const std::vector<Cell>& waypoints) {
  std::vector<Cell> cells;
  if (waypoints.empty()) return cells;
  cells.push_back(waypoints.front());
  for (std::size_t i = 1; i < waypoints.size(); ++i) appendDiagonalFirstSegment(waypoints[i - 1], waypoints[i], cells);
  return cells;
}

std::optional<double> validCellPathLength(const Grid& grid, const std::vector<Cell>& cells) {
  if (cells.empty() || grid.blocked(cells[0].x, cells[0].y)) return std::nullopt;
  long long cardinal = 0, diagonal = 0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const int dx = cells[i].x - cells[i - 1].x, dy = cells[i].y - cells[i - 1].y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return std::nullopt;
    if (!moveAllowed(grid, cells[i - 1].x, cells[i - 1].y, dx, dy)) return std::nullopt;
    (dx != 0 && dy != 0) ? ++diagonal : ++cardinal;
  }
  return static_cast<double>(cardinal) + kSqrt2 * static_cast<double>(diagonal);
}

bool beginPathQuery(const Grid& grid, Cell start, Cell goal, int snapRadius, GridPath& out) {
  out.waypoints.clear();
  out.length = 0.0;
  out.start = start;
  out.goal = goal;
  out.startSnapped = out.goalSnapped = false;
  const auto snappedStart = snapToFreeCell(grid, start, std::max(snapRadius, 0));
  if (!snappedStart) {
    out.status = PathStatus::StartBlocked;
    return false;
  }
  const auto snappedGoal = snapToFreeCell(grid, goal, std::max(snapRadius, 0));
  if (!snappedGoal) {
    out.status = PathStatus::GoalBlocked;
    return false;
  }
  out.startSnapped = !(*snappedStart == start);
  out.goalSnapped = !(*snappedGoal == goal);
  out.start = *snappedStart;
  out.goal = *snappedGoal;
  return true;
}

PathStatus setDirectPath(GridPath& out) {
  out.waypoints.push_back(out.start);
  if (!(out.start == out.goal)) out.waypoints.push_back(out.goal);
  out.length = octileDistance(out.start, out.goal);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl
