// After any sequence of setBlocked/setFree the map must equal a full rebuild exactly.
#include <gtest/gtest.h>

#include <random>

#include "distance_test_support.h"
#include "sgrl/distance_map.h"

namespace sgrl {
namespace {

using test::bruteForceSquared;
using test::firstMismatch;
using test::randomGrid;

::testing::AssertionResult equalsFullRebuild(const DistanceMap& map) {
  const DistanceMap rebuilt = DistanceMap::build(map.grid(), map.outsideIsBlocked()).value();
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      if (map.squaredCellDistance(x, y) != rebuilt.squaredCellDistance(x, y))
        return ::testing::AssertionFailure()
               << "cell (" << x << ", " << y << "): incremental " << map.squaredCellDistance(x, y) << ", rebuild "
               << rebuilt.squaredCellDistance(x, y);
  return ::testing::AssertionSuccess();
}

// A random rect: single cells, 3x3 blocks, larger and border-crossing ones.
CellRect randomRect(std::mt19937_64& rng, int width, int height) {
  std::uniform_int_distribution<int> kind(0, 9), px(-3, width + 2), py(-3, height + 2);
  const int x = px(rng), y = py(rng);
  switch (kind(rng)) {
    case 0:
    case 1:
    case 2: return {x, y, x + 1, y + 1};
    case 3:
    case 4:
    case 5: return {x - 1, y - 1, x + 2, y + 2};
    case 6: {
      std::uniform_int_distribution<int> side(1, 8);
      return {x, y, x + side(rng), y + side(rng)};
    }
    case 7: return {x, y, x + width / 2 + 1, y + 1};  // long thin rows/columns
    case 8: return {x, y, x + 1, y + height / 2 + 1};
    default: return {-1, y, width + 1, y + 2};  // crosses the whole map
  }
}

void runRandomSequence(const Grid& start, bool outside, std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  DistanceMap map = DistanceMap::build(start, outside).value();
  std::bernoulli_distribution block(0.5);
  for (int step = 0; step < steps; ++step) {
    const CellRect rect = randomRect(rng, start.width(), start.height());
    const bool blocking = block(rng);
    if (blocking)
      map.setBlocked(rect);
    else
      map.setFree(rect);
    ASSERT_TRUE(equalsFullRebuild(map)) << "seed " << seed << " step " << step
                                        << (blocking ? " setBlocked" : " setFree") << " [" << rect.x0 << "," << rect.x1
                                        << ")x[" << rect.y0 << "," << rect.y1 << ")";
    // The grid the map reflects is the start grid with the same edits applied.
  }
}

TEST(DistanceMapIncremental, RandomSequencesEqualFullRebuild) {
  const int sizes[][2] = {{1, 1}, {1, 9}, {12, 1}, {7, 5}, {16, 16}, {31, 20}, {45, 33}};
  const double densities[] = {0.0, 0.03, 0.15, 0.4, 0.8};
  std::uint64_t seed = 1000;
  for (const auto& size : sizes)
    for (double density : densities)
      for (bool outside : {true, false}) {
        ++seed;
        runRandomSequence(randomGrid(size[0], size[1], density, seed), outside, seed, 40);
        if (HasFatalFailure()) return;
      }
}

TEST(DistanceMapIncremental, ToggleTheSameCellsRepeatedly) {
  for (bool outside : {true, false}) {
    DistanceMap map = DistanceMap::build(randomGrid(29, 23, 0.05, 5), outside).value();
    const CellRect rects[] = {{10, 10, 11, 11}, {9, 9, 12, 12}, {0, 0, 3, 3}, {26, 20, 29, 23}, {14, 0, 15, 23}};
    for (int round = 0; round < 6; ++round)
      for (const CellRect& rect : rects) {
        map.setBlocked(rect);
        ASSERT_TRUE(equalsFullRebuild(map)) << "round " << round;
        map.setFree(rect);
        ASSERT_TRUE(equalsFullRebuild(map)) << "round " << round;
      }
  }
}

TEST(DistanceMapIncremental, SparseObstaclesStressExactness) {
  // Isolated single obstacles far apart are where nearest-obstacle propagation goes
  // wrong (ties and obstacle shadows).
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const int width = 36, height = 30;
    DistanceMap map = DistanceMap::build(Grid(width, height), trial % 2 == 0).value();
    std::uniform_int_distribution<int> px(0, width - 1), py(0, height - 1);
    for (int step = 0; step < 25; ++step) {
      const CellRect cell{px(rng), py(rng), 0, 0};
      const CellRect rect{cell.x0, cell.y0, cell.x0 + 1, cell.y0 + 1};
      if (step % 3 == 2)
        map.setFree(rect);
      else
        map.setBlocked(rect);
      ASSERT_TRUE(equalsFullRebuild(map)) << "trial " << trial << " step " << step;
    }
    // The rebuild itself is checked against brute force in full_build_test; once per
    // trial compare the incremental map with brute force directly too.
    ASSERT_EQ(firstMismatch(map, bruteForceSquared(map.grid(), map.outsideIsBlocked())), -1) << "trial " << trial;
  }
}

TEST(DistanceMapIncremental, SparseLargerMapsEqualFullRebuild) {
  // Few obstacles and long distances: many near-ties between far obstacles.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    runRandomSequence(randomGrid(70, 55, 0.002 * static_cast<double>(seed), seed, 0.05), seed % 2 == 0, seed, 60);
    if (HasFatalFailure()) return;
  }
}

TEST(DistanceMapIncremental, RebuildIntoOtherShapesThenUpdate) {
  DistanceMap map = DistanceMap::build(randomGrid(20, 10, 0.1, 1)).value();
  map.setFree({0, 0, 20, 10});
  for (const auto& [width, height] : {std::pair{10, 20}, std::pair{25, 4}, std::pair{25, 4}, std::pair{3, 30}}) {
    ASSERT_TRUE(map.rebuild(randomGrid(width, height, 0.1, static_cast<std::uint64_t>(width * 100 + height))).ok());
    ASSERT_TRUE(equalsFullRebuild(map));
    map.setBlocked({1, 1, 3, 3});
    ASSERT_TRUE(equalsFullRebuild(map));
    map.setFree({0, 0, width, height / 2});
    ASSERT_TRUE(equalsFullRebuild(map)) << width << "x" << height;
  }
}

TEST(DistanceMapIncremental, EditsReachTheGrid) {
  DistanceMap map = DistanceMap::build(Grid(8, 6)).value();
  map.setBlocked({2, 1, 4, 3});
  EXPECT_TRUE(map.grid().blocked(2, 1));
  EXPECT_TRUE(map.grid().blocked(3, 2));
  EXPECT_FALSE(map.grid().blocked(4, 2));
  EXPECT_EQ(map.squaredCellDistance(3, 2), 0);
  map.setFree({3, 2, 4, 3});
  EXPECT_FALSE(map.grid().blocked(3, 2));
  EXPECT_EQ(map.squaredCellDistance(3, 2), 1);
  // Out-of-map and empty rects change nothing.
  map.setBlocked({-5, -5, -1, 3});
  map.setFree({4, 4, 4, 9});
  EXPECT_EQ(map.grid().blockedCount(), 3u);
  EXPECT_TRUE(equalsFullRebuild(map));
}

TEST(DistanceMapIncremental, StatsShowALocalUpdate) {
  Grid grid(200, 200);
  DistanceMap map = DistanceMap::build(grid).value();
  map.setBlocked({100, 100, 103, 103});
  const DistanceUpdateStats blocked = map.lastUpdateStats();
  EXPECT_GT(blocked.changedCells, 9u);
  EXPECT_LT(blocked.floodCells, grid.cellCount());
  map.setFree({100, 100, 103, 103});
  const DistanceUpdateStats freed = map.lastUpdateStats();
  EXPECT_EQ(freed.changedCells, blocked.changedCells);  // exactly the same cells go back
  EXPECT_LT(freed.recomputedCells, grid.cellCount());
  EXPECT_TRUE(equalsFullRebuild(map));
  map.setFree({100, 100, 103, 103});  // already free: nothing to do
  EXPECT_EQ(map.lastUpdateStats().floodCells, 0u);
}

}  // namespace
}  // namespace sgrl
