// LDtk projects written by the test (ldtk_writer.h): IntGrid layers with and without
// auto-layer tiles, the wall values chosen by name, by number or by default, several levels
// (top-level and inside worlds), levels in their own .ldtkl files, and the errors. Every
// cell is checked against the IntGrid values the test wrote.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <vector>

#include "import/import_map.h"
#include "import/import_text.h"
#include "ldtk_writer.h"
#include "test_paths.h"

namespace {

namespace ld = sgrl::test::ldtk;
using sgrl::tools::importMap;
using sgrl::tools::ImportOptions;

const std::vector<ld::Value> kDungeonValues = {{1, "walls"}, {2, "water"}, {3, "ladder"}};

std::vector<int> randomCsv(int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<int> csv(static_cast<std::size_t>(width * height));
  for (int& value : csv) value = static_cast<int>(rng() % 4);  // 0 empty, 1 walls, 2 water, 3 ladder
  return csv;
}

// A level with an IntGrid layer "Collisions" (auto-layer tiles on it), an AutoLayer drawn
// from it, a Tiles layer and an Entities layer.
ld::Level dungeonLevel(const std::string& identifier, int width, int height, std::uint64_t seed) {
  ld::Level level{identifier, "iid-" + identifier, width, height, {}, false};
  ld::Layer entities{"Entities", "Entities", 4, {}, -1, {}, false};
  ld::Layer decoration{"Decoration", "Tiles", 3, {}, -1, {}, false};
  ld::Layer shading{"Shading", "AutoLayer", 2, {}, 1, {}, false};
  ld::Layer collisions{"Collisions", "IntGrid", 1, kDungeonValues, -1, randomCsv(width, height, seed), true};
  level.layers = {entities, decoration, shading, collisions};
  return level;
}

ld::Project dungeon(std::vector<ld::Level> levels) {
  ld::Project project;
  project.definitions = {{"Entities", "Entities", 4, {}, -1, {}, false},
                         {"Decoration", "Tiles", 3, {}, -1, {}, false},
                         {"Shading", "AutoLayer", 2, {}, 1, {}, false},
                         {"Collisions", "IntGrid", 1, kDungeonValues, -1, {}, false}};
  project.levels = std::move(levels);
  return project;
}

// The grid against the level's IntGrid values: blocked exactly where the value is in `walls`.
void expectCells(const sgrl::Grid& grid, const ld::Level& level, const std::set<int>& walls) {
  ASSERT_EQ(grid.width(), level.width);
  ASSERT_EQ(grid.height(), level.height);
  const std::vector<int>& csv = level.layers.back().csv;
  int mismatches = 0;
  for (int row = 0; row < level.height; ++row)
    for (int column = 0; column < level.width; ++column) {
      const bool wall = walls.count(csv[static_cast<std::size_t>(row * level.width + column)]) > 0;
      mismatches += grid.blocked(column, level.height - 1 - row) != wall;
    }
  EXPECT_EQ(mismatches, 0);
}

TEST(LdtkImport, IntGridWallsByDefaultByNameAndByNumber) {
  const ld::Level level = dungeonLevel("Level_0", 17, 11, 7);
  const std::string path = ld::write(dungeon({level}), sgrl::test::scratchDir("ldtk_values"), "dungeon");
  auto byDefault = importMap(path);  // the value named "walls"
  ASSERT_TRUE(byDefault.ok()) << byDefault.message();
  EXPECT_EQ(byDefault->format, "ldtk");
  expectCells(byDefault->grid, level, {1});
  ImportOptions options;
  options.ldtkIntGridValues = {"water"};
  auto water = importMap(path, options);
  ASSERT_TRUE(water.ok()) << water.message();
  expectCells(water->grid, level, {2});
  options.ldtkIntGridValues = {"1", "ladder"};
  auto both = importMap(path, options);
  ASSERT_TRUE(both.ok()) << both.message();
  expectCells(both->grid, level, {1, 3});
  options.ldtkIntGridValues = {"lava"};
  auto unknown = importMap(path, options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("--intgrid-value 'lava' is not a value of this layer"), std::string::npos)
      << unknown.message();
  EXPECT_NE(unknown.message().find("values 1 'walls', 2 'water', 3 'ladder'"), std::string::npos) << unknown.message();
}

TEST(LdtkImport, WithoutNamedValuesEveryValueAboveZeroBlocks) {
  ld::Level level = dungeonLevel("Level_0", 9, 6, 3);
  level.layers.back().identifier = "Terrain";  // the only IntGrid layer, not named for collision
  ld::Project project = dungeon({level});
  project.definitions.back().identifier = "Terrain";
  project.definitions.back().values = {{1, "stone"}, {2, "deep"}, {3, "grass"}};
  auto imported = importMap(ld::write(project, sgrl::test::scratchDir("ldtk_unnamed"), "p"));
  ASSERT_TRUE(imported.ok()) << imported.message();
  expectCells(imported->grid, level, {1, 2, 3});
}

TEST(LdtkImport, SeveralLevelsAndWorldsAreChosenByIdentifierOrIid) {
  const std::vector<ld::Level> levels = {dungeonLevel("Entrance", 8, 6, 1), dungeonLevel("Crypt", 12, 5, 2),
                                         dungeonLevel("Tower", 6, 9, 3)};
  for (bool multiWorld : {false, true}) {
    ld::Project project = dungeon(levels);
    project.multiWorld = multiWorld;
    const std::string path = ld::write(project, sgrl::test::scratchDir("ldtk_levels"), "castle");
    auto none = importMap(path);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.message().find("the project has 3 levels ('Entrance', 'Crypt', 'Tower'); choose one with "
                                  "--ldtk-level ID"),
              std::string::npos)
        << none.message();
    ImportOptions options;
    options.ldtkLevel = "Crypt";
    auto crypt = importMap(path, options);
    ASSERT_TRUE(crypt.ok()) << crypt.message();
    expectCells(crypt->grid, levels[1], {1});
    options.ldtkLevel = "iid-Tower";
    auto tower = importMap(path, options);
    ASSERT_TRUE(tower.ok()) << tower.message();
    expectCells(tower->grid, levels[2], {1});
    options.ldtkLevel = "crypt";
    auto wrongCase = importMap(path, options);
    ASSERT_FALSE(wrongCase.ok());
    EXPECT_NE(wrongCase.message().find("no level with identifier or iid 'crypt' (--ldtk-level"), std::string::npos);
  }
}

TEST(LdtkImport, ALevelInItsOwnFileIsReadAndBadPathsAreRefused) {
  ld::Level outside = dungeonLevel("Outside", 10, 7, 11);
  outside.external = true;
  ld::Level inside = dungeonLevel("Inside", 6, 6, 12);
  const std::string dir = sgrl::test::scratchDir("ldtk_external");
  const std::string path = ld::write(dungeon({outside, inside}), dir, "world");
  ImportOptions options;
  options.ldtkLevel = "Outside";
  auto imported = importMap(path, options);
  ASSERT_TRUE(imported.ok()) << imported.message();
  expectCells(imported->grid, outside, {1});

  // The level file's path as LDtk would never write it, or a file that is not there.
  const std::string project = *sgrl::tools::detail::readWholeFile(path);
  const auto rewrite = [&](const std::string& relative) {
    nlohmann::json root = nlohmann::json::parse(project);
    root["levels"][0]["externalRelPath"] = relative;
    ld::writeFile(path, root.dump());
    return importMap(path, options);
  };
  const std::pair<std::string, std::string> bad[] = {
      {"/etc/passwd.ldtkl", "is absolute; expected a path relative to the project file"},
      {"world/../../secret/Outside.ldtkl", "leaves the project's folder (..)"},
      {"world/Outside.json", "is not a .ldtkl level file"},
      {"world/Missing.ldtkl", "level file failed"},
  };
  for (const auto& [relative, expected] : bad) {
    auto refused = rewrite(relative);
    ASSERT_FALSE(refused.ok()) << relative;
    EXPECT_NE(refused.message().find("level 'Outside', field 'externalRelPath'"), std::string::npos)
        << refused.message();
    EXPECT_NE(refused.message().find(expected), std::string::npos) << refused.message();
  }
  // The file of another level under this level's name.
  ld::writeFile(dir + "/world/Other.ldtkl", ld::levelJson(dungeonLevel("Other", 4, 4, 5), true).dump());
  auto swapped = rewrite("world/Other.ldtkl");
  ASSERT_FALSE(swapped.ok());
  EXPECT_NE(swapped.message().find("differs from the project's level 'Outside'"), std::string::npos)
      << swapped.message();
}

TEST(LdtkImport, CollisionLayerChoiceAndNoSilentNonsense) {
  ld::Level level = dungeonLevel("Level_0", 8, 5, 4);
  ld::Layer second{"Hazards", "IntGrid", 5, {{1, "spikes"}}, -1, std::vector<int>(40, 0), false};
  second.csv[3] = 1;
  level.layers.insert(level.layers.begin(), second);
  ld::Project project = dungeon({level});
  project.definitions.push_back({"Hazards", "IntGrid", 5, {{1, "spikes"}}, -1, {}, false});
  project.levels.front().layers.back().identifier = "Ground";  // neither IntGrid layer is named for collision
  project.definitions[3].identifier = "Ground";
  const std::string path = ld::write(project, sgrl::test::scratchDir("ldtk_layers"), "p");
  auto nothing = importMap(path);
  ASSERT_FALSE(nothing.ok());
  EXPECT_NE(nothing.message().find("nothing marks which cells are blocked (IntGrid layers 'Hazards', 'Ground'; "
                                   "other layers 'Entities (Entities)', 'Decoration (Tiles)', 'Shading (AutoLayer)')"),
            std::string::npos)
      << nothing.message();
  ImportOptions options;
  options.tiledCollisionLayer = "Hazards";
  auto hazards = importMap(path, options);
  ASSERT_TRUE(hazards.ok()) << hazards.message();
  EXPECT_TRUE(hazards->grid.blocked(3, 4));  // csv index 3: row 0 from the top
  EXPECT_EQ(hazards->grid.blockedCount(), 1u);
  options.tiledCollisionLayer = "Shading";
  auto autoLayer = importMap(path, options);
  ASSERT_FALSE(autoLayer.ok());
  EXPECT_NE(autoLayer.message().find("is of type AutoLayer; collision comes from an IntGrid layer; it is drawn from "
                                     "the IntGrid layer 'Ground': choose that one"),
            std::string::npos)
      << autoLayer.message();
  options.tiledCollisionLayer = "Ground";
  options.ldtkIntGridValues = {"1", "2", "3"};
  project.levels.front().layers.back().csv.assign(40, 2);  // every cell water: all blocked
  ld::write(project, sgrl::test::scratchDir("ldtk_layers"), "p");
  auto all = importMap(path, options);
  ASSERT_FALSE(all.ok());
  EXPECT_NE(all.message().find("IntGrid layer 'Ground' of level 'Level_0' with --intgrid-value blocks every cell "
                               "(40 of 40 cells blocked"),
            std::string::npos)
      << all.message();
  options.ldtkIntGridValues = {"1"};
  auto none = importMap(path, options);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("leaves every cell free (0 of 40"), std::string::npos) << none.message();
  EXPECT_NE(none.message().find("choose the wall values with --intgrid-value V"), std::string::npos);
}

TEST(LdtkImport, MalformedProjectsAreNamedErrors) {
  const std::string dir = sgrl::test::scratchDir("ldtk_bad");
  const std::pair<std::string, std::string> cases[] = {
      {R"({"type":"map"})", "expected an LDtk project"},
      {R"({"levels":[]})", "the project has no level"},
      {R"({"levels":[{"identifier":"L","layerInstances":[{"__identifier":"C","__type":"IntGrid","__cWid":2,
         "__cHei":2,"intGridCsv":[1,0,0]}]}]})",
       "field 'intGridCsv': has 3 values; expected __cWid x __cHei = 4"},
      {R"({"levels":[{"identifier":"L","layerInstances":[{"__identifier":"C","__type":"IntGrid","__cWid":2,
         "__cHei":1}]}]})",
       "LDtk 0.8 or later"},
      {R"({"levels":[{"identifier":"L","layerInstances":[{"__identifier":"C","__type":"IntGrid","__cWid":2,
         "__cHei":1,"intGridCsv":[1,"x"]}]}]})",
       "intGridCsv[1]: is string; expected an integer value"},
      {R"({"levels":[{"identifier":"L"}]})", "has neither layerInstances nor externalRelPath"},
      {"{", "not valid JSON"},
  };
  for (const auto& [text, expected] : cases) {
    ld::writeFile(dir + "/bad.ldtk", text);
    auto imported = importMap(dir + "/bad.ldtk");
    ASSERT_FALSE(imported.ok()) << text;
    EXPECT_NE(imported.message().find(expected), std::string::npos) << imported.message();
  }
}

}  // namespace
