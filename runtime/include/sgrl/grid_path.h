#pragma once
// Shared vocabulary of grid path queries (grid A* and subgoal graphs): the query
// status, the result type, start/goal snapping (conventions 4.3) and an independent check
// that a cell path obeys conventions 2.

#include <optional>
#include <string_view>
#include <vector>

#include "sgrl/grid.h"

namespace sgrl {

enum class PathStatus {
  Found,         ///< waypoints hold [start, ..., goal]; length is its octile length
  StartBlocked,  ///< start blocked and no free cell within the snap radius
  GoalBlocked,   ///< goal blocked and no free cell within the snap radius
  Unreachable,   ///< start and goal are free but not connected
};

/// "found", "start is blocked", "goal is blocked", "unreachable".
std::string_view toString(PathStatus status);

/// Result of one path query. Units: cells (multiply by Grid::cellSize for world units).
struct GridPath {
  PathStatus status = PathStatus::Unreachable;
  /// Found: start, the intermediate waypoints (subgoals, or every cell for grid A*), goal.
  /// Consecutive waypoints are joined by diagonal-first h-paths (see refineToCells).
  std::vector<Cell> waypoints;
  double length = 0.0;  ///< octile length in cells of the waypoint sequence; 0 unless Found
  Cell start;           ///< start actually used (after snapping)
  Cell goal;            ///< goal actually used (after snapping)
  bool startSnapped = false;
  bool goalSnapped = false;
  bool found() const { return status == PathStatus::Found; }
};

/// Default snap radius (conventions 4.3): cells.
inline constexpr int kDefaultSnapRadius = 3;

/// cell itself when free; else the free cell nearest to it (Euclidean, in cells) with
/// distance <= radius (radius >= 0, cells); ties go to the lowest (dy, dx) in scan
/// order from the bottom-left. nullopt when there is none.
std::optional<Cell> snapToFreeCell(const Grid& grid, Cell cell, int radius);

/// Exact octile length of a waypoint sequence, summed segment by segment.
double waypointLength(const std::vector<Cell>& waypoints);

/// Appends the cells of the diagonal-first h-path from a to b (all diagonal moves
/// first, then all cardinal ones), excluding a, including b.
void appendDiagonalFirstSegment(Cell a, Cell b, std::vector<Cell>& cells);

/// Refines a waypoint sequence into the full cell path [w0, ..., wn] by joining
/// consecutive waypoints with diagonal-first h-paths (the "SSG path" of conventions 4.5).
std::vector<Cell> refineToCells(const std::vector<Cell>& waypoints);

/// Independent validity check of a cell path: every cell free, every step a single
/// 8-connected move obeying conventions 2 (no corner cutting). Returns the path length in
/// cells, or nullopt for an invalid (or empty) path.
std::optional<double> validCellPathLength(const Grid& grid, const std::vector<Cell>& cells);

}  // namespace sgrl
