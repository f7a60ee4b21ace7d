// Frames: row 0 is the bottom row, world distances run between cell centres, and the
// distance map commutes with flipping or transposing the grid.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "distance_test_support.h"
#include "sgrl/distance_map.h"

namespace sgrl {
namespace {

using test::randomGrid;

// Applies a cell mapping (x, y) -> (x', y') to a grid of the given output size.
Grid remapped(const Grid& grid, int width, int height, const std::function<Cell(int, int)>& map) {
  Grid out(width, height, grid.cellSize(), grid.origin());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.blocked(x, y)) {
        const Cell c = map(x, y);
        out.setBlocked(c.x, c.y);
      }
  return out;
}

TEST(DistanceMapFrames, BottomLeftObstacleIsAtRowZero) {
  Grid grid(12, 9, 0.5, Vec2{2.0, -1.0});
  const Cell obstacle = grid.worldToCell(Vec2{2.1, -0.9});  // just inside the bottom-left corner
  ASSERT_EQ(obstacle, (Cell{0, 0}));
  grid.setBlocked(obstacle.x, obstacle.y);
  const DistanceMap map = DistanceMap::build(grid, false).value();
  EXPECT_EQ(map.squaredCellDistance(0, 0), 0);
  EXPECT_EQ(map.squaredCellDistance(0, 1), 1);
  EXPECT_EQ(map.squaredCellDistance(0, 8), 64);  // top-left is the far end of the column
  // World distance from a point's cell to the obstacle, measured between world centres.
  const Cell probe = grid.worldToCell(Vec2{4.3, 2.7});
  const Vec2 a = grid.cellCenter(probe.x, probe.y), b = grid.cellCenter(0, 0);
  EXPECT_NEAR(map.distance(probe.x, probe.y), std::hypot(a.x - b.x, a.y - b.y), 1e-12);
  EXPECT_LT(b.y, a.y);
}

TEST(DistanceMapFrames, SymmetricUnderFlipsAndTranspose) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Grid grid = randomGrid(23 + static_cast<int>(seed), 17, 0.04 * static_cast<double>(seed % 5), seed);
    const int w = grid.width(), h = grid.height();
    for (bool outside : {true, false}) {
      const auto mapOf = [&](const Grid& g) { return DistanceMap::build(g, outside).value(); };
      const DistanceMap original = mapOf(grid);
      const DistanceMap flippedY = mapOf(remapped(grid, w, h, [&](int x, int y) { return Cell{x, h - 1 - y}; }));
      const DistanceMap flippedX = mapOf(remapped(grid, w, h, [&](int x, int y) { return Cell{w - 1 - x, y}; }));
      const DistanceMap transposed = mapOf(remapped(grid, h, w, [&](int x, int y) { return Cell{y, x}; }));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const std::int32_t want = original.squaredCellDistance(x, y);
          ASSERT_EQ(flippedY.squaredCellDistance(x, h - 1 - y), want) << "seed " << seed;
          ASSERT_EQ(flippedX.squaredCellDistance(w - 1 - x, y), want) << "seed " << seed;
          ASSERT_EQ(transposed.squaredCellDistance(y, x), want) << "seed " << seed;
        }
    }
  }
}

TEST(DistanceMapFrames, IncrementalUpdatesCommuteWithFlipping) {
  const Grid grid = randomGrid(30, 21, 0.05, 9);
  const int w = grid.width(), h = grid.height();
  DistanceMap original = DistanceMap::build(grid).value();
  DistanceMap flipped = DistanceMap::build(remapped(grid, w, h, [&](int x, int y) {
                          return Cell{x, h - 1 - y};
                        })).value();
  const CellRect rects[] = {{4, 2, 7, 5}, {0, 0, 1, 1}, {12, 15, 20, 17}, {4, 2, 7, 5}};
  bool block = true;
  for (const CellRect& r : rects) {
    const CellRect mirrored{r.x0, h - r.y1, r.x1, h - r.y0};
    if (block) {
      original.setBlocked(r);
      flipped.setBlocked(mirrored);
    } else {
      original.setFree(r);
      flipped.setFree(mirrored);
    }
    block = !block;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        ASSERT_EQ(flipped.squaredCellDistance(x, h - 1 - y), original.squaredCellDistance(x, y));
  }
}

}  // namespace
}  // namespace sgrl
