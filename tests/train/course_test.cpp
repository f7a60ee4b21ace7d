// The test course (conventions 9.2): boxes on the middle of every long subgoal segment, unknown
// to the plan; finish-line crossing against an analytic intersection; a course that is
// passable for a robot that avoids obstacles but blocked for one that follows the plan.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "import/import_map.h"
#include "sgrl/distance_map.h"
#include "sgrl/robot_motion.h"
#include "test_paths.h"
#include "train/course.h"
#include "train/policy_json.h"
#include "train/study.h"
#include "train_oracles.h"

namespace sgrl::tools {
namespace {

Grid office() {
  Result<ImportedMap> map = importMap(test::sourcePath("samples/office/office.tmj"));
  EXPECT_TRUE(map.ok()) << (map.ok() ? "" : map.message());
  return map.ok() ? map->grid : Grid(50, 50);
}

std::vector<test::AxisBox> axisBoxes(const Course& course) {
  std::vector<test::AxisBox> boxes;
  const double h = course.settings().boxSide / 2.0;
  for (Vec2 c : course.boxes()) boxes.push_back({{c.x - h, c.y - h}, {c.x + h, c.y + h}});
  return boxes;
}

TEST(Course, BoxCentresFollowTheSegmentRule) {
  const std::vector<Vec2> waypoints{{0, 0}, {8, 0}, {8, 3}, {8, 13}, {13, 18}, {18.6, 23.6}};
  const std::vector<Vec2> boxes = boxCentres(waypoints, 8.0);
  // Lengths 8 (boundary, counts), 3, 10, 7.07 (too short), 7.92 (too short).
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0], (Vec2{4, 0}));
  EXPECT_EQ(boxes[1], (Vec2{8, 8}));
}

TEST(Course, BoxesStandOnEveryLongSegmentAndThePlanDoesNotKnowThem) {
  const Grid map = office();
  const Result<Course> course = Course::build(map);
  ASSERT_TRUE(course.ok()) << course.message();
  const auto& w = course->waypoints();
  std::size_t longSegments = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double length = std::hypot(w[i].x - w[i - 1].x, w[i].y - w[i - 1].y);
    if (length < 8.0) continue;
    const Vec2 middle{(w[i].x + w[i - 1].x) / 2, (w[i].y + w[i - 1].y) / 2};
    ASSERT_LT(longSegments, course->boxes().size());
    EXPECT_EQ(course->boxes()[longSegments], middle);
    ++longSegments;
  }
  EXPECT_EQ(longSegments, course->boxes().size());
  EXPECT_GE(longSegments, 2u);

  // The plan was made on the office alone: same planning grid as without boxes, and
  // every box stands on cells that grid calls free (the plan would drive through them).
  EXPECT_EQ(course->planningGrid(), planningGrid(DistanceMap::build(map).value(), AlertSettings{}));
  const PhysicsScene bare(map);
  const RobotSettings robot;
  for (Vec2 box : course->boxes()) {
    EXPECT_TRUE(robotCollides(course->scene(), {box.x, box.y, 0.0}, robot));
    EXPECT_FALSE(robotCollides(bare, {box.x, box.y, 0.0}, robot));
    const Cell c = map.worldToCell(box);
    EXPECT_TRUE(course->planningGrid().free(c.x, c.y)) << "box at " << box.x << ", " << box.y;
  }
  // The start and goal are on either side of the finish line.
  const Vec2 a = course->settings().finishA, b = course->settings().finishB;
  const auto side = [&](Vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
  EXPECT_LT(side(w.front()) * side(w.back()), 0.0);
}

TEST(Course, FinishLineCrossingMatchesAnalyticIntersection) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  int crossings = 0, checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2 p0{coordinate(rng), coordinate(rng)}, p1{coordinate(rng), coordinate(rng)};
    const Vec2 q0{coordinate(rng), coordinate(rng)}, q1{coordinate(rng), coordinate(rng)};
    // Solve p0 + t (p1 - p0) = q0 + u (q1 - q0) by Cramer's rule.
    const double rx = p1.x - p0.x, ry = p1.y - p0.y, sx = q1.x - q0.x, sy = q1.y - q0.y;
    const double denom = rx * sy - ry * sx;
    if (std::abs(denom) < 1e-6) continue;
    const double t = ((q0.x - p0.x) * sy - (q0.y - p0.y) * sx) / denom;
    const double u = ((q0.x - p0.x) * ry - (q0.y - p0.y) * rx) / denom;
    const auto nearEdge = [](double v) { return std::abs(v) < 1e-7 || std::abs(v - 1.0) < 1e-7; };
    if (nearEdge(t) || nearEdge(u)) continue;
    const bool analytic = t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
    EXPECT_EQ(segmentsIntersect(p0, p1, q0, q1), analytic) << trial;
    crossings += analytic ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(crossings, 1000);
  EXPECT_GT(checked, 19000);
  // Touching and collinear overlap count; collinear disjoint does not.
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 0}, {1, -1}, {1, 1}));
  EXPECT_TRUE(segmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
}

// Breadth-first search of robot centres on a 0.1 grid, free when the disk (plus a small
// margin) touches no cell, box or map edge: can anyone get across the finish line?
bool passable(const Course& course, double margin) {
  const Grid& map = course.map();
  const std::vector<test::AxisBox> boxes = axisBoxes(course);
  const double step = 0.1, r = course.settings().robot.radius + margin;
  const int n = static_cast<int>(map.width() / step);
  std::vector<char> seen(static_cast<std::size_t>(n) * n, 0);
  const auto id = [&](int i, int j) { return static_cast<std::size_t>(j) * n + i; };
  const auto centre = [&](int i, int j) { return Vec2{(i + 0.5) * step, (j + 0.5) * step}; };
  const RobotPose start = course.startPose();
  std::deque<std::pair<int, int>> open{{static_cast<int>(start.x / step), static_cast<int>(start.y / step)}};
  seen[id(open.front().first, open.front().second)] = 1;
  const Vec2 a = course.settings().finishA, b = course.settings().finishB;
  while (!open.empty()) {
    const auto [i, j] = open.front();
    open.pop_front();
    const Vec2 p = centre(i, j);
    if (p.x > a.x && p.y > std::min(a.y, b.y) && p.y < std::max(a.y, b.y)) return true;  // across x = 44
    for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int ni = i + di, nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= n || nj >= n || seen[id(ni, nj)]) continue;
      seen[id(ni, nj)] = 1;
      if (test::clearance(map, centre(ni, nj), boxes) > r) open.push_back({ni, nj});
    }
  }
  return false;
}

TEST(Course, IsPassableWithTheBoxesButNotAlongThePlan) {
  const Result<Course> course = Course::build(office());
  ASSERT_TRUE(course.ok()) << course.message();
  ASSERT_DOUBLE_EQ(course->settings().finishA.x, course->settings().finishB.x);  // passable() assumes x = const
  EXPECT_TRUE(passable(*course, 0.1));
  // Following the planned segments exactly runs into a box.
  const std::vector<test::AxisBox> boxes = axisBoxes(*course);
  const auto& w = course->waypoints();
  bool blocked = false;
  for (std::size_t i = 1; i < w.size() && !blocked; ++i)
    for (double t = 0.0; t <= 1.0; t += 0.01)
      blocked = blocked ||
                test::diskOverlaps(course->map(),
                                   {w[i - 1].x + t * (w[i].x - w[i - 1].x), w[i - 1].y + t * (w[i].y - w[i - 1].y)},
                                   course->settings().robot.radius, boxes);
  EXPECT_TRUE(blocked);
}

TEST(Course, TheSaPolicyAloneFailsAndRunsAreDeterministic) {
  const Result<Course> course = Course::build(office());
  ASSERT_TRUE(course.ok()) << course.message();
  // The bundled default SA policy (= trainDefaultSaPolicy(0), docs/training-study.md).
  const Result<PolicyFile> saFile = readPolicyJson(test::sourcePath("samples/policies/sa.json"));
  ASSERT_TRUE(saFile.ok()) << saFile.message();
  const Policy* sa = &saFile->policy;
  const CourseRun a = course->run(*sa, nullptr, true).value();
  const CourseRun b = course->run(*sa, nullptr, true).value();
  EXPECT_FALSE(a.success);
  EXPECT_TRUE(a.collided);
  EXPECT_EQ(a.oaDecisions, 0u);
  EXPECT_EQ(a.trajectory.size(), a.decisions + 1);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) EXPECT_EQ(a.trajectory[i], b.trajectory[i]);
  // It collided with a box: its last position is next to one, away from the walls.
  const Vec2 end = a.trajectory.back();
  EXPECT_LT(test::clearance(course->map(), end, axisBoxes(*course)), course->settings().robot.radius + 1e-4);
  EXPECT_GT(test::clearance(course->map(), end), course->settings().robot.radius);
}

TEST(Course, BadPlansAreErrors) {
  CourseSettings settings;
  settings.start = {38, 39};  // inside the desk island: no free planning cell within 3 cells
  const Result<Course> course = Course::build(office(), settings);
  EXPECT_FALSE(course.ok());
}

}  // namespace
}  // namespace sgrl::tools
