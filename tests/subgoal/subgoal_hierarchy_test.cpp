// Subgoal hierarchy specifics (its queries are checked with the two-level graph's in
// two_level_query_test.cpp): the automatic choice of search, determinism, and the forced
// choices.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../search/search_oracles.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {
namespace {

// A perfect maze (randomised depth-first carving) of corridors 1 cell wide: a tree, the
// case where A* with the octile heuristic wanders and the hierarchy climbs straight up.
Grid perfectMaze(int cellsX, int cellsY, std::uint64_t seed) {
  Grid grid(2 * cellsX + 1, 2 * cellsY + 1);
  grid.setBlocked(CellRect{0, 0, grid.width(), grid.height()});
  std::mt19937_64 random(seed);
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(cellsX * cellsY), 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  visited[0] = 1;
  grid.setBlocked(1, 1, false);
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    std::vector<std::pair<int, int>> next;
    for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < cellsX && ny < cellsY && !visited[static_cast<std::size_t>(ny * cellsX + nx)])
        next.push_back({nx, ny});
    }
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const auto [nx, ny] = next[random() % next.size()];
    visited[static_cast<std::size_t>(ny * cellsX + nx)] = 1;
    grid.setBlocked(2 * x + 1 + (nx - x), 2 * y + 1 + (ny - y), false);
    grid.setBlocked(2 * nx + 1, 2 * ny + 1, false);
    stack.push_back({nx, ny});
  }
  return grid;
}

// Lengths (and unreachable pairs) of random free pairs against an independent Dijkstra.
void expectDijkstraLengths(const SubgoalHierarchy& h, const Grid& grid, int starts, int goalsPerStart,
                           std::uint64_t seed) {
  SubgoalHierarchyWorkspace ws;
  for (const Cell s : test::randomFreeCells(grid, starts, seed)) {
    const auto dist = test::dijkstraFrom(grid, s);
    for (const Cell g : test::randomFreeCells(grid, goalsPerStart, s.x * 7 + s.y)) {
      const GridPath p = h.findPath(s, g, ws);
      const double truth = dist[grid.index(g.x, g.y)];
      if (std::isinf(truth)) {
        EXPECT_EQ(p.status, PathStatus::Unreachable);
      } else {
        ASSERT_EQ(p.status, PathStatus::Found);
        EXPECT_NEAR(p.length, truth, 1e-9 * std::max(1.0, truth));
      }
    }
  }
}

TEST(SubgoalHierarchy, AutomaticChoiceFollowsTheMap) {
  // Without a distance table: the hierarchy on a maze, two-level A* on an open map.
  SubgoalHierarchySettings noTable;
  noTable.distanceTableByteLimit = 0;
  const auto maze = SubgoalHierarchy::build(perfectMaze(60, 60, 3), noTable);
  ASSERT_TRUE(maze.ok());
  EXPECT_EQ(maze->search(), HierarchySearch::Hierarchy) << "a maze should be searched through the hierarchy";
  EXPECT_GT(maze->shortcutCount(), 0u);
  EXPECT_EQ(maze->distanceTableBytes(), 0u);
  Grid open(120, 120);
  for (int i = 0; i < 12; ++i) open.setBlocked(CellRect{10 * i, 10 * i, 10 * i + 2, 10 * i + 2});
  const auto sparse = SubgoalHierarchy::build(open, noTable);
  ASSERT_TRUE(sparse.ok());
  EXPECT_EQ(sparse->search(), HierarchySearch::TwoLevel) << "A* should win on a nearly empty map";
  EXPECT_EQ(sparse->shortcutCount(), 0u);
}

TEST(SubgoalHierarchy, AutomaticChoiceTakesTheDistanceTableWhenItFits) {
  const Grid grid = perfectMaze(12, 10, 4);
  const auto fits = SubgoalHierarchy::build(grid);
  ASSERT_TRUE(fits.ok());
  const std::size_t global = fits->twoLevel().globalSubgoalCount();
  ASSERT_GT(global, 10u);
  EXPECT_EQ(fits->search(), HierarchySearch::DistanceTable);
  EXPECT_EQ(fits->distanceTableBytes(), global * global * 10);
  EXPECT_EQ(fits->shortcutCount(), 0u);

  // One byte under what the table needs: Automatic searches instead, a forced table fails
  // with an error that names the limit and the fix.
  SubgoalHierarchySettings tight;
  tight.distanceTableByteLimit = global * global * 10 - 1;
  const auto searched = SubgoalHierarchy::build(grid, tight);
  ASSERT_TRUE(searched.ok());
  EXPECT_NE(searched->search(), HierarchySearch::DistanceTable);
  tight.search = HierarchySearch::DistanceTable;
  const auto refused = SubgoalHierarchy::build(grid, tight);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("distanceTableByteLimit"), std::string::npos) << refused.message();
  EXPECT_NE(refused.message().find("raise the limit"), std::string::npos) << refused.message();

  // The table and the searches agree with Dijkstra, across two disconnected mazes too.
  Grid twoMazes = perfectMaze(12, 10, 5);
  twoMazes.setBlocked(CellRect{0, 10, twoMazes.width(), 11});
  const auto table = SubgoalHierarchy::build(twoMazes);
  ASSERT_TRUE(table.ok());
  ASSERT_EQ(table->search(), HierarchySearch::DistanceTable);
  expectDijkstraLengths(*table, twoMazes, 10, 30, 9);
}

// Landmarks: as many as fit the memory limit (4 bytes per subgoal and landmark on top of
// the two-level graph), and exact across disconnected parts (landmarks sit in the
// largest component only; a small walled-off part and pockets get octile bounds).
TEST(SubgoalHierarchy, LandmarksFitTheMemoryLimitAndStayExactAcrossComponents) {
  Grid grid = test::randomMap(90, 70, 0.25, 31);
  grid.setBlocked(CellRect{60, 0, 61, 70});  // a wall: the strip right of it is its own part
  const auto twoLevel = TwoLevelSubgoalGraph::build(grid);
  ASSERT_TRUE(twoLevel.ok());
  const std::size_t perLandmark = (twoLevel->subgoalCount() + 1) * sizeof(std::uint32_t);
  SubgoalHierarchySettings three{HierarchySearch::Landmarks};
  three.memoryByteLimit = twoLevel->memoryBytes() + 3 * perLandmark;
  SubgoalHierarchySettings two = three;
  two.memoryByteLimit -= 1;
  const auto withThree = SubgoalHierarchy::build(grid, three), withTwo = SubgoalHierarchy::build(grid, two);
  ASSERT_TRUE(withThree.ok() && withTwo.ok());
  ASSERT_EQ(withThree->search(), HierarchySearch::Landmarks);
  EXPECT_EQ(withThree->landmarkCount(), 3);
  EXPECT_EQ(withTwo->landmarkCount(), 2);
  EXPECT_LE(withThree->memoryBytes(), three.memoryByteLimit);
  for (int i = 0; i < withThree->landmarkCount(); ++i) EXPECT_LT(withThree->subgoal(withThree->landmark(i)).x, 60);
  expectDijkstraLengths(*withThree, grid, 12, 40, 4);
  // Under Automatic with no room for one landmark, two-level A* stays.
  SubgoalHierarchySettings none;
  none.distanceTableByteLimit = 0;
  none.memoryByteLimit = twoLevel->memoryBytes();
  const auto automatic = SubgoalHierarchy::build(grid, none);
  ASSERT_TRUE(automatic.ok());
  EXPECT_NE(automatic->search(), HierarchySearch::Landmarks);
  EXPECT_EQ(automatic->landmarkCount(), 0);
}

TEST(SubgoalHierarchy, ForcedTwoLevelBuildsNoHierarchyAndAnswersTheSame) {
  const Grid grid = perfectMaze(30, 25, 8);
  const auto viaHierarchy = SubgoalHierarchy::build(grid, {HierarchySearch::Hierarchy});
  const auto viaTwoLevel = SubgoalHierarchy::build(grid, {HierarchySearch::TwoLevel});
  ASSERT_TRUE(viaHierarchy.ok() && viaTwoLevel.ok());
  EXPECT_EQ(viaHierarchy->search(), HierarchySearch::Hierarchy);
  EXPECT_EQ(viaTwoLevel->search(), HierarchySearch::TwoLevel);
  EXPECT_EQ(viaTwoLevel->nodeCount(), 0u);
  SubgoalHierarchyWorkspace a, b;
  for (const Cell s : test::randomFreeCells(grid, 8, 1)) {
    const auto dist = test::dijkstraFrom(grid, s);
    for (const Cell g : test::randomFreeCells(grid, 20, s.x * 31 + s.y)) {
      const GridPath p = viaHierarchy->findPath(s, g, a), q = viaTwoLevel->findPath(s, g, b);
      ASSERT_EQ(p.status, PathStatus::Found);
      ASSERT_EQ(q.status, PathStatus::Found);
      EXPECT_NEAR(p.length, dist[grid.index(g.x, g.y)], 1e-9 * std::max(1.0, p.length));
      EXPECT_NEAR(q.length, dist[grid.index(g.x, g.y)], 1e-9 * std::max(1.0, q.length));
    }
  }
}

TEST(SubgoalHierarchy, BuildsAndAnswersDeterministically) {
  const Grid grid = test::randomMap(140, 110, 0.2, 77, 10);
  const auto first = SubgoalHierarchy::build(grid);
  const auto second = SubgoalHierarchy::build(grid);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first->search(), second->search());
  EXPECT_EQ(first->shortcutCount(), second->shortcutCount());
  for (std::uint32_t r = 0; r < first->nodeCount(); ++r) ASSERT_EQ(first->subgoalOfRank(r), second->subgoalOfRank(r));
  SubgoalHierarchyWorkspace a, b;
  const auto starts = test::randomFreeCells(grid, 40, 5), goals = test::randomFreeCells(grid, 40, 6);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const GridPath p = first->findPath(starts[i], goals[i], a), q = second->findPath(starts[i], goals[i], b);
    ASSERT_EQ(p.status, q.status);
    EXPECT_EQ(p.waypoints, q.waypoints);
  }
}

}  // namespace
}  // namespace sgrl
