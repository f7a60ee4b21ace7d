#pragma once
// Test-side writer of LDtk projects (.ldtk) and level files (.ldtkl), written from the LDtk
// JSON documentation (https://ldtk.io/json/) independently of the importer: the fields a
// project saved by LDtk 1.x holds for levels, layer instances and layer definitions.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace sgrl::test::ldtk {

struct Value {
  int value = 0;
  std::string identifier;
};

struct Layer {
  std::string identifier;
  std::string type = "IntGrid";  ///< IntGrid, AutoLayer, Tiles or Entities
  int uid = 0;
  std::vector<Value> values;  ///< IntGrid: the defined values
  int autoSourceUid = -1;     ///< AutoLayer: the IntGrid layer it is drawn from
  std::vector<int> csv;       ///< IntGrid: width x height, rows from the top
  bool autoTiles = false;     ///< an IntGrid layer with auto-layer rules: autoLayerTiles filled
};

struct Level {
  std::string identifier, iid;
  int width = 0, height = 0;  ///< cells
  std::vector<Layer> layers;  ///< layer instances, top-most first as LDtk saves them
  bool external = false;      ///< saved in "<project>/<identifier>.ldtkl"
};

struct Project {
  std::vector<Layer> definitions;  ///< defs.layers (csv unused)
  std::vector<Level> levels;
  bool multiWorld = false;  ///< levels inside worlds[0] instead of the top-level "levels"
};

inline nlohmann::json layerInstance(const Layer& layer, const Level& level) {
  using nlohmann::json;
  json instance = {{"__identifier", layer.identifier},
                   {"__type", layer.type},
                   {"__cWid", level.width},
                   {"__cHei", level.height},
                   {"__gridSize", 16},
                   {"layerDefUid", layer.uid},
                   {"levelId", 0},
                   {"pxOffsetX", 0},
                   {"pxOffsetY", 0},
                   {"visible", true},
                   {"intGridCsv", json::array()},
                   {"autoLayerTiles", json::array()},
                   {"gridTiles", json::array()},
                   {"entityInstances", json::array()}};
  if (layer.type == "IntGrid") instance["intGridCsv"] = layer.csv;
  if (layer.autoTiles || layer.type == "AutoLayer")
    instance["autoLayerTiles"] = json::array({{{"px", {0, 0}}, {"src", {16, 0}}, {"f", 0}, {"t", 1}, {"d", {0, 0}}}});
  if (layer.type == "Entities")
    instance["entityInstances"] = json::array({{{"__identifier", "Player"}, {"px", {8, 8}}, {"width", 16}}});
  return instance;
}

inline nlohmann::json levelJson(const Level& level, bool withLayers) {
  using nlohmann::json;
  json entry = {{"identifier", level.identifier},
                {"iid", level.iid},
                {"uid", 0},
                {"worldX", 0},
                {"worldY", 0},
                {"pxWid", level.width * 16},
                {"pxHei", level.height * 16},
                {"externalRelPath", nullptr},
                {"layerInstances", nullptr}};
  if (withLayers) {
    json layers = json::array();
    for (const Layer& layer : level.layers) layers.push_back(layerInstance(layer, level));
    entry["layerInstances"] = layers;
  }
  return entry;
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  std::fwrite(text.data(), 1, text.size(), file);
  std::fclose(file);
}

/// Writes `<dir>/<name>.ldtk` (and the external levels' files under `<dir>/<name>/`); returns the project's path.
inline std::string write(const Project& project, const std::string& dir, const std::string& name) {
  using nlohmann::json;
  json defs = json::array();
  for (const Layer& layer : project.definitions) {
    json values = json::array();
    for (const Value& value : layer.values)
      values.push_back({{"value", value.value}, {"identifier", value.identifier}, {"color", "#FFFFFF"}});
    json def = {{"identifier", layer.identifier},
                {"type", layer.type},
                {"uid", layer.uid},
                {"gridSize", 16},
                {"intGridValues", values}};
    def["autoSourceLayerDefUid"] = layer.autoSourceUid >= 0 ? json(layer.autoSourceUid) : json(nullptr);
    defs.push_back(def);
  }
  bool anyExternal = false;
  json levels = json::array();
  for (const Level& level : project.levels) {
    json entry = levelJson(level, !level.external);
    if (level.external) {
      anyExternal = true;
      const std::string relative = name + "/" + level.identifier + ".ldtkl";
      entry["externalRelPath"] = relative;
      std::filesystem::create_directories(dir + "/" + name);
      writeFile(dir + "/" + relative, levelJson(level, true).dump(1));
    }
    levels.push_back(entry);
  }
  json root = {{"__header__", {{"fileType", "LDtk Project JSON"}, {"app", "LDtk"}}},
               {"jsonVersion", "1.5.3"},
               {"externalLevels", anyExternal},
               {"defs", {{"layers", defs}, {"entities", json::array()}, {"tilesets", json::array()}}}};
  if (project.multiWorld) {
    root["levels"] = json::array();
    root["worlds"] = json::array({{{"identifier", "World"}, {"iid", "w-1"}, {"levels", levels}}});
  } else {
    root["levels"] = levels;
    root["worlds"] = json::array();
  }
  const std::string path = dir + "/" + name + ".ldtk";
  writeFile(path, root.dump(1));
  return path;
}

}  // namespace sgrl::test::ldtk
