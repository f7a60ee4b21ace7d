// Alert areas are a threshold on world distances between cell centres.
#include <gtest/gtest.h>

#include <cmath>

#include "distance_test_support.h"
#include "sgrl/alert_areas.h"

namespace sgrl {
namespace {

using test::bruteForceSquared;
using test::randomGrid;

TEST(AlertAreas, MatchBruteForceForManyRadii) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const double cellSize = seed % 2 ? 0.05 : 1.0;
    const Grid grid = randomGrid(37, 29, 0.03 * static_cast<double>(seed), seed, cellSize);
    const DistanceMap map = DistanceMap::build(grid).value();  // one map serves every radius
    const auto squared = bruteForceSquared(grid, true);
    for (double radius : {0.1, 0.3, 0.75, 2.0})
      for (double safety : {0.0, 0.45, 0.9, 3.3}) {
        const AlertSettings settings{radius * cellSize * 10, safety * cellSize * 10};
        const double threshold = settings.threshold();
        const Grid planning = planningGrid(map, settings);
        ASSERT_EQ(planning.width(), grid.width());
        ASSERT_EQ(planning.height(), grid.height());
        ASSERT_EQ(planning.cellSize(), grid.cellSize());
        ASSERT_EQ(planning.origin(), grid.origin());
        std::size_t expectedCount = 0;
        for (int y = 0; y < grid.height(); ++y)
          for (int x = 0; x < grid.width(); ++x) {
            const double distance = std::sqrt(static_cast<double>(squared[grid.index(x, y)])) * cellSize;
            // Distances equal to the threshold (to rounding) are not alert, by definition.
            const bool alert = grid.free(x, y) && distance < threshold * (1 - 1e-9);
            expectedCount += alert;
            ASSERT_EQ(isAlertCell(map, x, y, settings), alert) << x << "," << y << " t=" << threshold;
            ASSERT_EQ(planning.blocked(x, y), grid.blocked(x, y) || alert);
          }
        EXPECT_EQ(alertCellCount(map, settings), expectedCount);
      }
  }
}

TEST(AlertAreas, DistanceEqualToThresholdIsNotAlert) {
  // 0.3 + 0.9 = 1.2 m = exactly 24 cells of 0.05 m, which binary doubles do not hit exactly.
  Grid grid(60, 3, 0.05);
  grid.setBlocked(0, 1);
  const DistanceMap map = DistanceMap::build(grid, false).value();
  const AlertSettings settings{0.3, 0.9};
  EXPECT_TRUE(isAlertCell(map, 23, 1, settings));
  EXPECT_FALSE(isAlertCell(map, 24, 1, settings));
  EXPECT_FALSE(isAlertCell(map, 0, 1, settings));   // blocked cells are obstacles, not alerts
  EXPECT_FALSE(isAlertCell(map, -1, 1, settings));  // outside the map
  EXPECT_TRUE(planningGrid(map, settings).blocked(23, 1));
  EXPECT_FALSE(planningGrid(map, settings).blocked(24, 1));
}

TEST(AlertAreas, NoObstacleMeansNoAlert) {
  const DistanceMap map = DistanceMap::build(Grid(5, 5), false).value();
  EXPECT_EQ(alertCellCount(map, AlertSettings{100.0, 100.0}), 0u);
  EXPECT_EQ(planningGrid(map, AlertSettings{}).blockedCount(), 0u);
}

TEST(AlertAreas, FollowIncrementalUpdates) {
  DistanceMap map = DistanceMap::build(randomGrid(40, 30, 0.02, 3, 0.1)).value();
  const AlertSettings settings{0.2, 0.15};
  map.setBlocked({18, 13, 21, 16});
  map.setFree({0, 0, 5, 5});
  const DistanceMap rebuilt = DistanceMap::build(map.grid()).value();
  EXPECT_EQ(planningGrid(map, settings), planningGrid(rebuilt, settings));
  EXPECT_EQ(alertCellCount(map, settings), alertCellCount(rebuilt, settings));
}

}  // namespace
}  // namespace sgrl
