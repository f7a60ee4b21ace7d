// The bundled office map: both files agree, match their own tileset properties, and
// meet the design rules (closed outer walls, planning grid connected for radius 0.3
// with alert threshold 1.2 cells).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "import/import_map.h"
#include "test_paths.h"

namespace {

using sgrl::Grid;
using sgrl::tools::importMap;

TEST(OfficeMap, JsonAndTmxAgreeAndFollowTheTileProperties) {
  const std::string tmj = sgrl::test::sourcePath("samples/office/office.tmj");
  auto json = importMap(tmj);
  ASSERT_TRUE(json.ok()) << json.message();
  auto tmx = importMap(sgrl::test::sourcePath("samples/office/office.tmx"));
  ASSERT_TRUE(tmx.ok()) << tmx.message();
  EXPECT_EQ(json->grid, tmx->grid);
  ASSERT_EQ(json->grid.width(), 50);
  ASSERT_EQ(json->grid.height(), 50);

  // Re-derive the blocked cells from the raw JSON: any layer holding a tile whose
  // collision property is true.
  std::ifstream in(tmj);
  const auto doc = nlohmann::json::parse(in);
  std::set<std::uint32_t> colliding;
  for (const auto& tileset : doc["tilesets"])
    for (const auto& tile : tileset["tiles"])
      for (const auto& property : tile["properties"])
        if (property["name"] == "collision" && property["value"] == true)
          colliding.insert(tileset["firstgid"].get<std::uint32_t>() + tile["id"].get<std::uint32_t>());
  ASSERT_FALSE(colliding.empty());
  for (int row = 0; row < 50; ++row)
    for (int x = 0; x < 50; ++x) {
      bool blocked = false;
      for (const auto& layer : doc["layers"])
        blocked =
            blocked || colliding.count(layer["data"][static_cast<std::size_t>(row * 50 + x)].get<std::uint32_t>());
      EXPECT_EQ(json->grid.blocked(x, 49 - row), blocked) << x << "," << row;
    }
}

TEST(OfficeMap, OuterWallsAndConnectedPlanningGrid) {
  auto office = importMap(sgrl::test::sourcePath("samples/office/office.tmj"));
  ASSERT_TRUE(office.ok()) << office.message();
  const Grid& grid = office->grid;
  for (int i = 0; i < 50; ++i) {
    EXPECT_TRUE(grid.blocked(i, 0) && grid.blocked(i, 49) && grid.blocked(0, i) && grid.blocked(49, i)) << i;
  }
  // Planning grid by brute force: a free cell is an alert cell when the centre of some
  // blocked cell (outside the map counts) is nearer than 1.2 cells.
  constexpr double kAlert = 1.2;
  std::vector<bool> open(2500, false);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x) {
      if (grid.blocked(x, y)) continue;
      double nearest = 1e9;
      for (int by = -1; by <= 50; ++by)
        for (int bx = -1; bx <= 50; ++bx)
          if (grid.blocked(bx, by)) nearest = std::min(nearest, std::hypot(bx - x, by - y));
      open[static_cast<std::size_t>(y * 50 + x)] = nearest >= kAlert;
    }
  const auto isOpen = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < 50 && y < 50 && open[static_cast<std::size_t>(y * 50 + x)];
  };
  // Flood fill (8-connected, no corner cutting) from the first open cell.
  std::vector<bool> seen(2500, false);
  std::vector<std::pair<int, int>> stack;
  int openCount = 0;
  for (int i = 0; i < 2500; ++i) openCount += open[static_cast<std::size_t>(i)];
  ASSERT_GT(openCount, 1000);  // rooms, not slivers
  for (int i = 0; i < 2500 && stack.empty(); ++i)
    if (open[static_cast<std::size_t>(i)]) {
      stack.push_back({i % 50, i / 50});
      seen[static_cast<std::size_t>(i)] = true;
    }
  int reached = 0;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    ++reached;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || !isOpen(nx, ny) || seen[static_cast<std::size_t>(ny * 50 + nx)]) continue;
        if (dx != 0 && dy != 0 && (!isOpen(nx, y) || !isOpen(x, ny))) continue;
        seen[static_cast<std::size_t>(ny * 50 + nx)] = true;
        stack.push_back({nx, ny});
      }
  }
  EXPECT_EQ(reached, openCount) << "the planning grid splits into several parts";
}

}  // namespace
