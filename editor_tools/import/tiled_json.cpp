// Tiled JSON maps (.tmj/.json) and JSON tilesets (.tsj).
#include <nlohmann/json.hpp>

#include <algorithm>

#include "import/import_text.h"
#include "import/json_fields.h"
#include "import/tiled_common.h"
#include "import/tiled_import.h"

namespace sgrl::tools {

namespace {

using detail::importError;
using detail::intField;
using detail::optionalReal;
using detail::optionalString;
using nlohmann::json;

// A property's value as text: strings as they are, bools "true"/"false", numbers as written.
std::string propertyText(const json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

// A layer's, tile's or object's custom properties as (name, text): Tiled >= 1.2 writes [{name, type, value}].
std::vector<std::pair<std::string, std::string>> readProperties(const json& owner) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto it = owner.find("properties");
  if (it == owner.end()) return out;
  if (it->is_array()) {
    for (const json& entry : *it)
      if (entry.is_object() && entry.value("name", json()).is_string() && entry.contains("value"))
        out.push_back({entry["name"].get<std::string>(), propertyText(entry["value"])});
  } else if (it->is_object()) {
    for (const auto& [name, value] : it->items()) out.push_back({name, propertyText(value)});
  }
  return out;
}

bool hasTrueProperty(const json& owner, const std::string& property) {
  const auto properties = readProperties(owner);
  return std::any_of(properties.begin(), properties.end(),
                     [&](const auto& entry) { return entry.first == property && detail::tiledTruthy(entry.second); });
}

Result<detail::TiledObject> readObject(const json& entry, const std::string& source, const std::string& where);

// The shapes Tiled's collision editor drew on one tile (its "objectgroup"), with the tile's
// own image size (image collection tilesets).
Status readTileShapes(const json& tile, std::uint32_t id, detail::TiledTilesetCollision& collision,
                      const std::string& source, const std::string& where) {
  const auto group = tile.find("objectgroup");
  if (group == tile.end() || group->is_null()) return Status::success();
  if (!group->is_object()) return importError(source, where + ", field 'objectgroup'", "expected an object layer");
  const auto objects = group->find("objects");
  if (objects == group->end() || objects->is_null()) return Status::success();
  if (!objects->is_array()) return importError(source, where + ", field 'objectgroup'.objects", "expected an array");
  if (objects->empty()) return Status::success();
  detail::TiledTileShapes shapes;
  shapes.id = id;
  for (auto [key, target] : {std::pair{"imagewidth", &shapes.width}, {"imageheight", &shapes.height}}) {
    auto value = optionalReal(tile, key, source, where);
    if (!value) return value.error();
    *target = *value;
  }
  for (std::size_t i = 0; i < objects->size(); ++i) {
    auto object = readObject((*objects)[i], source, where + ", objectgroup.objects[" + std::to_string(i) + "]");
    if (!object) return object.error();
    shapes.objects.push_back(std::move(*object));
  }
  collision.shapes.push_back(std::move(shapes));
  return Status::success();
}

Result<detail::TiledTilesetCollision> collisionTileIds(const json& tileset, const std::string& property,
                                                       const std::string& source, const std::string& where) {
  if (!tileset.is_object()) return importError(source, where, "expected a tileset object");
  detail::TiledTilesetCollision collision;
  for (auto [key, target] : {std::pair{"tilewidth", &collision.tileWidth}, {"tileheight", &collision.tileHeight}}) {
    auto value = optionalReal(tileset, key, source, where);
    if (!value) return value.error();
    *target = *value;
  }
  if (const auto offset = tileset.find("tileoffset"); offset != tileset.end() && offset->is_object())
    for (auto [key, target] : {std::pair{"x", &collision.offsetX}, {"y", &collision.offsetY}}) {
      auto value = optionalReal(*offset, key, source, where + ", field 'tileoffset'");
      if (!value) return value.error();
      *target = *value;
    }
  std::vector<std::uint32_t>& ids = collision.ids;
  if (const auto tiles = tileset.find("tiles"); tiles != tileset.end()) {
    if (!tiles->is_array()) return importError(source, where + ", field 'tiles'", "expected an array");
    for (std::size_t i = 0; i < tiles->size(); ++i) {
      const json& tile = (*tiles)[i];
      const std::string tileWhere = where + ", tiles[" + std::to_string(i) + "]";
      if (!tile.is_object()) return importError(source, tileWhere, "expected a tile object");
      auto id = intField(tile, "id", source, tileWhere);
      if (!id) return id.error();
      if (*id < 0 || *id > detail::kTiledGidMask)
        return importError(source, tileWhere + ", field 'id'", "is out of range");
      if (hasTrueProperty(tile, property)) ids.push_back(static_cast<std::uint32_t>(*id));
      if (Status ok = readTileShapes(tile, static_cast<std::uint32_t>(*id), collision, source, tileWhere); !ok)
        return ok.error();
    }
  }
  if (const auto old = tileset.find("tileproperties"); old != tileset.end() && old->is_object()) {
    for (const auto& [key, properties] : old->items()) {
      const auto id = detail::parseInteger(key);
      if (!id || *id < 0 || *id > detail::kTiledGidMask)
        return importError(source, where + ", field 'tileproperties'",
                           "key " + detail::quoted(key) + " is not a tile id");
      if (properties.is_object() && properties.contains(property) &&
          detail::tiledTruthy(propertyText(properties[property])))
        ids.push_back(static_cast<std::uint32_t>(*id));
    }
  }
  return collision;
}

Status readTilesets(const json& root, detail::TiledMapData& map, const std::string& path, const std::string& property) {
  const auto tilesets = root.find("tilesets");
  if (tilesets == root.end()) return Status::success();
  if (!tilesets->is_array()) return importError(path, "field 'tilesets'", "expected an array");
  for (std::size_t i = 0; i < tilesets->size(); ++i) {
    const json& tileset = (*tilesets)[i];
    const std::string where = "tilesets[" + std::to_string(i) + "]";
    if (!tileset.is_object()) return importError(path, where, "expected a tileset object");
    auto firstGid = intField(tileset, "firstgid", path, where);
    if (!firstGid) return firstGid.error();
    auto sourceFile = optionalString(tileset, "source", path, where);
    if (!sourceFile) return sourceFile.error();
    Result<detail::TiledTilesetCollision> collision = detail::TiledTilesetCollision{};
    if (!sourceFile->empty()) {
      collision =
          detail::loadExternalTileset(detail::resolveRelative(detail::parentFolder(path), *sourceFile), property);
      if (!collision)
        return importError(path, where + ", field 'source'", "external tileset failed: " + collision.message());
    } else {
      collision = collisionTileIds(tileset, property, path, where);
      if (!collision) return collision.error();
    }
    if (Status added = detail::addTilesetCollision(map, *firstGid, *collision, path, where); !added) return added;
  }
  return Status::success();
}

// Data of one finite layer or one chunk: a JSON array of GIDs or an encoded string.
Result<std::vector<std::uint32_t>> readData(const json& owner, const detail::TiledEncoding& encoding,
                                            std::int64_t count, const std::string& source, const std::string& where) {
  const auto data = owner.find("data");
  const std::string dataWhere = where + ", field 'data'";
  if (data == owner.end()) return importError(source, dataWhere, "missing; expected the layer's tiles");
  if (data->is_array()) {
    if (static_cast<std::int64_t>(data->size()) != count)
      return importError(
          source, dataWhere,
          "has " + std::to_string(data->size()) + " tiles; expected width x height = " + std::to_string(count));
    std::vector<std::uint32_t> gids;
    gids.reserve(data->size());
    for (std::size_t i = 0; i < data->size(); ++i) {
      const json& gid = (*data)[i];
      if (!gid.is_number_integer() || gid.get<std::int64_t>() < 0 || gid.get<std::uint64_t>() > 0xFFFFFFFFull)
        return importError(source, dataWhere + "[" + std::to_string(i) + "]", "expected an unsigned 32-bit tile GID");
      gids.push_back(static_cast<std::uint32_t>(gid.get<std::uint64_t>()));  // flip flags kept
    }
    return gids;
  }
  if (data->is_string()) {
    if (encoding.encoding != "base64")
      return importError(source, where + ", field 'encoding'",
                         "is " + detail::quoted(encoding.encoding) + " but data is a string; expected base64");
    return detail::decodeTiledGids(data->get<std::string>(), encoding, count, source, dataWhere);
  }
  return importError(source, dataWhere,
                     "is " + std::string(data->type_name()) + "; expected an array or a base64 string");
}

Status readTileLayer(const json& layer, bool inheritedProperty, detail::TiledMapData& map, const std::string& source,
                     const std::string& where, const std::string& property) {
  detail::TiledTileLayer tiles;
  auto name = optionalString(layer, "name", source, where);
  if (!name) return name.error();
  tiles.name = *name;
  const std::string named = where + " '" + tiles.name + "'";
  tiles.hasCollisionProperty = inheritedProperty || hasTrueProperty(layer, property);
  detail::TiledEncoding encoding;
  auto encodingName = optionalString(layer, "encoding", source, named);
  if (!encodingName) return encodingName.error();
  auto compression = optionalString(layer, "compression", source, named);
  if (!compression) return compression.error();
  encoding.encoding = encodingName->empty() ? "csv" : *encodingName;
  encoding.compression = *compression;

  if (!map.infinite) {
    auto width = intField(layer, "width", source, named);
    if (!width) return width.error();
    auto height = intField(layer, "height", source, named);
    if (!height) return height.error();
    if (*width != map.width || *height != map.height)
      return importError(source, named + ", fields 'width'/'height'",
                         std::to_string(*width) + " x " + std::to_string(*height) + " differs from the map's " +
                             std::to_string(map.width) + " x " + std::to_string(map.height));
    auto gids = readData(layer, encoding, map.width * map.height, source, named);
    if (!gids) return gids.error();
    tiles.blocks.push_back({0, 0, map.width, map.height, std::move(*gids)});
  } else {
    const auto chunks = layer.find("chunks");
    if (chunks == layer.end() || !chunks->is_array())
      return importError(source, named + ", field 'chunks'", "missing; an infinite map's tile layers hold chunks");
    for (std::size_t i = 0; i < chunks->size(); ++i) {
      const json& chunk = (*chunks)[i];
      const std::string chunkWhere = named + ", chunks[" + std::to_string(i) + "]";
      if (!chunk.is_object()) return importError(source, chunkWhere, "expected a chunk object");
      detail::TiledBlock block;
      for (auto [key, target] :
           {std::pair{"x", &block.x}, {"y", &block.y}, {"width", &block.width}, {"height", &block.height}}) {
        auto value = intField(chunk, key, source, chunkWhere);
        if (!value) return value.error();
        *target = *value;
      }
      if (Status ok = detail::checkTiledBlockSize(block.x, block.y, block.width, block.height, source, chunkWhere); !ok)
        return ok;
      auto gids = readData(chunk, encoding, block.width * block.height, source, chunkWhere);
      if (!gids) return gids.error();
      block.gids = std::move(*gids);
      tiles.blocks.push_back(std::move(block));
    }
  }
  map.layers.push_back(std::move(tiles));
  return Status::success();
}

// A layer's or group's offsetx/offsety (pixels, 0 when absent) added to the inherited offset.
Status addOffset(const json& layer, const std::string& source, const std::string& where, double& offsetX,
                 double& offsetY) {
  auto x = optionalReal(layer, "offsetx", source, where);
  if (!x) return x.error();
  auto y = optionalReal(layer, "offsety", source, where);
  if (!y) return y.error();
  offsetX += *x;
  offsetY += *y;
  return Status::success();
}

Result<std::vector<std::pair<double, double>>> readPoints(const json& list, const std::string& source,
                                                          const std::string& where) {
  if (!list.is_array()) return importError(source, where, "expected an array of {x, y} points");
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string pointWhere = where + "[" + std::to_string(i) + "]";
    if (!list[i].is_object()) return importError(source, pointWhere, "expected an {x, y} point");
    auto x = optionalReal(list[i], "x", source, pointWhere);
    if (!x) return x.error();
    auto y = optionalReal(list[i], "y", source, pointWhere);
    if (!y) return y.error();
    points.push_back({*x, *y});
  }
  return points;
}

Result<detail::TiledObject> readObject(const json& entry, const std::string& source, const std::string& where) {
  if (!entry.is_object()) return importError(source, where, "expected an object");
  detail::TiledObject object;
  object.properties = readProperties(entry);
  if (entry.contains("id")) {
    auto id = intField(entry, "id", source, where);
    if (!id) return id.error();
    object.id = *id;
  }
  auto name = optionalString(entry, "name", source, where);
  if (!name) return name.error();
  object.name = *name;
  for (const char* key : {"type", "class"}) {  // "class" in Tiled 1.9, "type" before and after
    auto className = optionalString(entry, key, source, where);
    if (!className) return className.error();
    if (!className->empty()) object.className = *className;
  }
  auto templateFile = optionalString(entry, "template", source, where);
  if (!templateFile) return templateFile.error();
  object.templateFile = *templateFile;
  for (auto [key, target] : {std::pair{"x", &object.x},
                             {"y", &object.y},
                             {"width", &object.width},
                             {"height", &object.height},
                             {"rotation", &object.rotation}}) {
    auto value = optionalReal(entry, key, source, where);
    if (!value) return value.error();
    *target = *value;
  }
  const auto flag = [&](const char* key) {
    return entry.contains(key) && entry[key].is_boolean() && entry[key].get<bool>();
  };
  if (flag("ellipse")) {
    object.shape = detail::TiledShape::Ellipse;
  } else if (flag("point")) {
    object.shape = detail::TiledShape::Point;
  } else if (entry.contains("polygon") || entry.contains("polyline")) {
    const bool closed = entry.contains("polygon");
    object.shape = closed ? detail::TiledShape::Polygon : detail::TiledShape::Polyline;
    auto points = readPoints(entry[closed ? "polygon" : "polyline"], source,
                             where + ", field '" + (closed ? "polygon" : "polyline") + "'");
    if (!points) return points.error();
    object.points = std::move(*points);
  } else if (entry.contains("text")) {
    object.shape = detail::TiledShape::Text;
  } else if (entry.contains("gid")) {
    object.shape = detail::TiledShape::Tile;
  }
  return object;
}

Status readObjectLayer(const json& layer, bool inheritedProperty, double offsetX, double offsetY,
                       detail::TiledMapData& map, const std::string& source, const std::string& where,
                       const std::string& property) {
  detail::TiledObjectLayer objects;
  auto name = optionalString(layer, "name", source, where);
  if (!name) return name.error();
  objects.name = *name;
  const std::string named = where + " '" + objects.name + "'";
  objects.hasCollisionProperty = inheritedProperty || hasTrueProperty(layer, property);
  objects.offsetX = offsetX;
  objects.offsetY = offsetY;
  if (Status ok = addOffset(layer, source, named, objects.offsetX, objects.offsetY); !ok) return ok;
  if (const auto list = layer.find("objects"); list != layer.end()) {
    if (!list->is_array()) return importError(source, named + ", field 'objects'", "expected an array");
    for (std::size_t i = 0; i < list->size(); ++i) {
      auto object = readObject((*list)[i], source, named + ", objects[" + std::to_string(i) + "]");
      if (!object) return object.error();
      objects.objects.push_back(std::move(*object));
    }
  }
  map.objectLayers.push_back(std::move(objects));
  return Status::success();
}

// Groups pass their collision property and their pixel offset on to the layers inside.
Status readLayers(const json& owner, bool inheritedProperty, double offsetX, double offsetY, detail::TiledMapData& map,
                  const std::string& source, const std::string& where, const std::string& property, int depth) {
  const auto layers = owner.find("layers");
  if (layers == owner.end() || !layers->is_array())
    return importError(source, where.empty() ? "field 'layers'" : where + ", field 'layers'",
                       "missing; expected an array of layers");
  if (depth > 64) return importError(source, where, "group layers nest too deeply");
  for (std::size_t i = 0; i < layers->size(); ++i) {
    const json& layer = (*layers)[i];
    const std::string layerWhere = (where.empty() ? "" : where + "/") + "layers[" + std::to_string(i) + "]";
    if (!layer.is_object()) return importError(source, layerWhere, "expected a layer object");
    auto type = optionalString(layer, "type", source, layerWhere);
    if (!type) return type.error();
    if (*type == "tilelayer") {
      if (Status ok = readTileLayer(layer, inheritedProperty, map, source, layerWhere, property); !ok) return ok;
    } else if (*type == "group") {
      const bool groupProperty = inheritedProperty || hasTrueProperty(layer, property);
      double groupX = offsetX, groupY = offsetY;
      if (Status ok = addOffset(layer, source, layerWhere, groupX, groupY); !ok) return ok;
      if (Status ok = readLayers(layer, groupProperty, groupX, groupY, map, source, layerWhere, property, depth + 1);
          !ok)
        return ok;
    } else if (*type == "objectgroup") {
      if (Status ok = readObjectLayer(layer, inheritedProperty, offsetX, offsetY, map, source, layerWhere, property);
          !ok)
        return ok;
    } else if (*type != "imagelayer") {
      return importError(
          source, layerWhere + ", field 'type'",
          detail::quoted(*type) + " is not a layer type; expected tilelayer, group, objectgroup or imagelayer");
    }
  }
  return Status::success();
}

Result<ImportedMap> parseJsonMap(std::string_view text, const std::string& path, const ImportOptions& options) {
  auto parsed = detail::parseJson(text, path);
  if (!parsed) return parsed.error();
  const json& root = *parsed;
  if (!root.is_object()) return importError(path, "JSON", "expected a Tiled map object at the top level");
  if (auto type = optionalString(root, "type", path, "map"); !type || (!type->empty() && *type != "map"))
    return importError(path, "field 'type'", "expected \"map\" (is this a tileset or another file?)");
  auto orientation = optionalString(root, "orientation", path, "map");
  if (!orientation) return orientation.error();
  if (!orientation->empty() && *orientation != "orthogonal")
    return importError(path, "field 'orientation'",
                       detail::quoted(*orientation) + " is not supported; expected orthogonal");

  detail::TiledMapData map;
  if (const auto infinite = root.find("infinite"); infinite != root.end()) {
    if (!infinite->is_boolean()) return importError(path, "field 'infinite'", "expected true or false");
    map.infinite = infinite->get<bool>();
  }
  if (!map.infinite) {
    auto width = intField(root, "width", path, "map");
    if (!width) return width.error();
    auto height = intField(root, "height", path, "map");
    if (!height) return height.error();
    if (Status ok = detail::checkTiledBlockSize(0, 0, *width, *height, path, "map width/height"); !ok)
      return ok.error();
    map.width = *width;
    map.height = *height;
  }
  if (Status ok = readTilesets(root, map, path, options.tiledCollisionProperty); !ok) return ok.error();
  for (auto [key, target] : {std::pair{"tilewidth", &map.tileWidth}, {"tileheight", &map.tileHeight}})
    if (root.contains(key)) {
      auto value = intField(root, key, path, "map");
      if (!value) return value.error();
      *target = *value;
    }
  if (Status ok = readLayers(root, false, 0.0, 0.0, map, path, "", options.tiledCollisionProperty, 0); !ok)
    return ok.error();
  auto declared = detail::declaredAgentSize(readProperties(root), path);
  if (!declared) return declared.error();
  auto grid = detail::buildTiledGrid(std::move(map), options, path);
  if (!grid) return grid.error();
  return ImportedMap{std::move(*grid), path, "tiled-json", *declared};
}

}  // namespace

Result<ImportedMap> parseTiledJsonMap(std::string_view text, const std::string& path, const ImportOptions& options) {
  try {
    return parseJsonMap(text, path, options);
  } catch (const std::exception& error) {  // a structure this parser did not foresee
    return importError(path, "JSON", std::string("unexpected structure (") + error.what() + ")");
  }
}

Result<Grid> parseTiledJson(std::string_view text, const std::string& path, const ImportOptions& options) {
  auto map = parseTiledJsonMap(text, path, options);
  if (!map) return map.error();
  return std::move(map->grid);
}

namespace detail {

Result<TiledTilesetCollision> parseJsonTilesetText(std::string_view text, const std::string& path,
                                                   const std::string& property) {
  try {
    auto parsed = detail::parseJson(text, path);
    if (!parsed) return parsed.error();
    return collisionTileIds(*parsed, property, path, "tileset");
  } catch (const std::exception& error) {
    return importError(path, "JSON", std::string("unexpected structure (") + error.what() + ")");
  }
}

}  // namespace detail

}  // namespace sgrl::tools
