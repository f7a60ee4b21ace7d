// The --collision-objects filters (tiled_object_filter.h): name, class, properties and "!"
// on a layer that mixes walls, breakable crates and spawn zones, in JSON and TMX. The
// objects are rectangles snapped to tiles, so the walls are exactly the tiles of the
// objects the documented rule counts, decided here by a predicate of the test's own.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "import/import_map.h"
#include "test_paths.h"
#include "tiled_object_writer.h"

namespace {

namespace to = sgrl::test::tiled_objects;
using sgrl::tools::importMap;
using sgrl::tools::ImportOptions;

std::string property(const to::Object& object, const std::string& name) {
  for (const auto& [key, value] : object.properties)
    if (key == name) return value;
  return "";
}

// One object per tile row, tile-aligned: row r holds object r at columns [1, 1 + r % 3 + 1).
to::Map arena() {
  std::vector<to::Object> objects = {
      to::rect("wall", "", 16, 0, 32, 16),       to::rect("", "wall", 16, 16, 16, 16),
      to::rect("crate", "wall", 16, 32, 48, 16), to::rect("zone", "spawn", 16, 48, 32, 16),
      to::rect("pillar", "", 16, 64, 16, 16),    to::rect("gate", "door", 16, 80, 48, 16),
      to::rect("block", "", 16, 96, 32, 16),
  };
  objects[2].properties = {{"breakable", "true"}};
  objects[3].properties = {{"team", "zombies"}};
  objects[4].properties = {{"solid", "true"}, {"kind", "3"}};
  objects[5].properties = {{"solid", "false"}};
  objects[6].properties = {{"kind", "03"}};
  to::Map map;
  map.width = 6;
  map.height = 8;
  map.tileLayers = {{"Ground", std::vector<std::uint32_t>(48, 1)}};
  map.objectLayers = {to::layer("Obstacles", objects)};
  return map;
}

void expectWalls(const to::Map& map, const std::vector<std::string>& filters,
                 const std::function<bool(const to::Object&)>& isWall, const std::string& test) {
  for (bool tmx : {false, true}) {
    SCOPED_TRACE(std::string(tmx ? "tmx " : "json ") + test);
    const std::string path = sgrl::test::scratchDir("tiled_object_filter_" + test) + (tmx ? "/map.tmx" : "/map.tmj");
    to::writeFile(path, tmx ? to::toTmx(map) : to::toJson(map));
    ImportOptions options;
    options.tiledCollisionLayer = "Obstacles";
    options.tiledCollisionObjects = filters;
    auto imported = importMap(path, options);
    ASSERT_TRUE(imported.ok()) << imported.message();
    for (int row = 0; row < map.height; ++row)
      for (int column = 0; column < map.width; ++column) {
        bool expected = false;
        for (const to::Object& o : map.objectLayers[0].objects)
          expected |= isWall(o) && column * 16 >= o.x && column * 16 < o.x + o.width && row * 16 >= o.y &&
                      row * 16 < o.y + o.height;
        EXPECT_EQ(imported->grid.blocked(column, map.height - 1 - row), expected) << column << ", " << row;
      }
  }
}

TEST(TiledObjectFilter, NameClassPropertyAndExclusion) {
  const to::Map map = arena();
  expectWalls(
      map, {"wall"}, [](const to::Object& o) { return o.name == "wall" || o.type == "wall"; }, "plain");
  expectWalls(
      map, {"name:wall"}, [](const to::Object& o) { return o.name == "wall"; }, "name");
  expectWalls(
      map, {"class:wall"}, [](const to::Object& o) { return o.type == "wall"; }, "class");
  expectWalls(
      map, {"type:door"}, [](const to::Object& o) { return o.type == "door"; }, "type");
  expectWalls(
      map, {"prop:solid"}, [](const to::Object& o) { return property(o, "solid") == "true"; }, "truthy");
  // "3" and "03" are the same number; the text "3.0" asks for it too.
  expectWalls(
      map, {"prop:kind=3.0"}, [](const to::Object& o) { return !property(o, "kind").empty(); }, "number");
  expectWalls(
      map, {"prop:team=zombies"}, [](const to::Object& o) { return o.type == "spawn"; }, "text");
  expectWalls(
      map, {"!class:spawn"}, [](const to::Object& o) { return o.type != "spawn"; }, "exclude");
  expectWalls(
      map, {"class:wall", "!prop:breakable"},
      [](const to::Object& o) { return o.type == "wall" && property(o, "breakable") != "true"; }, "both");
  expectWalls(
      map, {"!class:spawn", "!prop:solid=false", "!name:crate"},
      [](const to::Object& o) { return o.type != "spawn" && o.name != "gate" && o.name != "crate"; }, "excludes");
}

TEST(TiledObjectFilter, MalformedAndUnmatchedFiltersAreNamed) {
  const to::Map map = arena();
  const std::string path = sgrl::test::scratchDir("tiled_object_filter_bad") + "/map.tmj";
  to::writeFile(path, to::toJson(map));
  ImportOptions options;
  options.tiledCollisionLayer = "Obstacles";
  for (const std::string bad : {"prop:", "!", "class:", "!name:"}) {
    options.tiledCollisionObjects = {bad};
    auto imported = importMap(path, options);
    ASSERT_FALSE(imported.ok()) << bad;
    EXPECT_NE(imported.message().find("--collision-objects '" + bad + "' names nothing; expected NAME, name:NAME"),
              std::string::npos)
        << imported.message();
  }
  options.tiledCollisionObjects = {"prop:colour=red"};
  auto unmatched = importMap(path, options);
  ASSERT_FALSE(unmatched.ok());
  EXPECT_NE(unmatched.message().find("property 'solid'"), std::string::npos) << unmatched.message();
}

}  // namespace
