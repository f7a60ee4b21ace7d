// Tiled importers on maps this test writes in every encoding, compression and layout,
// each checked against the grid the map was built from.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "import/import_map.h"
#include "import/tiled_import.h"
#include "test_paths.h"
#include "tiled_writer.h"

namespace {

namespace tiled = sgrl::test::tiled;
using sgrl::tools::importMap;
using sgrl::tools::ImportOptions;
using tiled::Encoding;

constexpr std::uint32_t kFlipBits[] = {0x80000000u, 0x40000000u, 0x20000000u, 0x10000000u};

// The intended map: `blockedTopDown[r * width + c]` with r counted from the TOP tile row.
struct Scenario {
  tiled::Map map;
  int width = 0, height = 0;
  std::vector<bool> blockedTopDown;
};

// Ground: floor (gid 1) or wall (gid 2, tileset tile 1 has collision=true); a decor layer
// holds plants (gid 3, not colliding) and a few crates (gid 2). Blocked = any wall tile.
Scenario propertyScenario(bool infinite, bool flipBits, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Scenario s;
  s.width = infinite ? 32 : 23;
  s.height = infinite ? 48 : 17;
  const int x0 = infinite ? -16 : 0, y0 = infinite ? -32 : 0;
  s.map.width = infinite ? 0 : s.width;
  s.map.height = infinite ? 0 : s.height;
  s.map.infinite = infinite;
  s.map.tilesets.push_back({1, {1}, 4, ""});
  tiled::Layer ground{"ground", false, x0, y0, s.width, s.height, {}};
  tiled::Layer decor{"decor", false, infinite ? 0 : 2, infinite ? -16 : 3, 16, infinite ? 16 : 10, {}};
  s.blockedTopDown.assign(static_cast<std::size_t>(s.width * s.height), false);
  auto flip = [&](std::uint32_t gid) {
    return flipBits ? gid | kFlipBits[rng() % 4] | (rng() % 2 ? kFlipBits[rng() % 4] : 0u) : gid;
  };
  for (int r = 0; r < s.height; ++r)
    for (int c = 0; c < s.width; ++c) {
      const bool wall = r == 0 || c == 0 || rng() % 4 == 0;
      ground.gids.push_back(flip(wall ? 2 : 1));
      s.blockedTopDown[static_cast<std::size_t>(r * s.width + c)] = wall;
    }
  for (int r = 0; r < decor.height; ++r)
    for (int c = 0; c < decor.width; ++c) {
      const int pick = static_cast<int>(rng() % 6);  // 0-2 empty, 3-4 plant, 5 crate
      const std::uint32_t gid = pick < 3 ? 0 : pick < 5 ? 3 : 2;
      decor.gids.push_back(gid == 0 ? 0 : flip(gid));
      if (gid == 2)
        s.blockedTopDown[static_cast<std::size_t>((decor.y - y0 + r) * s.width + (decor.x - x0 + c))] = true;
    }
  s.map.layers = {ground, decor};
  return s;
}

void expectGrid(const sgrl::Grid& grid, const Scenario& s) {
  ASSERT_EQ(grid.width(), s.width);
  ASSERT_EQ(grid.height(), s.height);
  int mismatches = 0;
  for (int r = 0; r < s.height; ++r)
    for (int c = 0; c < s.width; ++c)
      mismatches += grid.blocked(c, s.height - 1 - r) != s.blockedTopDown[static_cast<std::size_t>(r * s.width + c)];
  EXPECT_EQ(mismatches, 0);
}

std::string writeMap(const std::string& dir, const Scenario& s, Encoding e, bool tmx, const std::string& stem) {
  const std::string path = dir + "/" + stem + (tmx ? ".tmx" : ".tmj");
  tiled::writeFile(path, tmx ? tiled::toTmx(s.map, e) : tiled::toJson(s.map, e));
  return path;
}

TEST(TiledImport, EveryEncodingCompressionAndLayout) {
  const std::string dir = sgrl::test::scratchDir("tiled_encodings");
  int files = 0;
  for (bool tmx : {false, true})
    for (Encoding e :
         {Encoding::Csv, Encoding::Base64, Encoding::Zlib, Encoding::Gzip, Encoding::Zstd, Encoding::XmlTiles})
      for (bool infinite : {false, true})
        for (bool flipBits : {false, true}) {
          if (e == Encoding::XmlTiles && !tmx) continue;
          const Scenario s = propertyScenario(infinite, flipBits, 1000 + files);
          const std::string path = writeMap(dir, s, e, tmx, "map" + std::to_string(files++));
          SCOPED_TRACE(std::string(tmx ? "tmx " : "json ") + tiled::encodingName(e) +
                       (infinite ? " infinite" : " finite") + (flipBits ? " flipped" : ""));
          auto imported = importMap(path);
          ASSERT_TRUE(imported.ok()) << imported.message();
          EXPECT_EQ(imported->format, tmx ? "tiled-tmx" : "tiled-json");
          EXPECT_EQ(imported->grid.cellSize(), 1.0);
          expectGrid(imported->grid, s);
        }
  EXPECT_EQ(files, 2 * 2 * (5 + 6));
}

// Sparse layers without any colliding tileset tile, for the layer rules.
Scenario layerScenario(std::uint64_t seed, const std::string& firstName, const std::string& secondName,
                       bool secondHasProperty, int expectedLayer) {
  std::mt19937_64 rng(seed);
  Scenario s;
  s.width = 19;
  s.height = 11;
  s.map.width = s.width;
  s.map.height = s.height;
  s.map.tilesets.push_back({1, {}, 4, ""});
  tiled::Layer first{firstName, false, 0, 0, s.width, s.height, {}};
  tiled::Layer second{secondName, secondHasProperty, 0, 0, s.width, s.height, {}};
  s.blockedTopDown.assign(static_cast<std::size_t>(s.width * s.height), false);
  for (std::size_t i = 0; i < s.blockedTopDown.size(); ++i) {
    first.gids.push_back(rng() % 3 == 0 ? static_cast<std::uint32_t>(1 + rng() % 4) : 0u);
    second.gids.push_back(rng() % 3 == 0 ? static_cast<std::uint32_t>(1 + rng() % 4) : 0u);
    s.blockedTopDown[i] = (expectedLayer == 0 ? first : second).gids[i] != 0;
  }
  s.map.layers = {first, second};
  return s;
}

TEST(TiledImport, CollisionLayerRules) {
  const std::string dir = sgrl::test::scratchDir("tiled_rules");
  struct Case {
    const char* what;
    std::string first, second;
    bool secondProperty;
    std::string option;
    int expectedLayer;
  };
  const Case cases[] = {
      {"rule 1: named by option", "ground", "blocked-here", false, "blocked-here", 1},
      {"rule 1 beats rule 2", "walls", "mine", false, "mine", 1},
      {"rule 2: layer named walls", "ground", "Walls", false, "", 1},
      {"rule 2: layer named collision", "COLLISION", "ground", true, "", 0},
      {"rule 3: layer property", "ground", "props", true, "", 1},
  };  // No rule applies: an error (TiledObjects.GroundAndTreesWithoutCollisionFailsListingTheLayers).
  int seed = 0;
  for (const Case& c : cases)
    for (bool tmx : {false, true}) {
      SCOPED_TRACE(std::string(c.what) + (tmx ? " tmx" : " json"));
      const Scenario s =
          layerScenario(static_cast<std::uint64_t>(seed), c.first, c.second, c.secondProperty, c.expectedLayer);
      const std::string path =
          writeMap(dir, s, tmx ? Encoding::Base64 : Encoding::Csv, tmx, "rule" + std::to_string(seed++));
      ImportOptions options;
      options.tiledCollisionLayer = c.option;
      auto imported = importMap(path, options);
      ASSERT_TRUE(imported.ok()) << imported.message();
      expectGrid(imported->grid, s);
    }
}

TEST(TiledImport, CustomPropertyName) {
  // Tile 1 has "collision"; asking for "solid" finds no tile and no layer, so nothing marks
  // collision (the first tile layer, all ground, was once taken: every cell blocked).
  const std::string dir = sgrl::test::scratchDir("tiled_property_name");
  Scenario s = propertyScenario(false, false, 7);
  const std::string path = writeMap(dir, s, Encoding::Csv, false, "m");
  ImportOptions options;
  options.tiledCollisionProperty = "solid";
  auto imported = importMap(path, options);
  ASSERT_FALSE(imported.ok());
  EXPECT_NE(imported.message().find("property 'solid'"), std::string::npos) << imported.message();
  options.tiledCollisionProperty = "collision";
  imported = importMap(path, options);
  ASSERT_TRUE(imported.ok()) << imported.message();
  expectGrid(imported->grid, s);
}

TEST(TiledImport, MissingOptionLayerIsAnError) {
  const std::string dir = sgrl::test::scratchDir("tiled_missing_layer");
  const Scenario s = propertyScenario(false, false, 3);
  for (bool tmx : {false, true}) {
    const std::string path = writeMap(dir, s, Encoding::Csv, tmx, "m");
    ImportOptions options;
    options.tiledCollisionLayer = "nope";
    auto imported = importMap(path, options);
    ASSERT_FALSE(imported.ok());
    EXPECT_NE(imported.message().find(path), std::string::npos) << imported.message();
    EXPECT_NE(imported.message().find("'nope'"), std::string::npos) << imported.message();
    EXPECT_NE(imported.message().find("'ground', 'decor'"), std::string::npos) << imported.message();
  }
}

TEST(TiledImport, ExternalTilesetsTsjAndTsx) {
  const std::string dir = sgrl::test::scratchDir("tiled_external");
  for (const char* external : {"walls.tsj", "walls.tsx"})
    for (bool tmx : {false, true}) {
      SCOPED_TRACE(std::string(external) + (tmx ? " from tmx" : " from json"));
      Scenario s = propertyScenario(false, true, 11);
      // Embedded tileset 1..4 has no collision tiles; the external one starts at gid 5 and
      // its tile 1 (gid 6) collides. Walls (gid 2) become gid 6.
      tiled::Tileset externalSet{5, {1}, 4, external};
      s.map.tilesets = {{1, {}, 4, ""}, externalSet};
      for (auto& layer : s.map.layers)
        for (auto& gid : layer.gids)
          if ((gid & 0x0FFFFFFFu) == 2) gid = (gid & 0xF0000000u) | 6u;
      tiled::writeFile(dir + "/walls.tsj", tiled::tsjText(externalSet));
      tiled::writeFile(dir + "/walls.tsx", tiled::tsxText(externalSet));
      auto imported = importMap(writeMap(dir, s, Encoding::Zlib, tmx, "ext"));
      ASSERT_TRUE(imported.ok()) << imported.message();
      expectGrid(imported->grid, s);
    }
}

TEST(TiledImport, RowZeroIsTheBottomTileRow) {
  const std::string dir = sgrl::test::scratchDir("tiled_flip");
  const std::string json = R"({"width":3,"height":2,"infinite":false,"orientation":"orthogonal",
    "tilesets":[{"firstgid":1,"tiles":[]}],
    "layers":[{"type":"tilelayer","name":"walls","width":3,"height":2,"data":[1,0,0, 0,0,2147483649]}]})";
  tiled::writeFile(dir + "/flip.json", json);
  auto imported = importMap(dir + "/flip.json");
  ASSERT_TRUE(imported.ok()) << imported.message();
  // First data row is the top: tile (0, top) and (2, bottom, with the horizontal-flip bit).
  EXPECT_TRUE(imported->grid.blocked(0, 1));
  EXPECT_TRUE(imported->grid.blocked(2, 0));
  EXPECT_EQ(imported->grid.blockedCount(), 2u);
}

TEST(TiledImport, GroupLayersAreFlattened) {
  const std::string dir = sgrl::test::scratchDir("tiled_group");
  const std::string json = R"({"width":2,"height":1,"orientation":"orthogonal","tilesets":[{"firstgid":1}],
    "layers":[{"type":"tilelayer","name":"floor","width":2,"height":1,"data":[1,1]},
              {"type":"objectgroup","name":"spawns","objects":[]},
              {"type":"group","name":"g","properties":[{"name":"collision","type":"bool","value":true}],
               "layers":[{"type":"tilelayer","name":"inner","width":2,"height":1,"data":[0,3]}]}]})";
  tiled::writeFile(dir + "/group.tmj", json);
  auto imported = importMap(dir + "/group.tmj");
  ASSERT_TRUE(imported.ok()) << imported.message();
  EXPECT_FALSE(imported->grid.blocked(0, 0));
  EXPECT_TRUE(imported->grid.blocked(1, 0));
}

}  // namespace
