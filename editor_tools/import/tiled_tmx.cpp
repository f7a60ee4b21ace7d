// Tiled XML maps (.tmx) and XML tilesets (.tsx), read with tinyxml2.
#include <tinyxml2.h>

#include <algorithm>
#include <cstring>
#include <string_view>

#include "import/import_text.h"
#include "import/tiled_common.h"
#include "import/tiled_import.h"

namespace sgrl::tools {

namespace {

using detail::importError;
using tinyxml2::XMLElement;

std::string at(const XMLElement& element) {
  return "line " + std::to_string(element.GetLineNum()) + " <" + element.Name() + ">";
}

Result<std::int64_t> intAttribute(const XMLElement& element, const char* name, const std::string& source,
                                  std::optional<std::int64_t> fallback = std::nullopt) {
  const char* text = element.Attribute(name);
  if (!text) {
    if (fallback) return *fallback;
    return importError(source, at(element) + ", attribute '" + name + "'", "missing; expected an integer");
  }
  const auto value = detail::parseInteger(text);
  if (!value || !detail::magnitudeAtMost(*value, detail::kMaxImportCells))
    return importError(source, at(element) + ", attribute '" + name + "'",
                       detail::quoted(text) + " is not valid; expected an integer");
  return *value;
}

std::string stringAttribute(const XMLElement& element, const char* name) {
  const char* text = element.Attribute(name);
  return text ? std::string(text) : std::string();
}

// A real attribute that may be absent (then 0).
Result<double> realAttribute(const XMLElement& element, const char* name, const std::string& source) {
  const char* text = element.Attribute(name);
  if (!text) return 0.0;
  const auto value = detail::parseReal(text);
  if (!value)
    return importError(source, at(element) + ", attribute '" + name + "'",
                       detail::quoted(text) + " is not valid; expected a number");
  return *value;
}

// An element's custom properties as (name, text); a multi-line string is the element's text.
std::vector<std::pair<std::string, std::string>> readProperties(const XMLElement& owner) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const XMLElement* properties = owner.FirstChildElement("properties"); properties;
       properties = properties->NextSiblingElement("properties"))
    for (const XMLElement* entry = properties->FirstChildElement("property"); entry;
         entry = entry->NextSiblingElement("property")) {
      const char* value = entry->Attribute("value");
      if (!value) value = entry->GetText();
      out.push_back({stringAttribute(*entry, "name"), value ? value : ""});
    }
  return out;
}

bool hasTrueProperty(const XMLElement& owner, const std::string& property) {
  const auto properties = readProperties(owner);
  return std::any_of(properties.begin(), properties.end(),
                     [&](const auto& entry) { return entry.first == property && detail::tiledTruthy(entry.second); });
}

Result<detail::TiledObject> readObject(const XMLElement& element, const std::string& source);

// The shapes Tiled's collision editor drew on one tile (its <objectgroup>), with the tile's
// own image size (image collection tilesets).
Status readTileShapes(const XMLElement& tile, std::uint32_t id, detail::TiledTilesetCollision& collision,
                      const std::string& source) {
  const XMLElement* group = tile.FirstChildElement("objectgroup");
  if (group == nullptr || group->FirstChildElement("object") == nullptr) return Status::success();
  detail::TiledTileShapes shapes;
  shapes.id = id;
  if (const XMLElement* image = tile.FirstChildElement("image"); image != nullptr)
    for (auto [key, target] : {std::pair{"width", &shapes.width}, {"height", &shapes.height}}) {
      auto value = realAttribute(*image, key, source);
      if (!value) return value.error();
      *target = *value;
    }
  for (const XMLElement* element = group->FirstChildElement("object"); element;
       element = element->NextSiblingElement("object")) {
    auto object = readObject(*element, source);
    if (!object) return object.error();
    shapes.objects.push_back(std::move(*object));
  }
  collision.shapes.push_back(std::move(shapes));
  return Status::success();
}

Result<detail::TiledTilesetCollision> collisionTileIds(const XMLElement& tileset, const std::string& property,
                                                       const std::string& source) {
  detail::TiledTilesetCollision collision;
  for (auto [key, target] : {std::pair{"tilewidth", &collision.tileWidth}, {"tileheight", &collision.tileHeight}}) {
    auto value = realAttribute(tileset, key, source);
    if (!value) return value.error();
    *target = *value;
  }
  if (const XMLElement* offset = tileset.FirstChildElement("tileoffset"); offset != nullptr)
    for (auto [key, target] : {std::pair{"x", &collision.offsetX}, {"y", &collision.offsetY}}) {
      auto value = realAttribute(*offset, key, source);
      if (!value) return value.error();
      *target = *value;
    }
  for (const XMLElement* tile = tileset.FirstChildElement("tile"); tile; tile = tile->NextSiblingElement("tile")) {
    auto id = intAttribute(*tile, "id", source);
    if (!id) return id.error();
    if (*id < 0 || *id > detail::kTiledGidMask)
      return importError(source, at(*tile) + ", attribute 'id'", "is out of range; expected 0 or more");
    if (hasTrueProperty(*tile, property)) collision.ids.push_back(static_cast<std::uint32_t>(*id));
    if (Status ok = readTileShapes(*tile, static_cast<std::uint32_t>(*id), collision, source); !ok) return ok.error();
  }
  return collision;
}

Status readTileset(const XMLElement& tileset, detail::TiledMapData& map, const std::string& path,
                   const std::string& property) {
  auto firstGid = intAttribute(tileset, "firstgid", path);
  if (!firstGid) return firstGid.error();
  const std::string sourceFile = stringAttribute(tileset, "source");
  Result<detail::TiledTilesetCollision> collision = detail::TiledTilesetCollision{};
  if (!sourceFile.empty()) {
    collision = detail::loadExternalTileset(detail::resolveRelative(detail::parentFolder(path), sourceFile), property);
    if (!collision)
      return importError(path, at(tileset) + ", attribute 'source'", "external tileset failed: " + collision.message());
  } else {
    collision = collisionTileIds(tileset, property, path);
    if (!collision) return collision.error();
  }
  return detail::addTilesetCollision(map, *firstGid, *collision, path, at(tileset));
}

// Tiles of one finite <data> or one <chunk>: encoded text or <tile gid=".."/> children.
Result<std::vector<std::uint32_t>> readData(const XMLElement& owner, const detail::TiledEncoding& encoding,
                                            std::int64_t count, const std::string& source) {
  if (encoding.encoding.empty()) {
    if (!encoding.compression.empty())
      return importError(source, at(owner) + ", attribute 'compression'", "needs encoding=\"base64\"");
    std::vector<std::uint32_t> gids;
    for (const XMLElement* tile = owner.FirstChildElement("tile"); tile; tile = tile->NextSiblingElement("tile")) {
      if (static_cast<std::int64_t>(gids.size()) == count)
        return importError(source, at(*tile), "more <tile> elements than width x height = " + std::to_string(count));
      const char* gidText = tile->Attribute("gid");
      const auto gid = gidText ? detail::parseInteger(gidText) : std::optional<std::int64_t>(0);
      if (!gid || *gid < 0 || *gid > 0xFFFFFFFFll)
        return importError(source, at(*tile) + ", attribute 'gid'", "expected an unsigned 32-bit tile GID");
      gids.push_back(static_cast<std::uint32_t>(*gid));  // flip flags kept
    }
    if (static_cast<std::int64_t>(gids.size()) != count)
      return importError(
          source, at(owner),
          std::to_string(gids.size()) + " <tile> elements; expected width x height = " + std::to_string(count));
    return gids;
  }
  const char* text = owner.GetText();
  return detail::decodeTiledGids(text ? text : "", encoding, count, source, at(owner));
}

Status readTileLayer(const XMLElement& layer, bool inheritedProperty, detail::TiledMapData& map,
                     const std::string& source, const std::string& property) {
  detail::TiledTileLayer tiles;
  tiles.name = stringAttribute(layer, "name");
  tiles.hasCollisionProperty = inheritedProperty || hasTrueProperty(layer, property);
  const XMLElement* data = layer.FirstChildElement("data");
  if (!data) return importError(source, at(layer) + " '" + tiles.name + "'", "has no <data> element");
  detail::TiledEncoding encoding{stringAttribute(*data, "encoding"), stringAttribute(*data, "compression")};
  if (!encoding.encoding.empty() && encoding.encoding != "csv" && encoding.encoding != "base64")
    return importError(source, at(*data) + ", attribute 'encoding'",
                       detail::quoted(encoding.encoding) + " is not supported; expected csv or base64");

  if (!map.infinite) {
    auto width = intAttribute(layer, "width", source);
    if (!width) return width.error();
    auto height = intAttribute(layer, "height", source);
    if (!height) return height.error();
    if (*width != map.width || *height != map.height)
      return importError(source, at(layer) + " '" + tiles.name + "', attributes 'width'/'height'",
                         std::to_string(*width) + " x " + std::to_string(*height) + " differs from the map's " +
                             std::to_string(map.width) + " x " + std::to_string(map.height));
    auto gids = readData(*data, encoding, map.width * map.height, source);
    if (!gids) return gids.error();
    tiles.blocks.push_back({0, 0, map.width, map.height, std::move(*gids)});
  } else {
    for (const XMLElement* chunk = data->FirstChildElement("chunk"); chunk;
         chunk = chunk->NextSiblingElement("chunk")) {
      detail::TiledBlock block;
      for (auto [key, target] :
           {std::pair{"x", &block.x}, {"y", &block.y}, {"width", &block.width}, {"height", &block.height}}) {
        auto value = intAttribute(*chunk, key, source);
        if (!value) return value.error();
        *target = *value;
      }
      if (Status ok = detail::checkTiledBlockSize(block.x, block.y, block.width, block.height, source, at(*chunk)); !ok)
        return ok;
      auto gids = readData(*chunk, encoding, block.width * block.height, source);
      if (!gids) return gids.error();
      block.gids = std::move(*gids);
      tiles.blocks.push_back(std::move(block));
    }
  }
  map.layers.push_back(std::move(tiles));
  return Status::success();
}

// A layer's or group's offsetx/offsety (pixels, 0 when absent) added to the inherited offset.
Status addOffset(const XMLElement& layer, const std::string& source, double& offsetX, double& offsetY) {
  auto x = realAttribute(layer, "offsetx", source);
  if (!x) return x.error();
  auto y = realAttribute(layer, "offsety", source);
  if (!y) return y.error();
  offsetX += *x;
  offsetY += *y;
  return Status::success();
}

// "x,y x,y ..." of <polygon>/<polyline>.
Result<std::vector<std::pair<double, double>>> readPoints(const XMLElement& element, const std::string& source) {
  std::vector<std::pair<double, double>> points;
  const std::string text = stringAttribute(element, "points");
  std::size_t position = 0;
  while (position < text.size()) {
    const std::size_t end = std::min(text.find(' ', position), text.size());
    const std::string_view pair = std::string_view(text).substr(position, end - position);
    position = end + 1;
    if (detail::trim(pair).empty()) continue;
    const std::size_t comma = pair.find(',');
    const auto x = comma == std::string_view::npos ? std::nullopt : detail::parseReal(pair.substr(0, comma));
    const auto y = comma == std::string_view::npos ? std::nullopt : detail::parseReal(pair.substr(comma + 1));
    if (!x || !y)
      return importError(source, at(element) + ", attribute 'points'",
                         detail::quoted(pair) + " is not a point; expected x,y pairs separated by spaces");
    points.push_back({*x, *y});
  }
  return points;
}

Result<detail::TiledObject> readObject(const XMLElement& element, const std::string& source) {
  detail::TiledObject object;
  object.properties = readProperties(element);
  auto id = intAttribute(element, "id", source, 0);
  if (!id) return id.error();
  object.id = *id;
  object.name = stringAttribute(element, "name");
  object.className = stringAttribute(element, "type");
  if (object.className.empty()) object.className = stringAttribute(element, "class");  // Tiled 1.9
  object.templateFile = stringAttribute(element, "template");
  for (auto [key, target] : {std::pair{"x", &object.x},
                             {"y", &object.y},
                             {"width", &object.width},
                             {"height", &object.height},
                             {"rotation", &object.rotation}}) {
    auto value = realAttribute(element, key, source);
    if (!value) return value.error();
    *target = *value;
  }
  if (element.FirstChildElement("ellipse")) {
    object.shape = detail::TiledShape::Ellipse;
  } else if (element.FirstChildElement("point")) {
    object.shape = detail::TiledShape::Point;
  } else if (const XMLElement* polygon = element.FirstChildElement("polygon"); polygon) {
    object.shape = detail::TiledShape::Polygon;
    auto points = readPoints(*polygon, source);
    if (!points) return points.error();
    object.points = std::move(*points);
  } else if (const XMLElement* polyline = element.FirstChildElement("polyline"); polyline) {
    object.shape = detail::TiledShape::Polyline;
    auto points = readPoints(*polyline, source);
    if (!points) return points.error();
    object.points = std::move(*points);
  } else if (element.FirstChildElement("text")) {
    object.shape = detail::TiledShape::Text;
  } else if (element.Attribute("gid")) {
    object.shape = detail::TiledShape::Tile;
  }
  return object;
}

Status readObjectLayer(const XMLElement& layer, bool inheritedProperty, double offsetX, double offsetY,
                       detail::TiledMapData& map, const std::string& source, const std::string& property) {
  detail::TiledObjectLayer objects;
  objects.name = stringAttribute(layer, "name");
  objects.hasCollisionProperty = inheritedProperty || hasTrueProperty(layer, property);
  objects.offsetX = offsetX;
  objects.offsetY = offsetY;
  if (Status ok = addOffset(layer, source, objects.offsetX, objects.offsetY); !ok) return ok;
  for (const XMLElement* element = layer.FirstChildElement("object"); element;
       element = element->NextSiblingElement("object")) {
    auto object = readObject(*element, source);
    if (!object) return object.error();
    objects.objects.push_back(std::move(*object));
  }
  map.objectLayers.push_back(std::move(objects));
  return Status::success();
}

// Groups pass their collision property and their pixel offset on to the layers inside.
Status readLayers(const XMLElement& owner, bool inheritedProperty, double offsetX, double offsetY,
                  detail::TiledMapData& map, const std::string& source, const std::string& property, int depth) {
  if (depth > 64) return importError(source, at(owner), "group layers nest too deeply");
  for (const XMLElement* child = owner.FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (std::strcmp(child->Name(), "layer") == 0) {
      if (Status ok = readTileLayer(*child, inheritedProperty, map, source, property); !ok) return ok;
    } else if (std::strcmp(child->Name(), "objectgroup") == 0) {
      if (Status ok = readObjectLayer(*child, inheritedProperty, offsetX, offsetY, map, source, property); !ok)
        return ok;
    } else if (std::strcmp(child->Name(), "group") == 0) {
      const bool groupProperty = inheritedProperty || hasTrueProperty(*child, property);
      double groupX = offsetX, groupY = offsetY;
      if (Status ok = addOffset(*child, source, groupX, groupY); !ok) return ok;
      if (Status ok = readLayers(*child, groupProperty, groupX, groupY, map, source, property, depth + 1); !ok)
        return ok;
    }
  }
  return Status::success();
}

Status parseXml(tinyxml2::XMLDocument& document, std::string_view text, const std::string& path) {
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    return importError(path, "XML", std::string("not valid XML (") + document.ErrorStr() + ")");
  return Status::success();
}

}  // namespace

Result<ImportedMap> parseTiledTmxMap(std::string_view text, const std::string& path, const ImportOptions& options) {
  tinyxml2::XMLDocument document;
  if (Status ok = parseXml(document, text, path); !ok) return ok.error();
  const XMLElement* root = document.RootElement();
  if (!root || std::strcmp(root->Name(), "map") != 0)
    return importError(path, "XML", "expected a <map> root element (is this a Tiled .tmx file?)");
  const std::string orientation = stringAttribute(*root, "orientation");
  if (!orientation.empty() && orientation != "orthogonal")
    return importError(path, at(*root) + ", attribute 'orientation'",
                       detail::quoted(orientation) + " is not supported; expected orthogonal");
  detail::TiledMapData map;
  auto infinite = intAttribute(*root, "infinite", path, 0);
  if (!infinite) return infinite.error();
  if (*infinite != 0 && *infinite != 1)
    return importError(path, at(*root) + ", attribute 'infinite'", "expected 0 or 1");
  map.infinite = *infinite == 1;
  if (!map.infinite) {
    auto width = intAttribute(*root, "width", path);
    if (!width) return width.error();
    auto height = intAttribute(*root, "height", path);
    if (!height) return height.error();
    if (Status ok = detail::checkTiledBlockSize(0, 0, *width, *height, path, at(*root) + " width/height"); !ok)
      return ok.error();
    map.width = *width;
    map.height = *height;
  }
  for (const XMLElement* tileset = root->FirstChildElement("tileset"); tileset;
       tileset = tileset->NextSiblingElement("tileset"))
    if (Status ok = readTileset(*tileset, map, path, options.tiledCollisionProperty); !ok) return ok.error();
  for (auto [key, target] : {std::pair{"tilewidth", &map.tileWidth}, {"tileheight", &map.tileHeight}}) {
    auto value = intAttribute(*root, key, path, 0);
    if (!value) return value.error();
    *target = *value;
  }
  if (Status ok = readLayers(*root, false, 0.0, 0.0, map, path, options.tiledCollisionProperty, 0); !ok)
    return ok.error();
  auto declared = detail::declaredAgentSize(readProperties(*root), path);
  if (!declared) return declared.error();
  auto grid = detail::buildTiledGrid(std::move(map), options, path);
  if (!grid) return grid.error();
  return ImportedMap{std::move(*grid), path, "tiled-tmx", *declared};
}

Result<Grid> parseTiledTmx(std::string_view text, const std::string& path, const ImportOptions& options) {
  auto map = parseTiledTmxMap(text, path, options);
  if (!map) return map.error();
  return std::move(map->grid);
}

namespace detail {

Result<TiledTilesetCollision> parseTsxTilesetText(std::string_view text, const std::string& path,
                                                  const std::string& property) {
  tinyxml2::XMLDocument document;
  if (Status ok = parseXml(document, text, path); !ok) return ok.error();
  const XMLElement* root = document.RootElement();
  if (!root || std::strcmp(root->Name(), "tileset") != 0)
    return importError(path, "XML", "expected a <tileset> root element (is this a Tiled .tsx file?)");
  return collisionTileIds(*root, property, path);
}

}  // namespace detail

}  // namespace sgrl::tools
