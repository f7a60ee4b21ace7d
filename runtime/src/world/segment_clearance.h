#pragma once
// Whether a straight segment stays on free cells of a grid. Private to the world module:
// NavWorld's lanes (AgentDef::laneOffset) ask it of the planning grid, whose free cells
// keep the agent's clearance from every wall.
#include "sgrl/grid.h"

namespace sgrl::detail {

/// True when every cell whose closed square the segment from a to b (world points)
/// meets is inside the grid and free. Touching a cell's edge or corner counts as meeting
/// it, so a segment through a lattice point needs all four cells round it: conservative.
bool segmentClear(const Grid& grid, Vec2 a, Vec2 b);

}  // namespace sgrl::detail
