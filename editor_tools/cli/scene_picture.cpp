#include "scene_picture.h"

#include "render/canvas.h"
#include "render/figure.h"
#include "render/layers.h"
#include "render/png_io.h"

namespace sgrl::cli {

Status writeScenePng(const NavAsset& asset, const std::vector<const RouteRun*>& routes, const std::string& path) {
  const Grid& grid = asset.grid();
  const double pixelsPerCell = tools::autoPixelsPerCell(grid.width(), grid.height(), 1, tools::PanelArrangement::Row);
  tools::Canvas canvas = tools::Canvas::forGrid(grid, pixelsPerCell);
  tools::drawAlertLayer(canvas, grid, asset.planningGrid());
  std::vector<tools::PlacedObstacle> obstacles;
  for (const RouteRun* route : routes)
    for (const tools::DroppedBox& box : route->boxes)
      obstacles.push_back({BoxShape{box.halfWidth, box.halfHeight}, Placement{box.centre, 0.0}});
  tools::drawObstacleLayer(canvas, obstacles);
  for (const RouteRun* route : routes) tools::drawPathLayer(canvas, route->planPoints);
  std::vector<Vec2> goals;
  for (const RouteRun* route : routes) {
    std::vector<Vec2> trajectory;
    trajectory.reserve(route->poses.size());
    for (const RobotPose& pose : route->poses) trajectory.push_back({pose.x, pose.y});
    tools::drawTrajectoryLayer(canvas, trajectory);
    goals.push_back(route->plan.goal);
  }
  tools::drawGoalLayer(canvas, goals);
  return tools::writePng(canvas.image(), path);
}

}  // namespace sgrl::cli
