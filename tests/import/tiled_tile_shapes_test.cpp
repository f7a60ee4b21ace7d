// Tiled collision-editor shapes: rectangles (rotated too), polygons and ellipses drawn on
// tileset tiles, in embedded and external tilesets (.tsj, .tsx), JSON and TMX maps, with
// flipped tiles (horizontal, vertical, diagonal) and tiles larger than the map's grid.
// Every cell is checked against the shapes' own inside tests (tiled_object_writer.h),
// sampled densely at points mapped back into the tile's image by undoing the flips, which
// is the inverse of what the importer does; a tolerance band only where a boundary passes
// near. The flips are also checked on hand-derived cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <utility>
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

constexpr std::uint32_t kFlipH = 0x80000000u, kFlipV = 0x40000000u, kFlipD = 0x20000000u;
constexpr int kSamples = 32;             // per cell side
constexpr double kHalfTolerance = 0.06;  // sampled area error bound (boundary length / kSamples)
constexpr double kNearMargin = 0.05;     // tiles: "any" expects free only this far from every shape

struct Tile {
  int id = 0;
  std::vector<to::Object> shapes;
  bool collisionProperty = false;
};

struct Tileset {
  std::string name;
  int firstGid = 1, tileWidth = 16, tileHeight = 16, tileCount = 8;
  std::vector<Tile> tiles;
};

struct Map {
  int width = 0, height = 0, tileWidth = 16, tileHeight = 16;
  std::vector<Tileset> tilesets;
  std::vector<to::TileLayer> layers;  ///< GIDs with flip flags, rows from the top
};

nlohmann::json tilesetJson(const Tileset& tileset) {
  nlohmann::json tiles = nlohmann::json::array();
  for (const Tile& tile : tileset.tiles) {
    nlohmann::json objects = nlohmann::json::array();
    int id = 1;
    for (const to::Object& shape : tile.shapes) objects.push_back(to::objectJson(shape, id++));
    nlohmann::json entry = {{"id", tile.id}, {"objectgroup", {{"type", "objectgroup"}, {"objects", objects}}}};
    if (tile.collisionProperty)
      entry["properties"] = nlohmann::json::array({{{"name", "collision"}, {"type", "bool"}, {"value", true}}});
    tiles.push_back(entry);
  }
  return {{"name", tileset.name},           {"tilewidth", tileset.tileWidth}, {"tileheight", tileset.tileHeight},
          {"tilecount", tileset.tileCount}, {"columns", tileset.tileCount},   {"tiles", tiles}};
}

std::string tilesetTmxBody(const Tileset& tileset) {
  std::string out = "name=\"" + tileset.name + "\" tilewidth=\"" + std::to_string(tileset.tileWidth) +
                    "\" tileheight=\"" + std::to_string(tileset.tileHeight) + "\" tilecount=\"" +
                    std::to_string(tileset.tileCount) + "\" columns=\"" + std::to_string(tileset.tileCount) + "\">\n";
  for (const Tile& tile : tileset.tiles) {
    out += "  <tile id=\"" + std::to_string(tile.id) + "\">";
    if (tile.collisionProperty)
      out += "<properties><property name=\"collision\" type=\"bool\" value=\"true\"/></properties>";
    out += "<objectgroup draworder=\"index\">";
    int id = 1;
    for (const to::Object& shape : tile.shapes) out += to::objectTmx(shape, id++);
    out += "</objectgroup></tile>\n";
  }
  return out;
}

// Writes the map (and, when `external`, each tileset in its own .tsj / .tsx) into a fresh folder.
std::string writeMap(const Map& map, bool tmx, bool external, const std::string& test) {
  const std::string dir = sgrl::test::scratchDir("tiled_tile_shapes_" + test);
  if (!tmx) {
    nlohmann::json tilesets = nlohmann::json::array();
    for (const Tileset& tileset : map.tilesets) {
      if (external) {
        nlohmann::json file = tilesetJson(tileset);
        file["type"] = "tileset";
        to::writeFile(dir + "/" + tileset.name + ".tsj", file.dump(1));
        tilesets.push_back({{"firstgid", tileset.firstGid}, {"source", tileset.name + ".tsj"}});
      } else {
        nlohmann::json embedded = tilesetJson(tileset);
        embedded["firstgid"] = tileset.firstGid;
        tilesets.push_back(embedded);
      }
    }
    nlohmann::json layers = nlohmann::json::array();
    for (const to::TileLayer& layer : map.layers)
      layers.push_back({{"type", "tilelayer"},
                        {"name", layer.name},
                        {"width", map.width},
                        {"height", map.height},
                        {"data", layer.gids}});
    const nlohmann::json root = {{"type", "map"},
                                 {"orientation", "orthogonal"},
                                 {"infinite", false},
                                 {"width", map.width},
                                 {"height", map.height},
                                 {"tilewidth", map.tileWidth},
                                 {"tileheight", map.tileHeight},
                                 {"tilesets", tilesets},
                                 {"layers", layers}};
    to::writeFile(dir + "/map.tmj", root.dump(1));
    return dir + "/map.tmj";
  }
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<map version=\"1.10\" orientation=\"orthogonal\" "
      "renderorder=\"right-down\" width=\"" +
      std::to_string(map.width) + "\" height=\"" + std::to_string(map.height) + "\" tilewidth=\"" +
      std::to_string(map.tileWidth) + "\" tileheight=\"" + std::to_string(map.tileHeight) + "\" infinite=\"0\">\n";
  for (const Tileset& tileset : map.tilesets) {
    if (external) {
      to::writeFile(dir + "/" + tileset.name + ".tsx",
                    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<tileset version=\"1.10\" " + tilesetTmxBody(tileset) +
                        "</tileset>\n");
      out += " <tileset firstgid=\"" + std::to_string(tileset.firstGid) + "\" source=\"" + tileset.name + ".tsx\"/>\n";
    } else {
      out += " <tileset firstgid=\"" + std::to_string(tileset.firstGid) + "\" " + tilesetTmxBody(tileset) +
             " </tileset>\n";
    }
  }
  for (const to::TileLayer& layer : map.layers) {
    out += " <layer name=\"" + layer.name + "\" width=\"" + std::to_string(map.width) + "\" height=\"" +
           std::to_string(map.height) + "\">\n  <data encoding=\"csv\">";
    for (std::size_t i = 0; i < layer.gids.size(); ++i) out += (i ? "," : "") + std::to_string(layer.gids[i]);
    out += "</data>\n </layer>\n";
  }
  to::writeFile(dir + "/map.tmx", out + "</map>\n");
  return dir + "/map.tmx";
}

// The tileset and tile a GID names, or nullptrs.
std::pair<const Tileset*, const Tile*> tileOf(const Map& map, std::uint32_t gid) {
  const Tileset* owner = nullptr;
  for (const Tileset& tileset : map.tilesets)
    if (static_cast<int>(gid) >= tileset.firstGid && (!owner || tileset.firstGid > owner->firstGid)) owner = &tileset;
  if (!owner) return {nullptr, nullptr};
  for (const Tile& tile : owner->tiles)
    if (tile.id == static_cast<int>(gid) - owner->firstGid) return {owner, &tile};
  return {owner, nullptr};
}

// Whether map pixel (px, py) lies inside `shape` of a tile of `tileset` drawn with the flip
// flags of `rawGid` at cell (column, row): the point is carried into the tile's image by
// undoing the placement (the image's bottom-left corner on the cell's) and the flips
// (vertical and horizontal, then diagonal: the reverse of the order Tiled applies them in).
bool insideShape(const Map& map, const Tileset& tileset, const to::Object& shape, std::uint32_t rawGid, int column,
                 int row, double px, double py) {
  const bool diagonal = (rawGid & kFlipD) != 0;
  const double drawnWidth = diagonal ? tileset.tileHeight : tileset.tileWidth;
  const double drawnHeight = diagonal ? tileset.tileWidth : tileset.tileHeight;
  double u = px - column * map.tileWidth;
  double v = py - ((row + 1) * map.tileHeight - drawnHeight);
  if (rawGid & kFlipV) v = drawnHeight - v;
  if (rawGid & kFlipH) u = drawnWidth - u;
  if (diagonal) std::swap(u, v);
  return to::insideObject(shape, u, v);
}

// Sampled share of cell (column, row) (rows down), grown by `margin` tiles, inside one shape
// of the tile `rawGid` drawn at (tileColumn, tileRow).
double sampledShare(const Map& map, const Tileset& tileset, const to::Object& shape, std::uint32_t rawGid,
                    int tileColumn, int tileRow, int column, int row, double margin) {
  int inside = 0;
  const double span = 1.0 + 2.0 * margin;
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < kSamples; ++j) {
      const double tx = column - margin + (i + 0.5) * span / kSamples;
      const double ty = row - margin + (j + 0.5) * span / kSamples;
      inside += insideShape(map, tileset, shape, rawGid, tileColumn, tileRow, tx * map.tileWidth, ty * map.tileHeight);
    }
  return static_cast<double>(inside) / (kSamples * kSamples);
}

using Verdict = sgrl::test::CoverageVerdict;

// Every cell of the grid against the sampled truth of the shapes of the layer's tiles, each
// shape judged on its own as the coverage rule says (a tile reaches 2 cells at most here).
Verdict checkAgainstShapes(const sgrl::Grid& grid, const Map& map, const to::TileLayer& layer, TiledCoverage coverage) {
  constexpr int kReach = 2;
  Verdict verdict;
  for (int row = 0; row < map.height; ++row)
    for (int column = 0; column < map.width; ++column) {
      bool mustBlock = false, mayBlock = false;
      for (int tileRow = std::max(0, row - kReach); tileRow <= std::min(map.height - 1, row + kReach); ++tileRow)
        for (int tileColumn = std::max(0, column - kReach); tileColumn <= std::min(map.width - 1, column + kReach);
             ++tileColumn) {
          const std::uint32_t gid = layer.gids[static_cast<std::size_t>(tileRow * map.width + tileColumn)];
          const auto [tileset, tile] = tileOf(map, gid & 0x0FFFFFFFu);
          if (!tile) continue;
          for (const to::Object& shape : tile->shapes) {
            const double share = sampledShare(map, *tileset, shape, gid, tileColumn, tileRow, column, row, 0.0);
            if (coverage == TiledCoverage::Any) {
              mustBlock |= share > 0.0;
              mayBlock |= share > 0.0 ||
                          sampledShare(map, *tileset, shape, gid, tileColumn, tileRow, column, row, kNearMargin) > 0.0;
            } else {
              mustBlock |= share >= 0.5 + kHalfTolerance;
              mayBlock |= share > 0.5 - kHalfTolerance;
            }
          }
        }
      verdict.record(grid.blocked(column, map.height - 1 - row), mustBlock, mayBlock, column, row);
    }
  return verdict;
}

// A top-down forest: Ground everywhere (no shapes) and a Trees layer of props with shapes,
// some flipped; a 32 x 32 tree tileset drawn from its cells' bottom-left corners.
Map forest(std::uint64_t seed) {
  Map map;
  map.width = 14;
  map.height = 10;
  Tileset props{"props", 1, 16, 16, 8, {}};
  props.tiles = {
      {1, {to::rect("", "", 0, 0, 16, 8)}},                                 // the top half
      {2, {to::rect("", "", 8, 2, 10, 4, 30)}},                             // rotated, over the edge
      {3, {to::polygon("", "", 0, 0, {{0, 0}, {16, 0}, {0, 16}})}},         // a triangle
      {4, {to::ellipse("", "", 2, 2, 12, 12)}},                             // a bush
      {5, {to::rect("", "", 8, 8, 16, 16), to::rect("", "", 0, 0, 3, 3)}},  // reaches the neighbours
      {6, {to::point("spawn", "", 8, 8)}},                                  // no area: never blocks
      {7, {to::polygon("", "", 4, 4, {{0, 0}, {20, 6}, {6, 20}}, -45)}},    // rotated polygon
  };
  Tileset trees{"trees", 9, 32, 32, 2, {}};
  trees.tiles = {{0, {to::rect("", "", 16, 0, 16, 16)}},  // top-right quarter of a 2 x 2 tree
                 {1, {to::ellipse("", "", 4, 10, 20, 18, 15)}}};
  map.tilesets = {props, trees};
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> ground(static_cast<std::size_t>(map.width * map.height), 1);  // props tile 0: no shapes
  std::vector<std::uint32_t> placed(ground.size(), 0);
  const std::uint32_t flips[] = {
      0, kFlipH, kFlipV, kFlipD, kFlipH | kFlipV, kFlipH | kFlipD, kFlipV | kFlipD, kFlipH | kFlipV | kFlipD};
  for (std::uint32_t& gid : placed) {
    if (rng() % 3 != 0) continue;
    const std::uint32_t tile = rng() % 5 == 0 ? 9 + static_cast<std::uint32_t>(rng() % 2)   // a tree
                                              : 2 + static_cast<std::uint32_t>(rng() % 7);  // props 1..7
    gid = tile | flips[rng() % 8];
  }
  map.layers = {{"Ground", ground}, {"Trees", placed}};
  return map;
}

TEST(TiledTileShapes, ShapesOfFlippedTilesBlockWhatTheyCoverCellByCell) {
  for (std::uint64_t seed : {1u, 2u})
    for (bool tmx : {false, true})
      for (bool external : {false, true})
        for (TiledCoverage coverage : {TiledCoverage::Any, TiledCoverage::Half}) {
          SCOPED_TRACE(std::string(tmx ? "tmx" : "json") + (external ? " external" : " embedded") +
                       (coverage == TiledCoverage::Any ? " any" : " half") + " seed " + std::to_string(seed));
          const Map map = forest(seed);
          ImportOptions options;
          options.tiledCoverage = coverage;
          auto imported = importMap(writeMap(map, tmx, external, "forest"), options);
          ASSERT_TRUE(imported.ok()) << imported.message();
          ASSERT_EQ(imported->grid.width(), map.width);
          ASSERT_EQ(imported->grid.height(), map.height);
          const Verdict verdict = checkAgainstShapes(imported->grid, map, map.layers[1], coverage);
          EXPECT_EQ(verdict.mismatches, 0);
          EXPECT_GT(verdict.blocked, 0);
          // Undecided: cells a boundary passes near, many here since shapes snap to tile edges.
          EXPECT_LT(verdict.skipped, verdict.checked) << verdict.skipped << " skipped";
        }
}

// 32 x 32 tiles on a 16 x 16 grid, each with one shape on its image's top-right quarter,
// at (1, 2), (4, 2), (7, 2) and (10, 2) (rows down) with no flip, H, V and D. The image
// covers cells (c, 1)-(c + 1, 2) (drawn from the bottom-left), so the quarter blocks:
// none (c + 1, 1); H (c, 1); V (c + 1, 2); D (x and y swapped: bottom-left) (c, 2).
TEST(TiledTileShapes, FlipsMoveTheShapeToTheHandDerivedCell) {
  Map map;
  map.width = 13;
  map.height = 4;
  Tileset tree{"tree", 1, 32, 32, 1, {{0, {to::rect("", "", 16, 0, 16, 16)}}}};
  map.tilesets = {tree};
  std::vector<std::uint32_t> gids(static_cast<std::size_t>(map.width * map.height), 0);
  const std::uint32_t flags[] = {0, kFlipH, kFlipV, kFlipD};
  for (int k = 0; k < 4; ++k) gids[static_cast<std::size_t>(2 * map.width + 1 + 3 * k)] = 1 | flags[k];
  map.layers = {{"walls", gids}};
  const std::vector<std::pair<int, int>> expected = {{2, 1}, {4, 1}, {8, 2}, {10, 2}};
  for (bool tmx : {false, true})
    for (bool external : {false, true}) {
      SCOPED_TRACE(std::string(tmx ? "tmx" : "json") + (external ? " external" : " embedded"));
      auto imported = importMap(writeMap(map, tmx, external, "flips"));
      ASSERT_TRUE(imported.ok()) << imported.message();
      for (int row = 0; row < map.height; ++row)
        for (int column = 0; column < map.width; ++column) {
          const bool want = std::find(expected.begin(), expected.end(), std::pair{column, row}) != expected.end();
          EXPECT_EQ(imported->grid.blocked(column, map.height - 1 - row), want) << column << ", " << row;
        }
    }
}

// In a layer named walls whose tiles carry shapes, the shapes are the walls: a tile without
// shapes is free there, a tile with the collision property blocks its whole cell. A walls
// layer without any shapes keeps "every tile blocks".
TEST(TiledTileShapes, ALayerWithShapesTakesItsWallsFromTheShapes) {
  Map map;
  map.width = 4;
  map.height = 1;
  Tileset tiles{"tiles", 1, 16, 16, 4, {}};
  tiles.tiles = {{1, {to::rect("", "", 0, 0, 4, 4)}}, {2, {to::point("p", "", 1, 1)}, true}};
  map.tilesets = {tiles};
  map.layers = {{"walls", {1, 2, 3, 0}}};  // tile 0 (no shapes), 1 (a corner), 2 (property), empty
  for (bool tmx : {false, true}) {
    auto imported = importMap(writeMap(map, tmx, false, "walls_layer"));
    ASSERT_TRUE(imported.ok()) << imported.message();
    EXPECT_FALSE(imported->grid.blocked(0, 0));  // no shapes in a layer that has shapes
    EXPECT_TRUE(imported->grid.blocked(1, 0));   // the corner's shape
    EXPECT_TRUE(imported->grid.blocked(2, 0));   // the property: the whole cell
    EXPECT_FALSE(imported->grid.blocked(3, 0));  // empty
  }
  map.layers = {{"walls", {1, 1, 0, 0}}};  // no tile with shapes: every tile is a wall
  for (bool tmx : {false, true}) {
    auto imported = importMap(writeMap(map, tmx, false, "walls_plain"));
    ASSERT_TRUE(imported.ok()) << imported.message();
    EXPECT_TRUE(imported->grid.blocked(0, 0));
    EXPECT_TRUE(imported->grid.blocked(1, 0));
    EXPECT_FALSE(imported->grid.blocked(2, 0));
  }
}

TEST(TiledTileShapes, GarbledShapesAreNamedErrors) {
  Map map;
  map.width = 3;
  map.height = 1;
  Tileset tiles{"tiles", 1, 16,
                16,      2, {{0, {to::rect("", "", 0, 0, 16, 16)}}, {1, {to::rect("", "", 5000, 0, 16, 16)}}}};
  map.tilesets = {tiles};
  map.layers = {{"Ground", {1, 2, 0}}};
  for (bool tmx : {false, true}) {
    auto imported = importMap(writeMap(map, tmx, true, "far_shape"));
    ASSERT_FALSE(imported.ok());
    EXPECT_NE(imported.message().find("tile GID 2 (collision-editor shapes), object 1"), std::string::npos)
        << imported.message();
    EXPECT_NE(imported.message().find("reaches more than 64 tiles beyond its tile"), std::string::npos);
  }
}

}  // namespace
