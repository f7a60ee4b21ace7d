#pragma once
// The grid cells a run-time obstacle covers, for writing it into planning (NavWorld's
// ObstaclePlanning::Repair). Private to the world module.
//
// Coverage rule: a cell is covered when the shape's interior and the cell's square
// overlap with positive area. Shapes that only touch a cell's edge or corner do not cover
// it. That is conservative for planning: a cell that any part of the obstacle enters is
// blocked, and the alert area then grows around it from the cell's centre as for the map.

#include <vector>

#include "sgrl/grid.h"
#include "sgrl/physics_scene.h"

namespace sgrl::detail {

/// One row's covered cells [x0, x1) at row y; rows in increasing y, at most one run per
/// row (every supported shape is convex). Cells outside the grid are left out.
struct CellRun {
  int y = 0;
  int x0 = 0;
  int x1 = 0;
};

/// The covered cells of shape at placement on grid (cell size and origin respected).
/// The shape must be valid (PhysicsScene::addObstacle accepted it).
std::vector<CellRun> coveredCells(const Grid& grid, const ObstacleShape& shape, Placement placement);

}  // namespace sgrl::detail
