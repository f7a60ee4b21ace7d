#pragma once
// Map layers drawn onto a Canvas from plain data, so that any module's results can
// be rendered without the renderer knowing the module. Whole-map layers (grid,
// distance, alert) paint every cell; overlay layers (subgoals, edges, path,
// trajectory) draw on top of whatever is there.
//
// Colours follow the paper's Figure 3 and 6: obstacles black, free cells white,
// distance as brightness, alert cells light yellow, subgoals light blue, subgoal
// edges red, SSG path blue, trajectory black.

#include <span>
#include <vector>

#include "render/canvas.h"
#include "sgrl/debug_draw.h"
#include "sgrl/grid.h"
#include "sgrl/physics_scene.h"

namespace sgrl::tools {

namespace palette {
inline constexpr Color kBlocked{0, 0, 0, 255};
inline constexpr Color kFree{255, 255, 255, 255};
inline constexpr Color kAlert{255, 236, 139, 255};     // light yellow
inline constexpr Color kSubgoal{135, 206, 250, 255};   // light sky blue
inline constexpr Color kEdge{220, 30, 30, 255};        // red
inline constexpr Color kPath{30, 90, 230, 255};        // blue
inline constexpr Color kTrajectory{0, 0, 0, 255};      // black
inline constexpr Color kStart{20, 160, 60, 255};       // green start marker
inline constexpr Color kFinish{200, 20, 20, 255};      // red finish line
inline constexpr Color kCellLine{128, 128, 128, 90};   // faint cell borders
inline constexpr Color kObstacle{120, 120, 120, 255};  // run-time obstacles (dropped boxes), grey
inline constexpr Color kGoal{200, 20, 20, 255};        // red goal ring
/// Darkest grey of a free cell in the distance layer, so that the cells next to
/// obstacles stay distinguishable from the (black) obstacles themselves.
inline constexpr int kDistanceMinGrey = 40;
}  // namespace palette

/// A run-time obstacle: its shape and where it is (as PhysicsScene / NavWorld take them).
struct PlacedObstacle {
  ObstacleShape shape;
  Placement placement;
};

/// A subgoal-graph edge between two cells (drawn between their centres).
struct CellEdge {
  Cell a;
  Cell b;
};

/// Colour of a free cell at `distance` on a map whose largest distance is
/// `maxDistance` (both world units): grey from kDistanceMinGrey (distance 0) to
/// white (maxDistance). Blocked cells are drawn kBlocked instead.
Color distanceColor(double distance, double maxDistance);

/// Stroke width in pixels that reads well on this canvas (grows with image size).
double defaultLineWidth(const Canvas& canvas);

/// Figure 3a: blocked cells black, free cells white.
void drawGridLayer(Canvas& canvas, const Grid& grid);

/// Figure 3b: blocked black, free cells brighter the farther from obstacles.
/// distances: world units, one per cell, index y * width + x (as Grid), 0 on blocked.
/// Fewer values than cells draws nothing.
void drawDistanceLayer(Canvas& canvas, const Grid& grid, std::span<const double> distances);

/// Figure 3c: obstacles (blocked in `obstacles`) black, alert cells (blocked in
/// `planning` but free in `obstacles`) light yellow, the rest white. Both grids
/// have the same size; a size mismatch draws nothing.
void drawAlertLayer(Canvas& canvas, const Grid& obstacles, const Grid& planning);

/// Faint borders between cells (for small maps, as in Figure 3).
void drawCellLinesLayer(Canvas& canvas, const Grid& grid);

/// Figure 3d: subgoal cells filled light blue.
void drawSubgoalLayer(Canvas& canvas, const Grid& grid, std::span<const Cell> subgoals);

/// Figure 3d: red lines between the centres of the cells of each edge.
void drawEdgeLayer(Canvas& canvas, const Grid& grid, std::span<const CellEdge> edges);

/// Figure 6: a path as a blue polyline through world points.
void drawPathLayer(Canvas& canvas, std::span<const Vec2> points);

/// Figure 6: a trajectory as a black polyline through world points, a green disc
/// at the start and a red finish line across the last heading at the end.
void drawTrajectoryLayer(Canvas& canvas, std::span<const Vec2> points);

/// Figure 7: run-time obstacles (boxes, circles, convex polygons) filled grey.
void drawObstacleLayer(Canvas& canvas, std::span<const PlacedObstacle> obstacles);

/// Goals as red rings, sized in pixels so they show at any map scale.
void drawGoalLayer(Canvas& canvas, std::span<const Vec2> goals);

}  // namespace sgrl::tools
