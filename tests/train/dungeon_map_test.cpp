// Dungeon tilemaps (train/dungeon_map.h): seeded, every free tile reachable from every
// other (breadth-first search here), every free tile inside a free square as wide as a
// corridor (so no passage or door is narrower), a blocked border, and clear errors.
#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <vector>

#include "train/dungeon_map.h"

namespace sgrl::tools {
namespace {

std::size_t freeTiles(const Grid& grid) {
  std::size_t free = 0;
  for (std::uint8_t c : grid.cells()) free += c == 0;
  return free;
}

/// Free tiles reached from the first free tile by 4-neighbour steps.
std::size_t reachableFromFirstFree(const Grid& grid) {
  std::vector<char> seen(grid.cellCount(), 0);
  std::deque<std::array<int, 2>> queue;
  for (int y = 0; y < grid.height() && queue.empty(); ++y)
    for (int x = 0; x < grid.width() && queue.empty(); ++x)
      if (!grid.blocked(x, y)) queue.push_back({x, y});
  std::size_t reached = 0;
  while (!queue.empty()) {
    const auto [x, y] = queue.front();
    queue.pop_front();
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(grid.width()) + x;
    if (x < 0 || y < 0 || x >= grid.width() || y >= grid.height() || grid.blocked(x, y) || seen[i]) continue;
    seen[i] = 1;
    ++reached;
    queue.push_back({x + 1, y});
    queue.push_back({x - 1, y});
    queue.push_back({x, y + 1});
    queue.push_back({x, y - 1});
  }
  return reached;
}

/// True when the free tile (x, y) lies in some all-free side x side square.
bool inFreeSquare(const Grid& grid, int x, int y, int side) {
  for (int y0 = y - side + 1; y0 <= y; ++y0)
    for (int x0 = x - side + 1; x0 <= x; ++x0) {
      bool free = true;
      for (int dy = 0; dy < side && free; ++dy)
        for (int dx = 0; dx < side && free; ++dx) free = !grid.blocked(x0 + dx, y0 + dy);
      if (free) return true;
    }
  return false;
}

TEST(DungeonMap, EveryFreeTileIsReachableAndNoPassageIsNarrowerThanACorridor) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    for (int width : {1, 2, 3}) {
      DungeonMapSettings settings;
      settings.corridorWidth = width;
      const Result<Grid> map = dungeonMap(settings, seed);
      ASSERT_TRUE(map.ok()) << map.message();
      const Grid& grid = *map;
      ASSERT_GT(freeTiles(grid), 0u);
      EXPECT_EQ(reachableFromFirstFree(grid), freeTiles(grid)) << "seed " << seed << " corridor width " << width;
      for (int y = 0; y < grid.height(); ++y)
        for (int x = 0; x < grid.width(); ++x) {
          const bool border = x == 0 || y == 0 || x == grid.width() - 1 || y == grid.height() - 1;
          if (border) {
            EXPECT_TRUE(grid.blocked(x, y)) << "border tile " << x << "," << y << " seed " << seed;
          } else if (!grid.blocked(x, y)) {
            EXPECT_TRUE(inFreeSquare(grid, x, y, width))
                << "tile " << x << "," << y << " is in a passage narrower than " << width << " (seed " << seed << ")";
          }
        }
    }
  }
}

TEST(DungeonMap, SameSeedSameMapOtherSeedOtherMap) {
  const Result<Grid> a = dungeonMap({}, 3);
  const Result<Grid> b = dungeonMap({}, 3);
  const Result<Grid> c = dungeonMap({}, 4);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(*a, *b);
  EXPECT_NE(*a, *c);
}

TEST(DungeonMap, BadSettingsNameTheField) {
  DungeonMapSettings narrow;
  narrow.corridorWidth = 5;  // wider than the smallest room (4)
  const Result<Grid> tooWide = dungeonMap(narrow, 1);
  ASSERT_FALSE(tooWide.ok());
  EXPECT_NE(tooWide.message().find("corridorWidth"), std::string::npos) << tooWide.message();
  DungeonMapSettings crowded;
  crowded.width = crowded.height = 16;
  crowded.minRoomSide = crowded.maxRoomSide = 12;
  const Result<Grid> full = dungeonMap(crowded, 1);
  ASSERT_FALSE(full.ok());
  EXPECT_NE(full.message().find("room fits"), std::string::npos) << full.message();
  DungeonMapSettings shares;
  shares.loopShare = 1.5;
  EXPECT_FALSE(dungeonMap(shares, 1).ok());
}

}  // namespace
}  // namespace sgrl::tools
