#include "scene_picture.h"

#include <algorithm>
#include <cmath>

#include "point_text.h"

#include "render/canvas.h"
#include "render/figure.h"
#include "render/layers.h"
#include "render/png_io.h"

namespace sgrl::cli {

std::optional<SceneView> parseSceneView(const std::string& text) {
  const auto second = text.find(',', text.find(',') + 1);
  if (second == std::string::npos) return std::nullopt;
  const std::optional<Vec2> min = parsePoint(text.substr(0, second));
  const std::optional<Vec2> max = parsePoint(text.substr(second + 1));
  if (!min || !max || !(min->x < max->x) || !(min->y < max->y)) return std::nullopt;
  if (!std::isfinite(max->x - min->x) || !std::isfinite(max->y - min->y)) return std::nullopt;
  return SceneView{*min, *max};
}

namespace {

tools::Canvas sceneCanvas(const Grid& grid, const std::optional<SceneView>& view) {
  if (!view) {
    const double pixelsPerCell = tools::autoPixelsPerCell(grid.width(), grid.height(), 1, tools::PanelArrangement::Row);
    return tools::Canvas::forGrid(grid, pixelsPerCell);
  }
  const double longSide = std::max(view->max.x - view->min.x, view->max.y - view->min.y);
  return tools::Canvas(view->min, view->max, tools::kTargetFigurePixels / longSide);
}

}  // namespace

Status writeScenePng(const NavAsset& asset, const std::vector<const RouteRun*>& routes, const std::string& path,
                     const std::optional<SceneView>& view) {
  const Grid& grid = asset.grid();
  tools::Canvas canvas = sceneCanvas(grid, view);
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
