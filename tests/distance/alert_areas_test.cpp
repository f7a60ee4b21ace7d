// Alert areas are a threshold on world distances between cell centres, or from a cell's
// centre to the blocked cells' squares (ClearanceRule::CellFaces). Truth: brute force
// over every blocked cell (and the ring outside the map), in doubles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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

/// World distance from each cell centre to the nearest blocked cell's square (the ring
/// of outside cells included when outsideIsBlocked), by checking every one.
std::vector<double> bruteForceFaceDistances(const Grid& grid, bool outsideIsBlocked) {
  std::vector<Cell> obstacles;
  for (int y = -1; y <= grid.height(); ++y)
    for (int x = -1; x <= grid.width(); ++x)
      if (grid.inBounds(x, y) ? grid.blocked(x, y) : outsideIsBlocked) obstacles.push_back({x, y});
  std::vector<double> result(grid.cellCount(), std::numeric_limits<double>::infinity());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      for (const Cell& o : obstacles) {
        // The nearest point of square [o.x, o.x + 1] x [o.y, o.y + 1] to the centre.
        const double cx = x + 0.5, cy = y + 0.5;
        const double dx = cx - std::clamp(cx, static_cast<double>(o.x), o.x + 1.0);
        const double dy = cy - std::clamp(cy, static_cast<double>(o.y), o.y + 1.0);
        double& best = result[grid.index(x, y)];
        best = std::min(best, std::hypot(dx, dy) * grid.cellSize());
      }
  return result;
}

TEST(AlertAreas, FaceRuleMatchesBruteForceAndContainsTheCentreRule) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const double cellSize = seed % 2 ? 0.2 : 1.0;
    const bool outsideIsBlocked = seed % 3 != 0;
    const Grid grid = randomGrid(31, 23, 0.03 * static_cast<double>(seed), seed, cellSize);
    const DistanceMap map = DistanceMap::build(grid, outsideIsBlocked).value();
    const std::vector<double> faces = bruteForceFaceDistances(grid, outsideIsBlocked);
    std::size_t onlyByFaces = 0;
    for (double radius : {0.1, 0.3, 0.75, 2.0})
      // 0.3 + 0.02 makes 1.6 cells: 4 t^2 = 10.24 lies between two reachable sums (9 + 1).
      for (double safety : {0.0, 0.02, 0.1, 0.45, 1.3}) {
        const AlertSettings centres{radius * cellSize * 5, safety * cellSize * 5};
        AlertSettings settings = centres;
        settings.clearance = ClearanceRule::CellFaces;
        const double threshold = settings.threshold();
        const Grid planning = planningGrid(map, settings);
        std::size_t expectedCount = 0;
        for (int y = 0; y < grid.height(); ++y)
          for (int x = 0; x < grid.width(); ++x) {
            const bool alert = grid.free(x, y) && faces[grid.index(x, y)] < threshold * (1 - 1e-9);
            expectedCount += alert;
            ASSERT_EQ(isAlertCell(map, x, y, settings), alert)
                << x << "," << y << " t=" << threshold << " face distance " << faces[grid.index(x, y)];
            ASSERT_EQ(planning.blocked(x, y), grid.blocked(x, y) || alert);
            // A face is never farther than the centre of its cell.
            if (isAlertCell(map, x, y, centres)) {
              ASSERT_TRUE(alert) << x << "," << y;
            }
            onlyByFaces += alert && !isAlertCell(map, x, y, centres);
          }
        EXPECT_EQ(alertCellCount(map, settings), expectedCount);
      }
    EXPECT_GT(onlyByFaces, 0u) << "the face rule added no alert cell: the test does not tell the rules apart";
  }
}

TEST(AlertAreas, TheFaceRuleKeepsTheThresholdFromAWallFace) {
  // A wall cell at x = 0 of 0.2 m cells: its face is at 0.2 m. Radius 0.3 + safety 0.1:
  // by centres the cell at x = 2 (centre 0.5 m, 0.4 m from the wall's centre) is free,
  // but its centre is only 0.3 m from the face; by faces it is alert and x = 3 is free.
  Grid grid(10, 3, 0.2);
  for (int y = 0; y < 3; ++y) grid.setBlocked(0, y);
  const DistanceMap map = DistanceMap::build(grid, false).value();
  AlertSettings settings{0.3, 0.1};
  EXPECT_FALSE(isAlertCell(map, 2, 1, settings));
  settings.clearance = ClearanceRule::CellFaces;
  EXPECT_TRUE(isAlertCell(map, 2, 1, settings));
  EXPECT_FALSE(isAlertCell(map, 3, 1, settings));  // 0.5 m from the face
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
