// Tiled chunk coordinates at the int64 limits and sparse infinite maps (both found by
// fuzzing): std::abs(INT64_MIN) is undefined, and two tiny chunks far apart in a
// 200-byte file made the importer allocate a 256 MB grid.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "import/tiled_import.h"
#include "tiled_writer.h"

namespace {

using nlohmann::json;
using sgrl::tools::parseTiledJson;
using sgrl::tools::parseTiledTmx;

constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();

json chunk(std::int64_t x, std::int64_t y, int width, int height, std::uint32_t gid = 1) {
  return {{"x", x},
          {"y", y},
          {"width", width},
          {"height", height},
          {"data", std::vector<std::uint32_t>(static_cast<std::size_t>(width * height), gid)}};
}

json infiniteMap(const std::vector<std::pair<std::string, json>>& layerChunks) {
  json layers = json::array();
  for (const auto& [name, chunks] : layerChunks)
    layers.push_back({{"type", "tilelayer"}, {"name", name}, {"chunks", chunks}});
  return {{"type", "map"}, {"orientation", "orthogonal"}, {"infinite", true}, {"layers", layers}};
}

void expectContains(const std::string& message, const std::string& fragment) {
  EXPECT_NE(message.find(fragment), std::string::npos) << "missing '" << fragment << "' in: " << message;
}

TEST(TiledExtremeChunks, JsonChunkAtInt64MinIsOutOfRange) {
  const std::vector<std::pair<std::int64_t, std::int64_t>> corners = {
      {kInt64Min, 0}, {0, kInt64Min}, {kInt64Min, kInt64Min}};
  for (const auto& [x, y] : corners) {
    const json map = infiniteMap({{"walls", json::array({chunk(x, y, 1, 1)})}});
    ASSERT_EQ(map["layers"][0]["chunks"][0]["x"].get<std::int64_t>(), x);  // survives the JSON round trip
    const auto grid = parseTiledJson(map.dump(), "min.tmj", {});
    ASSERT_FALSE(grid.ok()) << "chunk at (" << x << ", " << y << ") accepted";
    expectContains(grid.message(), "min.tmj: layers[0] 'walls', chunks[0]: position (");
    expectContains(grid.message(), "is out of range");
  }
  // Just inside the documented coordinate range is still accepted (one wall and one free
  // tile: a grid of walls only is refused as nothing to move in).
  const std::int64_t limit = std::int64_t{1} << 30;
  json edgeChunk = chunk(-limit, -limit, 2, 1);
  edgeChunk["data"][1] = 0;
  const auto edge = parseTiledJson(infiniteMap({{"walls", json::array({edgeChunk})}}).dump(), "edge.tmj", {});
  ASSERT_TRUE(edge.ok()) << edge.message();
  EXPECT_EQ(edge->width(), 2);
  EXPECT_EQ(edge->height(), 1);
  EXPECT_EQ(edge->blockedCount(), 1u);
}

TEST(TiledExtremeChunks, TmxAttributeAtInt64MinIsInvalid) {
  const std::string text = R"(<?xml version="1.0"?>
<map orientation="orthogonal" infinite="1">
 <layer name="walls">
  <data encoding="csv"><chunk x="-9223372036854775808" y="0" width="1" height="1">1</chunk></data>
 </layer>
</map>)";
  const auto grid = parseTiledTmx(text, "min.tmx", {});
  ASSERT_FALSE(grid.ok());
  expectContains(grid.message(), "min.tmx: line 4 <chunk>, attribute 'x'");
  expectContains(grid.message(), "'-9223372036854775808' is not valid");
}

TEST(TiledExtremeChunks, TwoTinyChunksFarApartAreRejectedAsSparse) {
  // 1 x 1 chunks at opposite corners of a 16384 x 16384 box: exactly the 2^28-cell
  // limit, so only the sparseness rule stops the 256 MB allocation.
  const json map = infiniteMap({{"walls", json::array({chunk(0, 0, 1, 1), chunk(16383, 16383, 1, 1)})}});
  const std::string text = map.dump();
  ASSERT_LT(text.size(), 400u);
  const auto grid = parseTiledJson(text, "sparse.tmj", {});
  ASSERT_FALSE(grid.ok());
  expectContains(grid.message(),
                 "sparse.tmj: layer 'walls': chunks span 16384 x 16384 cells but hold only 2; "
                 "crop the map in Tiled");

  const std::string tmx = R"(<?xml version="1.0"?>
<map orientation="orthogonal" infinite="1">
 <layer name="ground">
  <data encoding="csv">
   <chunk x="-8192" y="-4096" width="2" height="2">1,1,1,1</chunk>
   <chunk x="8190" y="4094" width="2" height="2">0,0,0,1</chunk>
  </data>
 </layer>
</map>)";
  const auto fromTmx = parseTiledTmx(tmx, "sparse.tmx", {});
  ASSERT_FALSE(fromTmx.ok());
  expectContains(fromTmx.message(),
                 "sparse.tmx: layer 'ground': chunks span 16384 x 8192 cells but hold only 8; "
                 "crop the map in Tiled");
}

TEST(TiledExtremeChunks, CompactLayersFarFromEachOtherAreRejectedTogether) {
  // Each layer alone is one chunk; only their union is sparse.
  const json map =
      infiniteMap({{"north", json::array({chunk(0, 0, 4, 4)})}, {"south", json::array({chunk(5000, 5000, 4, 4)})}});
  const auto grid = parseTiledJson(map.dump(), "apart.tmj", {});
  ASSERT_FALSE(grid.ok());
  expectContains(grid.message(),
                 "apart.tmj: layers 'north', 'south' together: chunks span 5004 x 5004 cells but "
                 "hold only 32; crop the map in Tiled");
}

TEST(TiledExtremeChunks, SparseButSmallBoxIsStillImported) {
  // 4001 x 3001 cells (12 M, under the 16 M floor of the rule) with two 1-tile chunks.
  const json map = infiniteMap({{"walls", json::array({chunk(-1000, -1000, 1, 1), chunk(3000, 2000, 1, 1)})}});
  const auto grid = parseTiledJson(map.dump(), "wide.tmj", {});
  ASSERT_TRUE(grid.ok()) << grid.message();
  ASSERT_EQ(grid->width(), 4001);
  ASSERT_EQ(grid->height(), 3001);
  EXPECT_EQ(grid->blockedCount(), 2u);
  // Grid cell (x, y) is Tiled tile (minX + x, maxY - 1 - y) with minX = -1000, maxY = 2001.
  EXPECT_TRUE(grid->blocked(0, 3000));  // tile (-1000, -1000)
  EXPECT_TRUE(grid->blocked(4000, 0));  // tile (3000, 2000)
}

TEST(TiledExtremeChunks, LargeBoxWellCoveredByChunksIsImported) {
  // 4096 x 4608 = 18.9 M cells (over the 16 M floor) holding 2 x 512 x 512 = 524288
  // cells: 36 per held cell, under 64, so the map is accepted. Chunk data is
  // base64 + zlib to keep the document small.
  namespace tiled = sgrl::test::tiled;
  std::vector<std::uint32_t> empty(512 * 512, 0), corner = empty;
  corner[511] = 1;  // top-right tile of the second chunk
  const auto packedChunk = [](std::int64_t x, std::int64_t y, const std::vector<std::uint32_t>& gids) {
    return json{{"x", x},
                {"y", y},
                {"width", 512},
                {"height", 512},
                {"data", tiled::base64(tiled::packed(gids, tiled::Encoding::Zlib))}};
  };
  json map = infiniteMap({{"walls", json::array({packedChunk(0, 0, empty), packedChunk(3584, 4096, corner)})}});
  map["layers"][0]["encoding"] = "base64";
  map["layers"][0]["compression"] = "zlib";
  const auto grid = parseTiledJson(map.dump(), "dense.tmj", {});
  ASSERT_TRUE(grid.ok()) << grid.message();
  ASSERT_EQ(grid->width(), 4096);
  ASSERT_EQ(grid->height(), 4608);
  EXPECT_EQ(grid->blockedCount(), 1u);
  EXPECT_TRUE(grid->blocked(4095, 4608 - 1 - 4096));  // tile (4095, 4096)
}

}  // namespace
