#include "import/ldtk_import.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <vector>

#include "import/import_text.h"
#include "import/json_fields.h"

namespace sgrl::tools {

namespace {

using detail::importError;
using detail::intField;
using detail::optionalString;
using nlohmann::json;

struct IntGridValueName {
  std::int64_t value = 0;
  std::string identifier;
};

struct LayerDefinition {
  std::int64_t uid = 0;
  std::string identifier;
  std::vector<IntGridValueName> values;  ///< IntGrid layers: the values the project defines
  std::int64_t autoSourceUid = -1;       ///< AutoLayer: the IntGrid layer it is drawn from
};

struct LayerInstance {
  std::string identifier, type;  ///< type: IntGrid, AutoLayer, Tiles or Entities
  std::int64_t width = 0, height = 0, definitionUid = -1;
  const json* intGridCsv = nullptr;
};

struct Level {
  std::string identifier, iid, externalPath;
  const json* layers = nullptr;  ///< layerInstances (null when the level is in its own file)
};

bool isNamed(const std::string& name, std::initializer_list<const char*> names) {
  const std::string lower = detail::toLower(name);
  return std::any_of(names.begin(), names.end(), [&](const char* candidate) { return lower == candidate; });
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "'" : ", '") + name + "'";
  return out.empty() ? "none" : out;
}

Result<std::vector<LayerDefinition>> readDefinitions(const json& root, const std::string& source) {
  std::vector<LayerDefinition> definitions;
  const auto defs = root.find("defs");
  if (defs == root.end() || !defs->is_object()) return definitions;  // the values then have no names
  const auto layers = defs->find("layers");
  if (layers == defs->end() || layers->is_null()) return definitions;
  if (!layers->is_array()) return importError(source, "defs, field 'layers'", "expected an array");
  for (std::size_t i = 0; i < layers->size(); ++i) {
    const json& layer = (*layers)[i];
    const std::string where = "defs.layers[" + std::to_string(i) + "]";
    if (!layer.is_object()) return importError(source, where, "expected a layer definition object");
    LayerDefinition definition;
    auto uid = intField(layer, "uid", source, where);
    if (!uid) return uid.error();
    definition.uid = *uid;
    auto identifier = optionalString(layer, "identifier", source, where);
    if (!identifier) return identifier.error();
    definition.identifier = *identifier;
    if (const auto autoSource = layer.find("autoSourceLayerDefUid");
        autoSource != layer.end() && autoSource->is_number_integer())
      definition.autoSourceUid = autoSource->get<std::int64_t>();
    if (const auto values = layer.find("intGridValues"); values != layer.end() && values->is_array())
      for (std::size_t k = 0; k < values->size(); ++k) {
        const std::string valueWhere = where + ".intGridValues[" + std::to_string(k) + "]";
        if (!(*values)[k].is_object()) return importError(source, valueWhere, "expected a value object");
        auto value = intField((*values)[k], "value", source, valueWhere);
        if (!value) return value.error();
        auto name = optionalString((*values)[k], "identifier", source, valueWhere);
        if (!name) return name.error();
        definition.values.push_back({*value, *name});
      }
    definitions.push_back(std::move(definition));
  }
  return definitions;
}

Status readLevels(const json& list, std::vector<Level>& levels, const std::string& source, const std::string& where) {
  if (list.is_null()) return Status::success();
  if (!list.is_array()) return importError(source, where, "expected an array of levels");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& entry = list[i];
    const std::string levelWhere = where + "[" + std::to_string(i) + "]";
    if (!entry.is_object()) return importError(source, levelWhere, "expected a level object");
    Level level;
    for (auto [key, target] :
         {std::pair{"identifier", &level.identifier}, {"iid", &level.iid}, {"externalRelPath", &level.externalPath}}) {
      auto value = optionalString(entry, key, source, levelWhere);
      if (!value) return value.error();
      *target = *value;
    }
    if (const auto layers = entry.find("layerInstances"); layers != entry.end() && !layers->is_null())
      level.layers = &*layers;
    levels.push_back(std::move(level));
  }
  return Status::success();
}

std::vector<std::string> levelNames(const std::vector<Level>& levels) {
  std::vector<std::string> names;
  names.reserve(levels.size());
  for (const Level& level : levels) names.push_back(level.identifier);
  return names;
}

Result<const Level*> chooseLevel(const std::vector<Level>& levels, const ImportOptions& options,
                                 const std::string& source) {
  if (levels.empty()) return importError(source, "levels", "the project has no level; expected at least one");
  if (!options.ldtkLevel.empty()) {
    for (const Level& level : levels)
      if (level.identifier == options.ldtkLevel || (!level.iid.empty() && level.iid == options.ldtkLevel))
        return &level;
    return importError(source, "levels",
                       "no level with identifier or iid '" + options.ldtkLevel +
                           "' (--ldtk-level, matched exactly); levels: " + quotedList(levelNames(levels)));
  }
  if (levels.size() == 1) return &levels.front();
  return importError(source, "levels",
                     "the project has " + std::to_string(levels.size()) + " levels (" + quotedList(levelNames(levels)) +
                         "); choose one with --ldtk-level ID");
}

// LDtk writes a level file's path relative to the project, inside the project's folder
// (normally "<project>/<level>.ldtkl"); anything else is refused before a file is opened.
Result<std::string> externalLevelPath(const Level& level, const std::string& source) {
  const std::string where = "level '" + level.identifier + "', field 'externalRelPath'";
  std::string relative = level.externalPath;
  std::replace(relative.begin(), relative.end(), '\\', '/');
  const std::filesystem::path path(relative);
  if (path.is_absolute() || path.has_root_name() || (!relative.empty() && relative.front() == '/'))
    return importError(
        source, where,
        detail::quoted(level.externalPath) + " is absolute; expected a path relative to the project file");
  for (const auto& part : path)
    if (part == "..")
      return importError(source, where,
                         detail::quoted(level.externalPath) +
                             " leaves the project's folder (..); expected a level file beside or below the project");
  if (detail::lowerExtension(relative) != ".ldtkl")
    return importError(source, where, detail::quoted(level.externalPath) + " is not a .ldtkl level file");
  return detail::resolveRelative(detail::parentFolder(source), relative);
}

Result<std::vector<LayerInstance>> readLayerInstances(const json& list, const std::string& source,
                                                      const std::string& where) {
  if (!list.is_array()) return importError(source, where + ", field 'layerInstances'", "expected an array");
  std::vector<LayerInstance> layers;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& entry = list[i];
    const std::string layerWhere = where + ", layerInstances[" + std::to_string(i) + "]";
    if (!entry.is_object()) return importError(source, layerWhere, "expected a layer object");
    LayerInstance layer;
    auto identifier = optionalString(entry, "__identifier", source, layerWhere);
    if (!identifier) return identifier.error();
    layer.identifier = *identifier;
    auto type = optionalString(entry, "__type", source, layerWhere);
    if (!type) return type.error();
    layer.type = *type;
    if (const auto uid = entry.find("layerDefUid"); uid != entry.end() && uid->is_number_integer())
      layer.definitionUid = uid->get<std::int64_t>();
    if (layer.type == "IntGrid") {
      const std::string named = layerWhere + " '" + layer.identifier + "'";
      for (auto [key, target] : {std::pair{"__cWid", &layer.width}, {"__cHei", &layer.height}}) {
        auto value = intField(entry, key, source, named);
        if (!value) return value.error();
        *target = *value;
      }
      const auto csv = entry.find("intGridCsv");
      if (csv == entry.end() || !csv->is_array())
        return importError(source, named + ", field 'intGridCsv'",
                           "missing; expected the layer's values (saved by LDtk 0.8 or later: open and save the "
                           "project in a current LDtk)");
      layer.intGridCsv = &*csv;
    }
    layers.push_back(std::move(layer));
  }
  return layers;
}

std::string layerInventory(const std::vector<LayerInstance>& layers) {
  std::vector<std::string> intGrid, other;
  for (const LayerInstance& layer : layers)
    (layer.type == "IntGrid" ? intGrid : other)
        .push_back(layer.identifier + (layer.type == "IntGrid" ? "" : " (" + layer.type + ")"));
  return "IntGrid layers " + quotedList(intGrid) + "; other layers " + quotedList(other);
}

const LayerDefinition* definitionOf(const std::vector<LayerDefinition>& definitions, std::int64_t uid) {
  for (const LayerDefinition& definition : definitions)
    if (definition.uid == uid) return &definition;
  return nullptr;
}

Result<const LayerInstance*> chooseLayer(const std::vector<LayerInstance>& layers,
                                         const std::vector<LayerDefinition>& definitions, const ImportOptions& options,
                                         const std::string& source, const std::string& where) {
  const std::string& wanted = options.tiledCollisionLayer;
  if (!wanted.empty()) {
    for (const LayerInstance& layer : layers) {
      if (layer.identifier != wanted) continue;
      if (layer.type == "IntGrid") return &layer;
      std::string hint;
      const LayerDefinition* own = definitionOf(definitions, layer.definitionUid);
      if (const LayerDefinition* sourceLayer = own ? definitionOf(definitions, own->autoSourceUid) : nullptr)
        hint = "; it is drawn from the IntGrid layer '" + sourceLayer->identifier + "': choose that one";
      return importError(source, where,
                         "layer '" + wanted + "' (--collision-layer) is of type " + layer.type +
                             "; collision comes from an IntGrid layer" + hint + " (" + layerInventory(layers) + ")");
    }
    return importError(
        source, where,
        "no layer named '" + wanted + "' (--collision-layer, matched exactly); " + layerInventory(layers));
  }
  std::vector<const LayerInstance*> intGrid;
  for (const LayerInstance& layer : layers)
    if (layer.type == "IntGrid") intGrid.push_back(&layer);
  for (const LayerInstance* layer : intGrid)
    if (isNamed(layer->identifier, {"collision", "collisions", "walls"})) return layer;
  if (intGrid.size() == 1) return intGrid.front();
  return importError(source, where,
                     "nothing marks which cells are blocked (" + layerInventory(layers) +
                         "); name the IntGrid layer that holds the walls Collision or Walls, or choose it with "
                         "--collision-layer NAME");
}

std::string valueInventory(const LayerDefinition* definition) {
  if (!definition || definition->values.empty()) return "the project names no values";
  std::string out = "values";
  for (const IntGridValueName& value : definition->values)
    out += (out == "values" ? " " : ", ") + std::to_string(value.value) +
           (value.identifier.empty() ? "" : " '" + value.identifier + "'");
  return out;
}

// The blocked values and how they were chosen (for messages).
Result<std::pair<std::set<std::int64_t>, std::string>> chooseValues(const LayerDefinition* definition,
                                                                    const ImportOptions& options,
                                                                    const std::string& source,
                                                                    const std::string& where) {
  std::set<std::int64_t> values;
  const std::vector<IntGridValueName> none;
  const std::vector<IntGridValueName>& named = definition ? definition->values : none;
  if (!options.ldtkIntGridValues.empty()) {
    for (const std::string& wanted : options.ldtkIntGridValues) {
      const auto number = detail::parseInteger(wanted);
      const auto match = std::find_if(named.begin(), named.end(), [&](const IntGridValueName& value) {
        return number ? value.value == *number : value.identifier == wanted;
      });
      if (match != named.end()) {
        values.insert(match->value);
      } else if (number && named.empty() && *number > 0) {
        values.insert(*number);  // the project defines no values: trust the number
      } else {
        return importError(source, where,
                           "--intgrid-value '" + wanted +
                               "' is not a value of this layer (numbers and identifiers "
                               "are matched exactly); " +
                               valueInventory(definition));
      }
    }
    return std::pair{values, std::string("--intgrid-value")};
  }
  for (const IntGridValueName& value : named)
    if (isNamed(value.identifier, {"collision", "wall", "walls", "solid"})) values.insert(value.value);
  if (!values.empty()) return std::pair{values, std::string("values named collision, wall, walls or solid")};
  return std::pair{values, std::string("every value > 0")};
}

Status checkLayerSize(const LayerInstance& layer, const std::string& source, const std::string& where) {
  if (layer.width <= 0 || layer.height <= 0 || layer.width > detail::kMaxImportCells ||
      layer.height > detail::kMaxImportCells || layer.width * layer.height > detail::kMaxImportCells)
    return importError(
        source, where,
        "size " + std::to_string(layer.width) + " x " + std::to_string(layer.height) + " cells is empty or too large");
  if (static_cast<std::int64_t>(layer.intGridCsv->size()) != layer.width * layer.height)
    return importError(source, where + ", field 'intGridCsv'",
                       "has " + std::to_string(layer.intGridCsv->size()) +
                           " values; expected __cWid x __cHei = " + std::to_string(layer.width * layer.height));
  return Status::success();
}

Result<Grid> buildGrid(const json& root, const std::string& path, const ImportOptions& options) {
  if (!root.is_object() || (!root.contains("levels") && !root.contains("worlds")))
    return importError(path, "JSON", "expected an LDtk project (an object with 'levels'); is this an .ldtk file?");
  auto definitions = readDefinitions(root, path);
  if (!definitions) return definitions.error();
  std::vector<Level> levels;
  if (const auto list = root.find("levels"); list != root.end())
    if (Status ok = readLevels(*list, levels, path, "levels"); !ok) return ok.error();
  if (const auto worlds = root.find("worlds"); worlds != root.end() && worlds->is_array())
    for (std::size_t i = 0; i < worlds->size(); ++i)
      if ((*worlds)[i].is_object() && (*worlds)[i].contains("levels"))
        if (Status ok = readLevels((*worlds)[i]["levels"], levels, path, "worlds[" + std::to_string(i) + "].levels");
            !ok)
          return ok.error();
  auto level = chooseLevel(levels, options, path);
  if (!level) return level.error();

  // A level saved in its own file: its layers are read from there.
  std::string source = path;
  json external;
  const json* layerList = (*level)->layers;
  if (layerList == nullptr) {
    if ((*level)->externalPath.empty())
      return importError(path, "level '" + (*level)->identifier + "'",
                         "has neither layerInstances nor externalRelPath; expected one");
    auto file = externalLevelPath(**level, path);
    if (!file) return file.error();
    auto text = detail::readWholeFile(*file);
    if (!text)
      return importError(path, "level '" + (*level)->identifier + "', field 'externalRelPath'",
                         "level file failed: " + text.message());
    auto parsed = detail::parseJson(*text, *file);
    if (!parsed) return parsed.error();
    external = std::move(*parsed);
    source = *file;
    if (!external.is_object()) return importError(source, "JSON", "expected a level object");
    auto identifier = optionalString(external, "identifier", source, "level");
    if (!identifier) return identifier.error();
    if (!identifier->empty() && *identifier != (*level)->identifier)
      return importError(source, "field 'identifier'",
                         detail::quoted(*identifier) + " differs from the project's level '" + (*level)->identifier +
                             "'; expected the file the project names");
    const auto layers = external.find("layerInstances");
    if (layers == external.end() || layers->is_null())
      return importError(source, "field 'layerInstances'", "missing; expected the level's layers");
    layerList = &*layers;
  }
  const std::string where = "level '" + (*level)->identifier + "'";
  auto layers = readLayerInstances(*layerList, source, where);
  if (!layers) return layers.error();
  auto layer = chooseLayer(*layers, *definitions, options, source, where);
  if (!layer) return layer.error();
  const LayerInstance& chosen = **layer;
  const std::string layerWhere = where + ", layer '" + chosen.identifier + "'";
  if (Status size = checkLayerSize(chosen, source, layerWhere); !size) return size.error();
  const LayerDefinition* definition = definitionOf(*definitions, chosen.definitionUid);
  auto values = chooseValues(definition, options, source, layerWhere);
  if (!values) return values.error();
  const auto& [blockedValues, howChosen] = *values;

  Grid grid(static_cast<int>(chosen.width), static_cast<int>(chosen.height));
  const json& csv = *chosen.intGridCsv;
  for (std::int64_t row = 0; row < chosen.height; ++row)
    for (std::int64_t column = 0; column < chosen.width; ++column) {
      const json& cell = csv[static_cast<std::size_t>(row * chosen.width + column)];
      if (!cell.is_number_integer())
        return importError(source, layerWhere + ", intGridCsv[" + std::to_string(row * chosen.width + column) + "]",
                           "is " + std::string(cell.type_name()) + "; expected an integer value");
      const std::int64_t value = cell.get<std::int64_t>();
      if (blockedValues.empty() ? value > 0 : blockedValues.count(value) > 0)
        grid.setBlocked(static_cast<int>(column), static_cast<int>(chosen.height - 1 - row));
    }
  const std::size_t blocked = grid.blockedCount(), cells = grid.cellCount();
  if (blocked == 0 || blocked == cells)
    return importError(source, "collision",
                       "IntGrid layer '" + chosen.identifier + "' of " + where + " with " + howChosen +
                           (blocked == 0 ? " leaves every cell free" : " blocks every cell") + " (" +
                           std::to_string(blocked) + " of " + std::to_string(cells) + " cells blocked; " +
                           valueInventory(definition) + "; " + layerInventory(*layers) +
                           "); choose the wall values with --intgrid-value V or the layer with --collision-layer NAME");
  return grid;
}

}  // namespace

Result<Grid> parseLdtk(std::string_view text, const std::string& path, const ImportOptions& options) {
  try {
    auto parsed = detail::parseJson(text, path);
    if (!parsed) return parsed.error();
    return buildGrid(*parsed, path, options);
  } catch (const std::exception& error) {  // a structure this parser did not foresee
    return importError(path, "JSON", std::string("unexpected structure (") + error.what() + ")");
  }
}

Result<ImportedMap> importLdtk(const std::string& path, const ImportOptions& options) {
  auto text = detail::readWholeFile(path);
  if (!text) return text.error();
  auto grid = parseLdtk(*text, path, options);
  if (!grid) return grid.error();
  return ImportedMap{std::move(*grid), path, "ldtk", std::nullopt};
}

}  // namespace sgrl::tools
