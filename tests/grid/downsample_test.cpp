// Down-sampling against a brute-force recount of every coarse cell's fine cells.
#include <gtest/gtest.h>

#include <random>

#include "sgrl/grid_downsample.h"

namespace {

using sgrl::DownsamplePolicy;
using sgrl::Grid;

Grid randomGrid(int width, int height, double blockedRatio, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution blocked(blockedRatio);
  Grid grid(width, height, 0.05, sgrl::Vec2{-3.0, 7.5});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) grid.setBlocked(x, y, blocked(rng));
  return grid;
}

// Counts by direct loops over the fine cells of coarse cell (cx, cy) that lie in the map.
bool bruteForce(const Grid& fine, int factor, int cx, int cy, DownsamplePolicy policy) {
  int covered = 0, blocked = 0;
  for (int y = cy * factor; y < (cy + 1) * factor; ++y)
    for (int x = cx * factor; x < (cx + 1) * factor; ++x)
      if (fine.inBounds(x, y)) {
        ++covered;
        blocked += fine.blocked(x, y);
      }
  switch (policy) {
    case DownsamplePolicy::AnyBlocked: return blocked > 0;
    case DownsamplePolicy::Majority: return 2 * blocked >= covered;
    case DownsamplePolicy::AllBlocked: return blocked == covered;
  }
  return false;
}

TEST(Downsample, MatchesBruteForceRecount) {
  std::uint64_t seed = 1;
  for (auto [width, height] : {std::pair{17, 11}, {32, 32}, {1, 9}, {40, 3}})
    for (double ratio : {0.05, 0.5, 0.95})
      for (int factor : {1, 2, 3, 4, 5, 8})
        for (auto policy : {DownsamplePolicy::AnyBlocked, DownsamplePolicy::Majority, DownsamplePolicy::AllBlocked}) {
          const Grid fine = randomGrid(width, height, ratio, seed++);
          const Grid coarse = sgrl::downsample(fine, factor, policy);
          SCOPED_TRACE(::testing::Message()
                       << width << "x" << height << " f=" << factor << " policy=" << static_cast<int>(policy));
          ASSERT_EQ(coarse.width(), (width + factor - 1) / factor);
          ASSERT_EQ(coarse.height(), (height + factor - 1) / factor);
          EXPECT_DOUBLE_EQ(coarse.cellSize(), 0.05 * factor);
          EXPECT_EQ(coarse.origin(), fine.origin());
          for (int y = 0; y < coarse.height(); ++y)
            for (int x = 0; x < coarse.width(); ++x)
              EXPECT_EQ(coarse.blocked(x, y), bruteForce(fine, factor, x, y, policy)) << x << "," << y;
        }
}

TEST(Downsample, CoarseCellsCoverTheSameWorldArea) {
  const Grid fine = randomGrid(10, 7, 0.3, 99);
  const Grid coarse = sgrl::downsample(fine, 3);
  // The centre of fine cell (4, 5) lies inside coarse cell (1, 1).
  const sgrl::Cell cell = coarse.worldToCell(fine.cellCenter(4, 5));
  EXPECT_EQ(cell, (sgrl::Cell{1, 1}));
}

TEST(Downsample, FactorBelowOneIsACopy) {
  const Grid fine = randomGrid(6, 4, 0.5, 5);
  EXPECT_EQ(sgrl::downsample(fine, 1), fine);
  EXPECT_EQ(sgrl::downsample(fine, 0), fine);
  EXPECT_EQ(sgrl::downsample(fine, -3), fine);
}

TEST(Downsample, PoliciesOnAKnownBlock) {
  // One 2x2 block with exactly 2 of 4 cells blocked: Any and Majority (ties block) block, All does not.
  Grid fine(2, 2);
  fine.setBlocked(0, 0);
  fine.setBlocked(1, 1);
  EXPECT_TRUE(sgrl::downsample(fine, 2, DownsamplePolicy::AnyBlocked).blocked(0, 0));
  EXPECT_TRUE(sgrl::downsample(fine, 2, DownsamplePolicy::Majority).blocked(0, 0));
  EXPECT_FALSE(sgrl::downsample(fine, 2, DownsamplePolicy::AllBlocked).blocked(0, 0));
}

}  // namespace
