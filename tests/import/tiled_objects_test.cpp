// Tiled object layers (rectangles, rotated rectangles, polygons, ellipses, filtered
// spawn points) and the "no silent nonsense" rule, on maps this test writes in JSON and
// TMX. Every cell is checked against the shapes' own inside tests sampled densely (a
// tolerance band only where a shape's boundary passes near), or against the exact
// overlap area for axis-aligned rectangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "coverage_verdict.h"
#include "import/import_map.h"
#include "test_paths.h"
#include "tiled_object_writer.h"

namespace {

namespace to = sgrl::test::tiled_objects;
using sgrl::tools::importMap;
using sgrl::tools::ImportOptions;
using sgrl::tools::TiledCoverage;

constexpr int kSamples = 48;             // per cell side
constexpr double kHalfTolerance = 0.05;  // sampled area error bound for the shapes below (boundary / kSamples)
constexpr double kNearMargin = 0.05;     // tiles: "any" expects free only this far from every counted shape

std::vector<std::uint32_t> filled(int count, std::uint32_t gid) {
  return std::vector<std::uint32_t>(static_cast<std::size_t>(count), gid);
}

// A Ground layer full of tiles and a sparse Trees layer, as in a top-down game.
to::Map groundAndTrees(int width, int height) {
  to::Map map;
  map.width = width;
  map.height = height;
  std::vector<std::uint32_t> trees = filled(width * height, 0);
  for (std::size_t i = 0; i < trees.size(); i += 7) trees[i] = 2;
  map.tileLayers = {{"Ground", filled(width * height, 1)}, {"Trees", trees}};
  return map;
}

std::string writeMap(const to::Map& map, bool tmx, const std::string& test) {
  const std::string path = sgrl::test::scratchDir("tiled_objects_" + test) + (tmx ? "/map.tmx" : "/map.tmj");
  to::writeFile(path, tmx ? to::toTmx(map) : to::toJson(map));
  return path;
}

bool counted(const to::Object& object, const std::vector<std::string>& filters) {
  return filters.empty() || std::find(filters.begin(), filters.end(), object.name) != filters.end() ||
         std::find(filters.begin(), filters.end(), object.type) != filters.end();
}

// Sampled share of tile cell (column, row) (rows down) inside the object, over the cell
// grown by `margin` tiles on each side.
double sampledShare(const to::Map& map, const to::ObjectLayer& layer, const to::Object& object, int column, int row,
                    double margin) {
  int inside = 0;
  const double span = 1.0 + 2.0 * margin;
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < kSamples; ++j) {
      const double tx = column - margin + (i + 0.5) * span / kSamples;
      const double ty = row - margin + (j + 0.5) * span / kSamples;
      inside += to::insideObject(object, tx * map.tileWidth - layer.offsetX - map.groupOffsetX,
                                 ty * map.tileHeight - layer.offsetY - map.groupOffsetY);
    }
  return static_cast<double>(inside) / (kSamples * kSamples);
}

using Verdict = sgrl::test::CoverageVerdict;

// Every cell of the imported grid against the sampled truth of the counted objects.
Verdict checkAgainstShapes(const sgrl::Grid& grid, const to::Map& map, const std::vector<std::string>& filters,
                           TiledCoverage coverage) {
  Verdict verdict;
  for (int row = 0; row < map.height; ++row)
    for (int column = 0; column < map.width; ++column) {
      bool mustBlock = false, mayBlock = false;
      for (const to::ObjectLayer& layer : map.objectLayers)
        for (const to::Object& object : layer.objects) {
          if (!counted(object, filters)) continue;
          const double share = sampledShare(map, layer, object, column, row, 0.0);
          if (coverage == TiledCoverage::Any) {
            mustBlock |= share > 0.0;
            mayBlock |= share > 0.0 || sampledShare(map, layer, object, column, row, kNearMargin) > 0.0;
          } else {
            mustBlock |= share >= 0.5 + kHalfTolerance;
            mayBlock |= share > 0.5 - kHalfTolerance;
          }
        }
      verdict.record(grid.blocked(column, map.height - 1 - row), mustBlock, mayBlock, column, row);
    }
  return verdict;
}

void importAndCheck(const to::Map& map, const std::string& test, const std::vector<std::string>& filters,
                    const std::string& layer = "") {
  for (bool tmx : {false, true})
    for (TiledCoverage coverage : {TiledCoverage::Any, TiledCoverage::Half}) {
      SCOPED_TRACE(std::string(tmx ? "tmx" : "json") + (coverage == TiledCoverage::Any ? " any" : " half"));
      ImportOptions options;
      options.tiledCollisionLayer = layer;
      options.tiledCollisionObjects = filters;
      options.tiledCoverage = coverage;
      auto imported = importMap(writeMap(map, tmx, test), options);
      ASSERT_TRUE(imported.ok()) << imported.message();
      ASSERT_EQ(imported->grid.width(), map.width);
      ASSERT_EQ(imported->grid.height(), map.height);
      const Verdict verdict = checkAgainstShapes(imported->grid, map, filters, coverage);
      EXPECT_EQ(verdict.mismatches, 0);
      EXPECT_GT(verdict.blocked, 0);
      // The band is the cells a boundary passes near; most cells are decided.
      EXPECT_LT(verdict.skipped, verdict.checked / 4) << verdict.skipped << " skipped of " << map.width * map.height;
    }
}

TEST(TiledObjects, GroundAndTreesWithoutCollisionFailsListingTheLayers) {
  to::Map map = groundAndTrees(12, 8);
  map.objectLayers = {to::layer("Spawns", {to::point("player", "", 40, 40)})};
  for (bool tmx : {false, true}) {
    const std::string path = writeMap(map, tmx, "ground_trees");
    auto imported = importMap(path);
    ASSERT_FALSE(imported.ok());
    const std::string& message = imported.message();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const char* part : {"tile layers 'Ground', 'Trees'", "object layers 'Spawns'", "named collision or walls",
                             "property 'collision'", "--collision-layer NAME"})
      EXPECT_NE(message.find(part), std::string::npos) << "missing '" << part << "' in: " << message;
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;
    ImportOptions ground;  // naming the ground is what the old fallback did: every cell blocked, now refused
    ground.tiledCollisionLayer = "Ground";
    auto all = importMap(path, ground);
    ASSERT_FALSE(all.ok());
    EXPECT_NE(all.message().find("block every cell (96 of 96"), std::string::npos) << all.message();
    ImportOptions trees;
    trees.tiledCollisionLayer = "Trees";
    auto named = importMap(path, trees);
    ASSERT_TRUE(named.ok()) << named.message();
    EXPECT_EQ(named->grid.blockedCount(), (96u + 6u) / 7u);  // every 7th tile holds a tree
  }
}

TEST(TiledObjects, EveryCellFreeIsAnError) {
  to::Map map = groundAndTrees(6, 5);
  map.objectLayers = {to::layer("Collision", {to::point("spawn", "", 8, 8)})};
  for (bool tmx : {false, true}) {
    auto imported = importMap(writeMap(map, tmx, "all_free"));
    ASSERT_FALSE(imported.ok());
    EXPECT_NE(imported.message().find("layer(s) 'Collision' (named collision or walls) leave every cell free"),
              std::string::npos)
        << imported.message();
  }
}

TEST(TiledObjects, AxisAlignedRectanglesMatchTheExactOverlapArea) {
  to::Map map = groundAndTrees(10, 7);
  // Pixel positions (16 px tiles) chosen to give overlaps of 0, a sliver, exactly a half, and whole cells.
  const std::vector<to::Object> rects = {to::rect("r", "", 8, 8, 40, 24), to::rect("r", "", 96, 0, 8, 16),
                                         to::rect("r", "", 129, 60, 15, 3), to::rect("r", "", 32, 80, 64, 16),
                                         to::rect("r", "", 112, 96, 0.5, 0.5)};
  map.objectLayers = {to::layer("walls", rects)};
  for (bool tmx : {false, true})
    for (TiledCoverage coverage : {TiledCoverage::Any, TiledCoverage::Half}) {
      ImportOptions options;
      options.tiledCoverage = coverage;
      auto imported = importMap(writeMap(map, tmx, "exact_rects"), options);
      ASSERT_TRUE(imported.ok()) << imported.message();
      int mismatches = 0, blocked = 0;
      for (int row = 0; row < map.height; ++row)
        for (int column = 0; column < map.width; ++column) {
          bool expected = false;
          for (const to::Object& r : rects) {
            const double x0 = r.x / 16, x1 = (r.x + r.width) / 16, y0 = r.y / 16, y1 = (r.y + r.height) / 16;
            const double area = std::max(0.0, std::min(x1, column + 1.0) - std::max(x0, double(column))) *
                                std::max(0.0, std::min(y1, row + 1.0) - std::max(y0, double(row)));
            expected |= coverage == TiledCoverage::Any ? area > 0 : area >= 0.5;
          }
          const bool actual = imported->grid.blocked(column, map.height - 1 - row);
          mismatches += actual != expected;
          blocked += actual;
        }
      EXPECT_EQ(mismatches, 0) << (tmx ? "tmx" : "json") << (coverage == TiledCoverage::Any ? " any" : " half");
      EXPECT_GT(blocked, 0);
    }
}

TEST(TiledObjects, RotatedRectangle) {
  to::Map map = groundAndTrees(16, 12);
  map.objectLayers = {
      to::layer("walls", {to::rect("a", "", 40, 24, 120, 20, 30), to::rect("b", "", 200, 100, 48, 16, -75),
                          to::rect("c", "", 64, 160, 32, 32, 90)})};
  importAndCheck(map, "rotated", {});
}

TEST(TiledObjects, ConcavePolygon) {
  to::Map map = groundAndTrees(16, 12);
  // An L-shaped and a star-like (concave) polygon, the second one rotated.
  map.objectLayers = {
      to::layer("obstacles",
                {to::polygon("l", "", 20, 20, {{0, 0}, {100, 0}, {100, 30}, {30, 30}, {30, 90}, {0, 90}}),
                 to::polygon("star", "", 180, 110,
                             {{0, -60}, {15, -15}, {60, 0}, {15, 15}, {0, 60}, {-15, 15}, {-60, 0}, {-15, -15}}, 20)},
                0, 0, true)};
  importAndCheck(map, "polygon", {});  // found by the layer's collision property
}

TEST(TiledObjects, Ellipse) {
  to::Map map = groundAndTrees(16, 12);
  map.objectLayers = {
      to::layer("walls", {to::ellipse("pond", "", 24, 24, 100, 60), to::ellipse("rock", "", 150, 90, 70, 30, 40),
                          to::ellipse("pebble", "", 40, 150, 9, 9)})};
  importAndCheck(map, "ellipse", {});
  // Snapped to tiles (as Tiled's grid snapping draws them): no cell outside the box blocks,
  // and the cells holding its leftmost, rightmost, top and bottom points do.
  map.objectLayers = {to::layer("walls", {to::ellipse("snapped", "", 32, 48, 96, 64)})};  // tiles [2, 8) x [3, 7)
  for (bool tmx : {false, true}) {
    auto imported = importMap(writeMap(map, tmx, "ellipse_snapped"));
    ASSERT_TRUE(imported.ok()) << imported.message();
    for (int row = 0; row < map.height; ++row)
      for (int column = 0; column < map.width; ++column)
        if (column < 2 || column >= 8 || row < 3 || row >= 7) {
          EXPECT_FALSE(imported->grid.blocked(column, map.height - 1 - row)) << column << ", " << row;
        }
    for (auto [column, row] : {std::pair{2, 4}, {2, 5}, {7, 4}, {7, 5}, {4, 3}, {5, 3}, {4, 6}, {5, 6}})
      EXPECT_TRUE(imported->grid.blocked(column, map.height - 1 - row)) << column << ", " << row;
  }
}

TEST(TiledObjects, MixedLayerFilteredByNameAndClassWithOffsetsAndNonSquareTiles) {
  to::Map map = groundAndTrees(14, 12);
  map.tileHeight = 12;  // 16 x 12 px tiles: rotation happens in pixels, not in tiles
  map.groupOffsetX = 5;
  map.groupOffsetY = -3;
  map.objectLayers = {to::layer(
      "Obstacles",
      {to::rect("wall", "", 0, 0, 224, 12), to::rect("", "wall", 30, 40, 80, 14, 20),
       to::polygon("rock", "", 150, 60, {{0, 0}, {40, 10}, {20, 40}}), to::ellipse("bush", "solid", 60, 90, 30, 30),
       to::point("player", "", 100, 100), to::rect("zombie", "spawn", 120, 20, 50, 30),
       to::polygon("path", "", 0, 0, {{0, 0}, {200, 130}}, 0, false)},
      7.5, 4)};
  importAndCheck(map, "mixed", {"wall", "rock", "solid"}, "Obstacles");
  // Without the filter the spawn zone blocks too: the filter is what keeps it open.
  ImportOptions all;
  all.tiledCollisionLayer = "Obstacles";
  auto everything = importMap(writeMap(map, false, "mixed_all"), all);
  ASSERT_TRUE(everything.ok()) << everything.message();
  EXPECT_TRUE(everything->grid.blocked(9, map.height - 1 - 3));  // inside the zombie rectangle
}

TEST(TiledObjects, FilterErrorsNameWhatIsThere) {
  to::Map map = groundAndTrees(8, 6);
  map.objectLayers = {
      to::layer("Obstacles", {to::rect("wall", "", 0, 0, 32, 16), to::point("player", "hero", 50, 50)})};
  for (bool tmx : {false, true}) {
    const std::string path = writeMap(map, tmx, "filter_errors");
    ImportOptions options;
    options.tiledCollisionLayer = "Obstacles";
    options.tiledCollisionObjects = {"Wall"};
    auto imported = importMap(path, options);
    ASSERT_FALSE(imported.ok());
    EXPECT_NE(imported.message().find("--collision-objects 'Wall' matches no object of layer(s) 'Obstacles'"),
              std::string::npos)
        << imported.message();
    EXPECT_NE(imported.message().find("'player', 'wall', class 'hero'"), std::string::npos) << imported.message();
    options.tiledCollisionLayer = "Trees";
    options.tiledCollisionObjects = {"wall"};
    auto tiles = importMap(path, options);
    ASSERT_FALSE(tiles.ok());
    EXPECT_NE(tiles.message().find("no object layer; choose the object layer with --collision-layer"),
              std::string::npos)
        << tiles.message();
  }
}

}  // namespace

namespace {

TEST(TiledObjects, CollisionEditorShapesMarkCollisionWithoutANamedLayer) {
  // The usual way Tiled users mark solid tiles: shapes on the tileset's tiles (embedded in
  // the JSON map, in an external .tsx for the TMX map). No layer is named or marked, so the
  // tiles with shapes block the cells their shapes cover: the shape on a 16 x 8 half of
  // tile 1 blocks cell 0 (any), the full-tile shape of tile 2 of the .tsx blocks cell 1.
  const std::string dir = sgrl::test::scratchDir("tiled_objects_collision_editor");
  const std::string json = R"({"type":"map","orientation":"orthogonal","width":2,"height":1,"tilewidth":16,
    "tileheight":16,"tilesets":[{"firstgid":1,"name":"forest","tiles":[{"id":0,"objectgroup":{"type":"objectgroup",
    "objects":[{"id":1,"x":0,"y":0,"width":16,"height":8}]}}]}],
    "layers":[{"type":"tilelayer","name":"Ground","width":2,"height":1,"data":[1,2]}]})";
  const std::string tsx = R"(<?xml version="1.0"?><tileset name="dungeon" tilewidth="16" tileheight="16" tilecount="2">
    <tile id="1"><objectgroup><object id="1" x="0" y="0" width="16" height="16"/></objectgroup></tile></tileset>)";
  const std::string tmx = R"(<?xml version="1.0"?><map orientation="orthogonal" width="2" height="1" tilewidth="16"
    tileheight="16"><tileset firstgid="1" source="dungeon.tsx"/>
    <layer name="Ground" width="2" height="1"><data encoding="csv">1,2</data></layer></map>)";
  to::writeFile(dir + "/forest.tmj", json);
  to::writeFile(dir + "/dungeon.tsx", tsx);
  to::writeFile(dir + "/dungeon.tmx", tmx);
  for (const auto& [file, blockedColumn] : {std::pair{"forest.tmj", 0}, {"dungeon.tmx", 1}}) {
    auto imported = importMap(dir + "/" + file);
    ASSERT_TRUE(imported.ok()) << imported.message();
    EXPECT_TRUE(imported->grid.blocked(blockedColumn, 0)) << file;
    EXPECT_FALSE(imported->grid.blocked(1 - blockedColumn, 0)) << file;
  }
}

}  // namespace
