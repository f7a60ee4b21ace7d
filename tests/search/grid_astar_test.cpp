#include "sgrl/grid_astar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "search_oracles.h"
#include "sgrl/octile.h"

namespace sgrl {
namespace {

TEST(GridAStar, MatchesDijkstraOnRandomMaps) {
  GridAStarWorkspace ws;
  int found = 0, unreachable = 0;
  for (const int size : {1, 2, 3, 7, 16, 40, 97}) {
    for (const double density : {0.0, 0.1, 0.25, 0.4}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Grid grid = test::randomMap(size, size + seed % 2, density, seed * 7919 + size, seed == 3 ? 4 : 0);
        const auto sources = test::randomFreeCells(grid, 3, seed);
        for (const Cell s : sources) {
          const auto dist = test::dijkstraFrom(grid, s);
          for (const Cell g : test::randomFreeCells(grid, 12, seed + 100 + s.x)) {
            const GridPath path = gridAStar(grid, s, g, ws);
            const double truth = dist[grid.index(g.x, g.y)];
            if (std::isinf(truth)) {
              EXPECT_EQ(path.status, PathStatus::Unreachable);
              ++unreachable;
              continue;
            }
            ASSERT_EQ(path.status, PathStatus::Found) << "size " << size << " seed " << seed;
            ++found;
            EXPECT_NEAR(path.length, truth, 1e-9);
            const auto valid = validCellPathLength(grid, path.waypoints);
            ASSERT_TRUE(valid.has_value());
            EXPECT_NEAR(*valid, path.length, 1e-9);
            EXPECT_EQ(path.waypoints.front(), s);
            EXPECT_EQ(path.waypoints.back(), g);
          }
        }
      }
    }
  }
  EXPECT_GT(found, 500);
  EXPECT_GT(unreachable, 10);
}

TEST(GridAStar, ForbidsCornerCutting) {
  // Two diagonal blocks: the diagonal squeeze from (0,0) to (1,1) is not allowed.
  Grid grid(2, 2);
  grid.setBlocked(1, 0);
  grid.setBlocked(0, 1);
  GridAStarWorkspace ws;
  EXPECT_EQ(gridAStar(grid, {0, 0}, {1, 1}, ws).status, PathStatus::Unreachable);
  grid.setBlocked(0, 1, false);
  const GridPath path = gridAStar(grid, {0, 0}, {1, 1}, ws);
  ASSERT_TRUE(path.found());
  EXPECT_DOUBLE_EQ(path.length, 2.0);  // around the corner, not sqrt(2)
}

TEST(GridAStar, ReportsBlockedEndsAndSnaps) {
  Grid grid(20, 5);
  grid.setBlocked(CellRect{0, 0, 10, 5});  // left half solid
  GridAStarWorkspace ws;
  EXPECT_EQ(gridAStar(grid, {2, 2}, {15, 2}, ws).status, PathStatus::StartBlocked);
  EXPECT_EQ(gridAStar(grid, {15, 2}, {2, 2}, ws).status, PathStatus::GoalBlocked);
  EXPECT_EQ(gridAStar(grid, {-5, 2}, {15, 2}, ws).status, PathStatus::StartBlocked);
  const GridPath snapped = gridAStar(grid, {8, 2}, {15, 2}, ws);  // 2 cells from free column 10
  ASSERT_TRUE(snapped.found());
  EXPECT_TRUE(snapped.startSnapped);
  EXPECT_EQ(snapped.start, (Cell{10, 2}));
  EXPECT_DOUBLE_EQ(snapped.length, 5.0);
  EXPECT_EQ(gridAStar(grid, {8, 2}, {15, 2}, ws, 1).status, PathStatus::StartBlocked);
}

TEST(GridAStar, StartEqualsGoal) {
  Grid grid(3, 3);
  GridAStarWorkspace ws;
  const GridPath path = gridAStar(grid, {1, 1}, {1, 1}, ws);
  ASSERT_TRUE(path.found());
  EXPECT_EQ(path.waypoints.size(), 1u);
  EXPECT_EQ(path.length, 0.0);
}

TEST(Octile, DistanceAndWaypointLength) {
  EXPECT_DOUBLE_EQ(octileDistance(3, -1), 2.0 + std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(octileDistance(Cell{0, 0}, Cell{0, 0}), 0.0);
  const std::vector<Cell> waypoints = {{0, 0}, {3, 1}, {3, 5}};
  EXPECT_DOUBLE_EQ(waypointLength(waypoints), 2.0 + std::sqrt(2.0) + 4.0);
  const auto cells = refineToCells(waypoints);
  ASSERT_EQ(cells.size(), 8u);        // 3 moves then 4 moves, plus the first cell
  EXPECT_EQ(cells[1], (Cell{1, 1}));  // diagonal first
  const auto length = validCellPathLength(Grid(4, 6), cells);
  ASSERT_TRUE(length.has_value());
  EXPECT_DOUBLE_EQ(*length, waypointLength(waypoints));
}

TEST(SnapToFreeCell, PicksNearestWithinRadius) {
  Grid grid(9, 9);
  grid.setBlocked(CellRect{0, 0, 9, 9});
  grid.setBlocked(7, 4, false);  // distance 3 from the centre
  grid.setBlocked(6, 6, false);  // distance sqrt(8) < 3: nearer
  EXPECT_EQ(snapToFreeCell(grid, {4, 4}, 3), (Cell{6, 6}));
  EXPECT_FALSE(snapToFreeCell(grid, {4, 4}, 2).has_value());
  EXPECT_EQ(snapToFreeCell(grid, {7, 4}, 0), (Cell{7, 4}));
}

}  // namespace
}  // namespace sgrl
