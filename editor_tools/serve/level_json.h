#pragma once
// The level as the viewer page draws it (`sgrl serve`, replays): one JSON object with the
// grid's size, cell size and origin, one character per cell ("0" free, "1" blocked, "2"
// alert: free but blocked for planning; rows bottom-up from the origin, as Grid), the
// distance to the nearest obstacle per cell (world units), the subgoals and graph edges
// in world coordinates.
#include <nlohmann/json.hpp>

#include <string>

#include "sgrl/grid.h"
#include "sgrl/nav_asset.h"

namespace sgrl::serve {

/// The cell characters of grid (obstacles) and planning (the grid plans are made on now;
/// NavWorld::planningGrid() includes repaired boxes). Same sizes.
std::string planningCells(const Grid& grid, const Grid& planning);

nlohmann::json levelJson(const NavAsset& asset, const Grid& planning, const std::string& name);

}  // namespace sgrl::serve
