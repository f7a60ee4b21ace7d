#include "serve/level_json.h"

#include <cmath>

#include "render/graph_drawing.h"
#include "serve/replay.h"

namespace sgrl::serve {

std::string planningCells(const Grid& grid, const Grid& planning) {
  std::string cells(grid.cellCount(), '0');
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      cells[grid.index(x, y)] = grid.blocked(x, y) ? '1' : (planning.blocked(x, y) ? '2' : '0');
  return cells;
}

nlohmann::json levelJson(const NavAsset& asset, const Grid& planning, const std::string& name) {
  const Grid& grid = asset.grid();
  nlohmann::json distances = nlohmann::json::array();
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const double d = asset.distanceMap().distance(x, y);
      distances.push_back(std::isfinite(d) ? compact(d) : -1.0);  // -1: no obstacle anywhere (JSON has no infinity)
    }
  const double maxDistance = asset.distanceMap().maxDistance();
  const tools::GraphDrawing graph = tools::graphDrawing(asset);
  nlohmann::json subgoals = nlohmann::json::array();
  for (const Cell c : graph.subgoals) {
    const Vec2 p = grid.cellCenter(c.x, c.y);
    subgoals.push_back(compact(p.x));
    subgoals.push_back(compact(p.y));
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const tools::CellEdge& e : graph.edges) {
    const Vec2 a = grid.cellCenter(e.a.x, e.a.y), b = grid.cellCenter(e.b.x, e.b.y);
    for (const double v : {a.x, a.y, b.x, b.y}) edges.push_back(compact(v));
  }
  return {{"name", name},
          {"width", grid.width()},
          {"height", grid.height()},
          {"cellSize", grid.cellSize()},
          {"origin", {grid.origin().x, grid.origin().y}},
          {"cells", planningCells(grid, planning)},
          {"distance", std::move(distances)},
          {"maxDistance", std::isfinite(maxDistance) ? maxDistance : 0.0},
          {"subgoals", std::move(subgoals)},
          {"edges", std::move(edges)},
          {"agentRadius", asset.alert().robotRadius}};
}

}  // namespace sgrl::serve
