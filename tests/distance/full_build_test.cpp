// The full build must equal brute force exactly on every cell.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "distance_test_support.h"
#include "sgrl/distance_map.h"

namespace sgrl {
namespace {

using test::bruteForceSquared;
using test::firstMismatch;
using test::randomGrid;

void expectMatchesBruteForce(const Grid& grid, bool outsideIsBlocked) {
  const DistanceMap map = DistanceMap::build(grid, outsideIsBlocked).value();
  const auto expected = bruteForceSquared(grid, outsideIsBlocked);
  const long long mismatch = firstMismatch(map, expected);
  ASSERT_EQ(mismatch, -1) << grid.width() << "x" << grid.height() << " outside=" << outsideIsBlocked << " cell ("
                          << mismatch % std::max(grid.width(), 1) << ", " << mismatch / std::max(grid.width(), 1)
                          << "): got " << map.squaredCellDistances()[static_cast<std::size_t>(mismatch)] << ", want "
                          << expected[static_cast<std::size_t>(mismatch)];
}

TEST(DistanceMapFullBuild, MatchesBruteForceOnRandomMaps) {
  const int sizes[][2] = {{1, 1}, {1, 7}, {9, 1}, {2, 3}, {5, 5}, {17, 11}, {32, 24}, {40, 41}};
  const double densities[] = {0.0, 0.01, 0.05, 0.2, 0.5, 0.9};
  std::uint64_t seed = 1;
  for (const auto& size : sizes)
    for (double density : densities)
      for (int repeat = 0; repeat < 2; ++repeat, ++seed)
        for (bool outside : {true, false}) {
          SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density);
          expectMatchesBruteForce(randomGrid(size[0], size[1], density, seed), outside);
        }
}

TEST(DistanceMapFullBuild, EmptyMapIsDistanceToTheBorder) {
  const Grid grid(23, 14);
  expectMatchesBruteForce(grid, true);
  const DistanceMap map = DistanceMap::build(grid).value();
  // Cell (0, 7) is one cell from column -1; cell (11, 6) is 7 rows from row -1, 8
  // from row 14 and 12 columns from either side.
  EXPECT_EQ(map.squaredCellDistance(0, 7), 1);
  EXPECT_EQ(map.squaredCellDistance(11, 6), 7 * 7);  // rows -1 and 14 are 7 and 8 away
}

TEST(DistanceMapFullBuild, NoObstacleAtAllWhenOutsideIsFree) {
  const DistanceMap map = DistanceMap::build(Grid(6, 4), false).value();
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) {
      EXPECT_EQ(map.squaredCellDistance(x, y), DistanceMap::kNoObstacle);
      EXPECT_TRUE(std::isinf(map.distance(x, y)));
    }
  EXPECT_TRUE(std::isinf(map.maxDistance()));
}

TEST(DistanceMapFullBuild, FullyBlockedMapIsZero) {
  Grid grid(13, 7);
  grid.setBlocked(CellRect{0, 0, 13, 7});
  for (bool outside : {true, false}) {
    const DistanceMap map = DistanceMap::build(grid, outside).value();
    for (std::int32_t value : map.squaredCellDistances()) EXPECT_EQ(value, 0);
    EXPECT_EQ(map.maxDistance(), 0.0);
  }
}

TEST(DistanceMapFullBuild, ZeroSizedMap) {
  const DistanceMap map = DistanceMap::build(Grid(0, 0)).value();
  EXPECT_EQ(map.width(), 0);
  EXPECT_EQ(map.maxDistance(), 0.0);
  EXPECT_EQ(map.squaredCellDistance(0, 0), 0);  // outside counts as blocked
}

TEST(DistanceMapFullBuild, WorldUnitsScaleWithCellSize) {
  const Grid grid = randomGrid(19, 13, 0.05, 77, 0.05);
  const DistanceMap map = DistanceMap::build(grid).value();
  const auto expected = bruteForceSquared(grid, true);
  double largest = 0.0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      // Independent world-unit distance: between cell centres in world coordinates.
      const double want = std::sqrt(static_cast<double>(expected[grid.index(x, y)])) * 0.05;
      EXPECT_NEAR(map.distance(x, y), want, 1e-12);
      largest = std::max(largest, want);
    }
  EXPECT_NEAR(map.maxDistance(), largest, 1e-12);
}

TEST(DistanceMapFullBuild, WorldDistanceBetweenCellCentres) {
  Grid grid(10, 8, 0.25, Vec2{-3.0, 2.0});
  grid.setBlocked(2, 3);
  const DistanceMap map = DistanceMap::build(grid, false).value();
  const Vec2 a = grid.cellCenter(7, 6), b = grid.cellCenter(2, 3);
  EXPECT_NEAR(map.distance(7, 6), std::hypot(a.x - b.x, a.y - b.y), 1e-12);
}

TEST(DistanceMapFullBuild, RejectsOversizedGrid) {
  const Result<DistanceMap> built = DistanceMap::build(Grid(DistanceMap::kMaxSide + 1, 1));
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.code(), ErrorCode::BadArgument);
  EXPECT_NE(built.message().find(std::to_string(DistanceMap::kMaxSide + 1) + " x 1 cells"), std::string::npos)
      << built.message();
  EXPECT_NE(built.message().find(std::to_string(DistanceMap::kMaxSide)), std::string::npos) << built.message();
  EXPECT_NE(built.message().find("downsample"), std::string::npos) << built.message();
}

TEST(DistanceMapFullBuild, RebuildRejectsOversizedGridAndKeepsTheMap) {
  DistanceMap map = DistanceMap::build(Grid(4, 3)).value();
  const Status rebuilt = map.rebuild(Grid(1, DistanceMap::kMaxSide + 1));
  ASSERT_FALSE(rebuilt.ok());
  EXPECT_EQ(rebuilt.code(), ErrorCode::BadArgument);
  EXPECT_EQ(map.width(), 4);
  EXPECT_EQ(map.height(), 3);
}

}  // namespace
}  // namespace sgrl
