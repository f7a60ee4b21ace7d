// Boxes dropped on a plan (conventions 9.3) against corridors whose free width is known:
// a box goes only where a strip two robot diameters wide stays free beside it, clear of
// the segment's ends, apart from the other boxes, in a seeded order.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "train/obstacle_drop.h"

namespace sgrl::tools {
namespace {

// A corridor along x: rows 0 and wallRow blocked, free rows 1 .. wallRow - 1 (cells of 1 unit).
Grid corridor(int length, int wallRow) {
  Grid grid(length, wallRow + 1);
  for (int x = 0; x < length; ++x) {
    grid.setBlocked(x, 0);
    grid.setBlocked(x, wallRow);
  }
  return grid;
}

std::vector<DroppedBox> drop(const Grid& grid, const std::vector<Vec2>& plan, int count, std::uint64_t seed = 0) {
  ObstacleDropSettings settings;
  settings.count = count;
  settings.seed = seed;
  return dropBoxesOnPlan(grid, plan, settings, [](const DroppedBox&) { return true; });
}

TEST(ObstacleDrop, NeedsAPassageTwoDiametersWideOnOneSide) {
  // Free y in [1, 5): a 2 x 2 box on y = 3 leaves 1.0 each side, less than 1.2: no box.
  EXPECT_TRUE(drop(corridor(40, 5), {{2.0, 3.0}, {38.0, 3.0}}, 3).empty());
  // Free y in [1, 6): on y = 3.5 it leaves 1.5 each side.
  EXPECT_EQ(drop(corridor(40, 6), {{2.0, 3.5}, {38.0, 3.5}}, 1).size(), 1u);
  // On y = 2.2 it leaves 0.2 below and 2.8 above: one side is enough.
  EXPECT_EQ(drop(corridor(40, 6), {{2.0, 2.2}, {38.0, 2.2}}, 1).size(), 1u);
  // Exactly 1.2 below (0.8 above) is enough: y = 3.2 in free [1, 5).
  EXPECT_EQ(drop(corridor(40, 5), {{2.0, 3.2}, {38.0, 3.2}}, 1).size(), 1u);
  // 1.5 below and 0.5 above: a passage of 1.5 fits, one of 1.51 does not.
  const DroppedBox box{{20.0, 3.5}, 1.0, 1.0, 0};
  EXPECT_TRUE(passageBeside(corridor(40, 5), box, {2.0, 3.5}, {38.0, 3.5}, 1.5, {}));
  EXPECT_FALSE(passageBeside(corridor(40, 5), box, {2.0, 3.5}, {38.0, 3.5}, 1.51, {}));
  // Another box in the strip closes it.
  EXPECT_FALSE(passageBeside(corridor(40, 5), box, {2.0, 3.5}, {38.0, 3.5}, 1.5, {{{20.5, 1.5}, 0.2, 0.2, 0}}));
  // A diagonal segment: the strip is across the segment, not along the axes.
  EXPECT_TRUE(passageBeside(Grid(20, 20), {{10.0, 10.0}, 1.0, 1.0, 0}, {2.0, 2.0}, {18.0, 18.0}, 1.2, {}));
}

TEST(ObstacleDrop, BoxesStayOnTheSegmentClearOfItsEndsAndApart) {
  const std::vector<Vec2> plan{{2.0, 3.5}, {38.0, 3.5}};
  const std::vector<DroppedBox> boxes = drop(corridor(40, 6), plan, 100);
  // Centres on x in [2 + 1.5 + 1, 38 - 1.5 - 1], at least 2 + 1.2 apart: at most 10 fit,
  // and a greedy choice leaves no gap of 2 x 3.2 + 0.5 unused, so at least 5 do.
  ASSERT_GE(boxes.size(), 5u);
  ASSERT_LE(boxes.size(), 10u);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_DOUBLE_EQ(boxes[i].centre.y, 3.5);
    EXPECT_GE(boxes[i].centre.x, 4.5 - 1e-9);
    EXPECT_LE(boxes[i].centre.x, 35.5 + 1e-9);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(std::abs(boxes[i].centre.x - boxes[j].centre.x), 3.2 - 1e-9);
  }
  // A segment too short to hold the box 1.5 clear of both ends gets none.
  EXPECT_TRUE(drop(corridor(40, 6), {{2.0, 3.5}, {6.9, 3.5}}, 3).empty());
  EXPECT_EQ(drop(corridor(40, 6), {{2.0, 3.5}, {7.0, 3.5}}, 3).size(), 1u);
}

TEST(ObstacleDrop, SeededAndRefusalsSkipped) {
  const Grid grid = corridor(40, 6);
  const std::vector<Vec2> plan{{2.0, 3.5}, {38.0, 3.5}};
  std::set<double> firsts;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const std::vector<DroppedBox> a = drop(grid, plan, 2, seed), b = drop(grid, plan, 2, seed);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].centre, b[i].centre);
    firsts.insert(a.front().centre.x);
  }
  EXPECT_GT(firsts.size(), 1u);
  // A scene that refuses every other box: the refused ones are skipped, the count is still met.
  ObstacleDropSettings settings;
  settings.count = 2;
  int offered = 0;
  const std::vector<DroppedBox> placed =
      dropBoxesOnPlan(grid, plan, settings, [&](const DroppedBox&) { return ++offered % 2 == 0; });
  EXPECT_EQ(placed.size(), 2u);
  EXPECT_GE(offered, 4);
}

TEST(ObstacleDrop, LongSegments) {
  const std::vector<Vec2> plan{{0.0, 0.0}, {3.0, 4.0}, {3.0, 5.0}, {3.0, 13.0}};
  EXPECT_EQ(longSegments(plan, 5.0), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(longSegments(plan, 8.0), (std::vector<std::size_t>{2}));
  EXPECT_TRUE(longSegments({{1.0, 1.0}}, 0.0).empty());
}

}  // namespace
}  // namespace sgrl::tools
