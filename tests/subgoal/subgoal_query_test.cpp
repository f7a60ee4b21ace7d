// Queries: SSG lengths against grid A* and an independent Dijkstra, refined paths,
// statuses, snapping and concurrent use of one graph.
#include <gtest/gtest.h>

#include <cmath>

#include "../search/search_oracles.h"
#include "concurrent_queries.h"
#include "sgrl/grid_astar.h"
#include "sgrl/subgoal_graph.h"

namespace sgrl {
namespace {

struct MapCase {
  int width, height;
  double density;
  int rectangles;
  int sources, goalsPerSource;
};

void expectOptimalAndRefinable(const Grid& grid, const SubgoalGraph& graph, Cell s, Cell g, double truth,
                               SubgoalQueryWorkspace& ws, GridAStarWorkspace& aws) {
  const GridPath path = graph.findPath(s, g, ws);
  const GridPath astar = gridAStar(grid, s, g, aws);
  if (std::isinf(truth)) {
    EXPECT_EQ(path.status, PathStatus::Unreachable);
    EXPECT_EQ(astar.status, PathStatus::Unreachable);
    EXPECT_TRUE(path.waypoints.empty());
    return;
  }
  ASSERT_EQ(path.status, PathStatus::Found) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
  ASSERT_EQ(astar.status, PathStatus::Found);
  EXPECT_NEAR(path.length, truth, 1e-9 * std::max(1.0, truth));
  EXPECT_NEAR(astar.length, truth, 1e-9 * std::max(1.0, truth));
  EXPECT_EQ(path.waypoints.front(), s);
  EXPECT_EQ(path.waypoints.back(), g);
  const auto refined = refineToCells(path.waypoints);
  const auto refinedLength = validCellPathLength(grid, refined);
  ASSERT_TRUE(refinedLength.has_value()) << "refined path breaks conventions 2";
  EXPECT_NEAR(*refinedLength, path.length, 1e-9 * std::max(1.0, truth));
  // Interior waypoints are subgoals (Algorithm 1 returns [s, subgoals..., g]).
  for (std::size_t i = 1; i + 1 < path.waypoints.size(); ++i)
    EXPECT_TRUE(isSubgoalCell(grid, path.waypoints[i].x, path.waypoints[i].y));
}

TEST(SubgoalQuery, MatchesDijkstraAndAStarOnRandomMaps) {
  const MapCase cases[] = {
      {1, 1, 0.0, 0, 1, 1},     {2, 3, 0.2, 0, 3, 6},       {5, 5, 0.3, 0, 5, 10},      {9, 14, 0.15, 1, 6, 15},
      {24, 24, 0.1, 3, 6, 20},  {24, 24, 0.35, 0, 6, 20},   {64, 48, 0.2, 6, 5, 30},    {64, 64, 0.05, 10, 5, 30},
      {128, 96, 0.3, 0, 3, 15}, {256, 256, 0.1, 20, 2, 12}, {256, 256, 0.25, 0, 2, 12}, {256, 256, 0.0, 40, 2, 12},
  };
  SubgoalQueryWorkspace ws;
  GridAStarWorkspace aws;
  for (const MapCase& c : cases)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Grid grid = test::randomMap(c.width, c.height, c.density, seed * 1000003 + c.width, c.rectangles);
      const auto built = SubgoalGraph::build(grid);
      ASSERT_TRUE(built.ok());
      for (const Cell s : test::randomFreeCells(grid, c.sources, seed)) {
        const auto dist = test::dijkstraFrom(grid, s);
        for (const Cell g : test::randomFreeCells(grid, c.goalsPerSource, seed * 31 + s.x + s.y))
          expectOptimalAndRefinable(grid, *built, s, g, dist[grid.index(g.x, g.y)], ws, aws);
      }
    }
}

TEST(SubgoalQuery, StartOrGoalOnSubgoalsAndDirectPaths) {
  // Pillars make many subgoals; queries from every subgoal to every other cell type.
  Grid grid(15, 11);
  for (int y = 2; y < 11; y += 4)
    for (int x = 2; x < 15; x += 4) grid.setBlocked(x, y);
  const auto built = SubgoalGraph::build(grid);
  ASSERT_TRUE(built.ok());
  SubgoalQueryWorkspace ws;
  GridAStarWorkspace aws;
  for (const Cell& s : built->clearance().subgoals()) {
    const auto dist = test::dijkstraFrom(grid, s);
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x)
        if (grid.free(x, y)) expectOptimalAndRefinable(grid, *built, s, {x, y}, dist[grid.index(x, y)], ws, aws);
  }
  // An open room: every pair is directly h-reachable, so [s, g] comes back.
  const auto room = SubgoalGraph::build(Grid(10, 7));
  const GridPath direct = room->findPath(Cell{0, 0}, Cell{9, 3}, ws);
  ASSERT_TRUE(direct.found());
  EXPECT_EQ(direct.waypoints.size(), 2u);
  EXPECT_NEAR(direct.length, 6.0 + 3.0 * std::sqrt(2.0), 1e-12);
}

TEST(SubgoalQuery, StatusesForBlockedAndUnreachable) {
  Grid grid(30, 9);
  grid.setBlocked(CellRect{14, 0, 16, 9});  // a wall splits the map
  grid.setBlocked(CellRect{0, 0, 6, 9});    // solid block on the left
  const auto built = SubgoalGraph::build(grid);
  SubgoalQueryWorkspace ws;
  const GridPath across = built->findPath(Cell{8, 4}, Cell{25, 4}, ws);
  EXPECT_EQ(across.status, PathStatus::Unreachable);
  EXPECT_TRUE(across.waypoints.empty());
  EXPECT_EQ(across.length, 0.0);
  EXPECT_EQ(built->findPath(Cell{1, 4}, Cell{10, 4}, ws).status, PathStatus::StartBlocked);
  EXPECT_EQ(built->findPath(Cell{10, 4}, Cell{1, 4}, ws).status, PathStatus::GoalBlocked);
  EXPECT_EQ(built->findPath(Cell{-40, 4}, Cell{10, 4}, ws).status, PathStatus::StartBlocked);
  EXPECT_EQ(built->findPath(Cell{10, 4}, Cell{10, 400}, ws).status, PathStatus::GoalBlocked);
  EXPECT_EQ(toString(PathStatus::StartBlocked), "start is blocked");
  EXPECT_EQ(toString(PathStatus::Unreachable), "unreachable");
  // Zero snap radius: the wall cell itself fails.
  EXPECT_EQ(built->findPath(Cell{14, 4}, Cell{10, 4}, ws, 0).status, PathStatus::StartBlocked);
}

TEST(SubgoalQuery, SnapsAlertStartAndGoalToNearestFreeCell) {
  Grid grid(40, 12);
  grid.setBlocked(CellRect{0, 0, 40, 3});  // a thick "alert" band along the bottom
  grid.setBlocked(CellRect{18, 3, 20, 9});
  const auto built = SubgoalGraph::build(grid);
  SubgoalQueryWorkspace ws;
  GridAStarWorkspace aws;
  // (5, 1) is 2 cells below the first free row y = 3; (30, 0) is 3 below.
  const GridPath path = built->findPath(Cell{5, 1}, Cell{30, 0}, ws);
  ASSERT_TRUE(path.found());
  EXPECT_TRUE(path.startSnapped);
  EXPECT_TRUE(path.goalSnapped);
  EXPECT_EQ(path.start, (Cell{5, 3}));
  EXPECT_EQ(path.goal, (Cell{30, 3}));
  EXPECT_EQ(path.waypoints.front(), path.start);
  const auto dist = test::dijkstraFrom(grid, path.start);
  EXPECT_NEAR(path.length, dist[grid.index(30, 3)], 1e-9);
  const GridPath astar = gridAStar(grid, {5, 1}, {30, 0}, aws);
  EXPECT_NEAR(astar.length, path.length, 1e-9);
  // Four cells away: beyond the default radius of 3.
  EXPECT_EQ(built->findPath(Cell{5, -1}, Cell{30, 3}, ws).status, PathStatus::StartBlocked);
  EXPECT_TRUE(built->findPath(Cell{5, -1}, Cell{30, 3}, ws, 4).found());
}

TEST(SubgoalQuery, WorldCoordinatesUseCellSizeAndOrigin) {
  Grid grid(20, 20, 0.5, Vec2{-3.0, 2.0});
  grid.setBlocked(CellRect{5, 0, 6, 15});
  const auto built = SubgoalGraph::build(grid);
  SubgoalQueryWorkspace ws;
  // World (-2.9, 2.1) is cell (0, 0); world (6.9, 2.1) is cell (19, 0).
  const GridPath path = built->findPath(Vec2{-2.9, 2.1}, Vec2{6.9, 2.1}, ws);
  ASSERT_TRUE(path.found());
  EXPECT_EQ(path.start, (Cell{0, 0}));
  EXPECT_EQ(path.goal, (Cell{19, 0}));
  const auto dist = test::dijkstraFrom(grid, {0, 0});
  EXPECT_NEAR(path.length, dist[grid.index(19, 0)], 1e-9);
}

TEST(SubgoalQuery, ConcurrentQueriesMatchSerial) {
  const Grid grid = test::randomMap(200, 160, 0.2, 99, 12);
  const auto built = SubgoalGraph::build(grid);
  ASSERT_TRUE(built.ok());
  const auto starts = test::randomFreeCells(grid, 200, 5);
  const auto goals = test::randomFreeCells(grid, 200, 6);
  std::vector<GridPath> serial(starts.size());
  SubgoalQueryWorkspace ws;
  for (std::size_t i = 0; i < starts.size(); ++i) serial[i] = built->findPath(starts[i], goals[i], ws);
  const auto parallel = test::findPathsConcurrently<SubgoalQueryWorkspace>(*built, starts, goals);
  for (const auto& results : parallel)
    for (std::size_t i = 0; i < starts.size(); ++i) {
      ASSERT_EQ(results[i].status, serial[i].status);
      ASSERT_EQ(results[i].length, serial[i].length);
      ASSERT_EQ(results[i].waypoints, serial[i].waypoints);
    }
}

}  // namespace
}  // namespace sgrl
