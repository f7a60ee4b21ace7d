// The map geometry: merged rectangles cover exactly the blocked cells; the boundary
// blocks everything outside the map; overlap and rays agree with cell-level truth.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <random>

#include "geometry_oracle.h"
#include "sgrl/physics_scene.h"
#include "test_maps.h"
#include "test_paths.h"

namespace sgrl {
namespace {

// Counts how many rectangles cover each cell; exact cover = 1 on blocked, 0 on free.
void expectExactCover(const Grid& grid, const std::vector<CellRect>& rects) {
  std::vector<int> cover(grid.cellCount(), 0);
  for (const CellRect& r : rects) {
    ASSERT_FALSE(r.empty());
    ASSERT_GE(r.x0, 0);
    ASSERT_GE(r.y0, 0);
    ASSERT_LE(r.x1, grid.width());
    ASSERT_LE(r.y1, grid.height());
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) ++cover[grid.index(x, y)];
  }
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      ASSERT_EQ(cover[grid.index(x, y)], grid.blocked(x, y) ? 1 : 0) << "cell " << x << "," << y;
}

TEST(StaticGeometry, MergedRectanglesCoverExactlyTheBlockedCellsOfRandomMaps) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Grid grid = test::randomGrid(17 + static_cast<int>(seed), 23, 0.05 * static_cast<double>(seed % 10), seed);
    expectExactCover(grid, mergeBlockedCells(grid));
  }
  expectExactCover(Grid(0, 0), mergeBlockedCells(Grid(0, 0)));
  Grid full(7, 5);
  full.setBlocked(CellRect{0, 0, 7, 5});
  EXPECT_EQ(mergeBlockedCells(full).size(), 1u);
}

TEST(StaticGeometry, RealMapNeedsFarFewerFixturesThanBlockedCells) {
  const std::string path = test::mapPath("movingai/den520d.map");
  if (path.empty()) GTEST_SKIP() << "den520d.map not found";
  const Grid grid = test::readMovingAiMap(path);
  ASSERT_GT(grid.cellCount(), 0u);
  const PhysicsScene scene(grid);
  expectExactCover(grid, scene.staticRects());
  // One fixture per merged rectangle plus the four boundary boxes.
  EXPECT_EQ(scene.broadPhaseShapeCount(), scene.mapFixtureCount() + 4);
  EXPECT_LT(scene.mapFixtureCount() * 10, grid.blockedCount())
      << scene.mapFixtureCount() << " fixtures for " << grid.blockedCount() << " blocked cells";
}

// With cell size s, a disk at a free cell's centre of radius 0.45 s touches nothing;
// of radius 0.55 s it reaches exactly the 4-neighbours (diagonal corners are 0.707 s away).
void expectOverlapsMatchCells(const Grid& grid) {
  const PhysicsScene scene(grid);
  const double s = grid.cellSize();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Vec2 c = grid.cellCenter(x, y);
      if (grid.blocked(x, y)) {
        const auto contact = scene.diskOverlap(c, 0.01 * s);
        ASSERT_TRUE(contact.has_value()) << x << "," << y;
        EXPECT_EQ(contact->kind, BodyKind::Map);
        continue;
      }
      ASSERT_FALSE(scene.overlapsDisk(c, 0.45 * s)) << x << "," << y;
      const bool neighbourBlocked =
          grid.blocked(x - 1, y) || grid.blocked(x + 1, y) || grid.blocked(x, y - 1) || grid.blocked(x, y + 1);
      ASSERT_EQ(scene.overlapsDisk(c, 0.55 * s), neighbourBlocked) << x << "," << y;
    }
  }
}

TEST(StaticGeometry, DiskOverlapsMatchTheCellsOnARandomMapWithOffsetOrigin) {
  expectOverlapsMatchCells(test::randomGrid(40, 30, 0.3, 99, 0.5, {-3.0, 2.0}));
}

TEST(StaticGeometry, DiskOverlapsMatchTheCellsOnARealMap) {
  const std::string path = test::mapPath("movingai/den520d.map");
  if (path.empty()) GTEST_SKIP() << "den520d.map not found";
  expectOverlapsMatchCells(test::readMovingAiMap(path));
}

TEST(StaticGeometry, RaysMatchBruteForceOverCells) {
  const Grid grid = test::randomGrid(30, 25, 0.15, 5, 0.8, {1.0, -4.0});
  const PhysicsScene scene(grid);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> cellX(0, grid.width() - 1), cellY(0, grid.height() - 1);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), jitter(-0.3, 0.3);
  int checked = 0;
  while (checked < 500) {
    const int x = cellX(rng), y = cellY(rng);
    if (grid.blocked(x, y)) continue;
    const Vec2 c = grid.cellCenter(x, y);
    const Vec2 o{c.x + jitter(rng) * grid.cellSize(), c.y + jitter(rng) * grid.cellSize()};
    const double a = angle(rng);
    const Vec2 d{std::cos(a), std::sin(a)};
    const double range = 6.0;
    const double expected = std::min(range, test::rayGridBruteForce(o, d, grid));
    ASSERT_NEAR(scene.rayDistance(o, d, range), expected, 1e-4) << "from " << o.x << "," << o.y << " angle " << a;
    ++checked;
  }
}

TEST(StaticGeometry, OutsideTheMapIsBlocked) {
  const Grid grid(5, 4, 1.0, {10.0, 20.0});  // all free
  const PhysicsScene scene(grid);
  EXPECT_EQ(scene.mapFixtureCount(), 0u);
  EXPECT_FALSE(scene.overlapsDisk({12.5, 22.0}, 0.3));
  const auto left = scene.diskOverlap({10.29, 22.0}, 0.3);
  ASSERT_TRUE(left.has_value());
  EXPECT_EQ(left->kind, BodyKind::Boundary);
  EXPECT_FALSE(scene.overlapsDisk({10.31, 22.0}, 0.3));
  EXPECT_TRUE(scene.overlapsDisk({14.71, 22.0}, 0.3));  // right edge at x = 15
  EXPECT_FALSE(scene.overlapsDisk({14.69, 22.0}, 0.3));
  EXPECT_TRUE(scene.overlapsDisk({12.0, 20.29}, 0.3));  // bottom edge at y = 20
  EXPECT_TRUE(scene.overlapsDisk({12.0, 23.71}, 0.3));  // top edge at y = 24
  EXPECT_TRUE(scene.overlapsDisk({9.0, 19.0}, 0.3));    // fully outside, past a corner
  EXPECT_TRUE(scene.overlapsDisk({12.0, 26.0}, 0.3));   // fully outside, above
  EXPECT_TRUE(scene.insideMap({10.0, 20.0}));
  EXPECT_FALSE(scene.insideMap({15.0, 22.0}));

  const auto hit = scene.rayCast({11.0, 22.0}, {20.0, 22.0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, BodyKind::Boundary);
  EXPECT_NEAR(hit->distance, 4.0, 1e-5);
  EXPECT_NEAR(hit->point.x, 15.0, 1e-5);
  EXPECT_NEAR(hit->normal.x, -1.0, 1e-6);
  EXPECT_NEAR(scene.rayDistance({11.0, 22.0}, {0.0, -1.0}, 5.0), 2.0, 1e-5);
  EXPECT_DOUBLE_EQ(scene.rayDistance({12.5, 22.0}, {1.0, 0.0}, 1.0), 1.0);  // capped, nothing within 1
}

TEST(StaticGeometry, EmptyGridGivesAnEmptyScene) {
  const PhysicsScene scene{Grid{}};
  EXPECT_EQ(scene.mapFixtureCount(), 0u);
  EXPECT_FALSE(scene.overlapsDisk({0.0, 0.0}, 1.0));
  EXPECT_DOUBLE_EQ(scene.rayDistance({0.0, 0.0}, {1.0, 0.0}, 5.0), 5.0);
}

}  // namespace
}  // namespace sgrl
