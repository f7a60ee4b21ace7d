#include "train/course_render.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/canvas.h"
#include "render/layers.h"
#include "render/png_io.h"

namespace sgrl::tools {

namespace {

constexpr Color kStartMarker{220, 20, 20, 255};
constexpr Color kFinishLine{255, 105, 180, 255};
constexpr Color kArrival{20, 170, 60, 255};

void drawSquare(Canvas& canvas, Vec2 centre, double half, Color color) {
  const Vec2 corners[] = {{centre.x - half, centre.y - half},
                          {centre.x + half, centre.y - half},
                          {centre.x + half, centre.y + half},
                          {centre.x - half, centre.y + half}};
  canvas.drawPolygon(corners, color, true);
}

void drawDashed(Canvas& canvas, Vec2 a, Vec2 b, double dash, Color color) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (length <= 0.0) return;
  const int pieces = std::max(1, static_cast<int>(length / dash));
  for (int i = 0; i < pieces; i += 2) {
    const double t0 = static_cast<double>(i) / pieces, t1 = static_cast<double>(i + 1) / pieces;
    canvas.drawSegment({a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0},
                       {a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1}, color);
  }
}

}  // namespace

Status writeCourseRunPng(const Course& course, const CourseRun& run, const std::string& path, double pixelsPerCell) {
  if (!(pixelsPerCell > 0.0) || !std::isfinite(pixelsPerCell)) return Error{"course picture: scale must be > 0"};
  Canvas canvas = Canvas::forGrid(course.map(), pixelsPerCell);
  drawAlertLayer(canvas, course.map(), course.planningGrid());
  const double half = course.settings().boxSide / 2.0;
  std::vector<PlacedObstacle> boxes;
  for (Vec2 box : course.boxes()) boxes.push_back({BoxShape{half, half}, Placement{box, 0.0}});
  drawObstacleLayer(canvas, boxes);
  const double width = defaultLineWidth(canvas);
  canvas.setStrokeWidth(width);
  drawPathLayer(canvas, course.waypoints());
  canvas.setStrokeWidth(1.5 * width);
  drawDashed(canvas, course.settings().finishA, course.settings().finishB, 0.5, kFinishLine);
  canvas.setStrokeWidth(width);
  drawPolyline(canvas, run.trajectory, palette::kTrajectory);
  const RobotPose start = course.startPose();
  drawSquare(canvas, {start.x, start.y}, 0.4, kStartMarker);
  if (!run.trajectory.empty()) {
    const Vec2 end = run.trajectory.back();
    if (run.success) {
      drawSquare(canvas, end, 0.4, kArrival);
    } else {
      canvas.setStrokeWidth(2.0 * width);
      canvas.drawSegment({end.x - 0.5, end.y - 0.5}, {end.x + 0.5, end.y + 0.5}, kStartMarker);
      canvas.drawSegment({end.x - 0.5, end.y + 0.5}, {end.x + 0.5, end.y - 0.5}, kStartMarker);
    }
  }
  return writePng(canvas.image(), path);
}

}  // namespace sgrl::tools
